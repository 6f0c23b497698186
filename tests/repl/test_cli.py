"""The doinstead command as a script would meet it: piped input, bad world files, replay exit codes."""
from __future__ import annotations

import os
import subprocess
import tempfile
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def doinstead(*args: str, stdin: str = "") -> subprocess.CompletedProcess[str]:
    # A data directory of its own, so the user's taught scripts and history neither leak in nor get written.
    env = {**os.environ, "XDG_DATA_HOME": tempfile.mkdtemp(prefix="doinstead-test-")}
    return subprocess.run([sys.executable, "-m", "repl", *args], input=stdin, capture_output=True, text=True,
                          cwd=ROOT, timeout=120, env=env)


def test_piped_lines_run_until_the_robot_is_idle():
    out = doinstead(stdin="Go to the Beta desk.\nActually, go to the Alpha desk.\n:facts\n")
    assert out.returncode == 0
    assert out.stdout.count("robot: OK.") == 2
    assert "halted goTo(beta_desk)" in out.stdout
    assert "done: go to the Alpha desk" in out.stdout


def test_leaving_after_a_question_or_a_drive_exits_0_without_a_word_on_stderr():
    # Leaving used to crash in the interpreter's last garbage collection (exit 139, and a screen of
    # 'extern "Python": function pymunk... called' lines) after a reply that left no task running.
    for said in ("go to the right desk\n", "Go to the Beta desk.\n:quit\n", "what are you holding?\n"):
        out = doinstead(stdin=said)
        assert out.returncode == 0, (said, out.returncode, out.stderr[-300:])
        assert "extern" not in out.stderr and "robot:" in out.stdout


def test_a_malformed_world_file_is_an_error_with_its_line(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text('name = "x"\n[robot]\nx = 0\ny = "zero"\n')
    out = doinstead("--world", str(bad), stdin="Go to the Beta desk.\n")
    assert out.returncode == 2
    assert f"{bad}:4:" in out.stderr and "Traceback" not in out.stderr


def test_a_missing_world_is_named():
    out = doinstead("--world", "atlantis")
    assert out.returncode == 2 and "no world named 'atlantis'" in out.stderr


def test_replay_exit_codes(tmp_path):
    # A folder of transcripts that pass (tests/repl/test_transcripts.py replays every one of them in process)
    passing = tmp_path / "passing"
    passing.mkdir()
    for name in ("correction_after_arrival", "correction_before_moving", "go_to_each_desk"):
        (passing / f"{name}.transcript").write_text((ROOT / "transcripts" / "office" / f"{name}.transcript").read_text())
    out = doinstead("replay", str(passing))
    assert out.returncode == 0 and "3 passed" in out.stdout, out.stdout
    wrong = tmp_path / "wrong.transcript"
    wrong.write_text("# world: office\n> Go to the Beta desk.\n< No.\n")
    out = doinstead("replay", str(wrong), str(tmp_path / "missing.transcript"))
    assert out.returncode == 1
    assert "-< No." in out.stdout and "+< OK." in out.stdout and "no such file" in out.stdout
    assert "0 passed, 2 failed" in out.stdout


def test_a_reader_that_stops_reading_ends_the_run_quietly(tmp_path):
    """`doinstead < script | head -1`: when the reader leaves, no traceback, and the pipe's exit code."""
    script = "Go to the Beta desk.\n" + ":facts\n" * 3000
    proc = subprocess.Popen([sys.executable, "-m", "repl", "--store", str(tmp_path / "s.json")],
                            stdin=subprocess.PIPE, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            cwd=ROOT, env={**os.environ, "XDG_DATA_HOME": str(tmp_path)})
    assert proc.stdin is not None and proc.stdout is not None and proc.stderr is not None
    proc.stdin.write(script)
    proc.stdin.close()
    assert proc.stdout.readline().startswith("you> Go to the Beta desk.")
    proc.stdout.close()  # the reader leaves
    assert proc.wait(timeout=60) == 141
    assert "Traceback" not in proc.stderr.read()


def test_worlds_lists_each_world_with_what_it_is_and_its_size():
    out = doinstead("worlds")
    assert out.returncode == 0 and out.stderr == ""
    rows = {line.split()[0]: line for line in out.stdout.splitlines()}
    assert set(rows) == {"blocks", "building", "kitchen", "map", "office", "tools"}
    assert "Alpha" in rows["office"] and "(2 places, 2 things)" in rows["office"]
    assert "3 meals" in rows["kitchen"] and "1 place," in rows["tools"]
