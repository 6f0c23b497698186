"""Hostile files and paths given to every path option: each is refused (or read) with a word, at once.

A named pipe opened plainly waits for a writer for ever, /dev/zero never ends, a TOML file 3,000 brackets deep
ends in RecursionError, numbers beyond a float end in OverflowError: none may hang or crash the robot. Each
test runs the CLI as a person does and checks the exit code and what is said."""
from __future__ import annotations

import os
import re
import subprocess
import sys
import tempfile
from pathlib import Path

import pexpect
import pytest
from thorough import THOROUGH

ROOT = Path(__file__).resolve().parents[2]
OFFICE = (ROOT / "sim2d" / "worlds" / "office.toml").read_text(encoding="utf-8")
DEEP = "x = " + "[" * 3000 + "]" * 3000 + "\n"


def doinstead(*args: str, stdin: str = "Go to the Beta desk.\n", env: dict[str, str] | None = None,
              timeout: float = 30) -> subprocess.CompletedProcess[str]:
    home = tempfile.mkdtemp(prefix="doinstead-test-")
    environment = {**os.environ, "XDG_DATA_HOME": home, "NO_COLOR": "1", **(env or {})}
    return subprocess.run([sys.executable, "-m", "repl", *args], input=stdin, capture_output=True, text=True,
                          cwd=ROOT, timeout=timeout, env=environment)


def _clean(out: subprocess.CompletedProcess[str]) -> str:
    both = out.stdout + out.stderr
    assert "Traceback" not in both and "internal error" not in both, both[-800:]
    return both


@pytest.fixture
def fifo(tmp_path: Path) -> Path:
    path = tmp_path / "pipe.toml"
    os.mkfifo(path)
    return path


def _hostile(tmp_path: Path, fifo: Path) -> dict[str, tuple[str, str]]:
    """name -> (path, what the message says of it)"""
    deep = tmp_path / "deep.toml"
    deep.write_text(DEEP)
    big = tmp_path / "big.toml"
    big.write_text("# " + "x" * (2 << 20) + "\n")
    return {"deep": (str(deep), "nested more than 64 deep"), "zero": ("/dev/zero", "is a device, not a file"),
            "full": ("/dev/full", "is a device, not a file"), "fifo": (str(fifo), "is a named pipe, not a file"),
            "dir": (str(tmp_path), "is a directory, not a file"), "big": (str(big), "at most 1.0 MB is read")}


@pytest.mark.deeper  # each file daily by --config or by $DOINSTEAD_CONFIG in turn; by both in the thorough run
def test_a_hostile_config_file_is_a_warning_and_the_robot_starts(tmp_path, fifo):
    for i, (name, (path, said)) in enumerate(_hostile(tmp_path, fifo).items()):
        for how in ("flag", "env") if THOROUGH else (("flag", "env")[i % 2],):
            out = doinstead(*(["--config", path] if how == "flag" else []), env={"DOINSTEAD_CONFIG": path} if how == "env" else None)
            both = _clean(out)
            assert out.returncode == 0, (name, how, both[-500:])
            assert said in out.stderr and "using the defaults" in out.stderr, (name, how, out.stderr)
            assert "robot: OK." in out.stdout


def test_a_hostile_world_file_is_refused_with_its_file_and_line(tmp_path, fifo):
    for name, (path, said) in _hostile(tmp_path, fifo).items():
        out = doinstead("--world", path)
        _clean(out)
        assert out.returncode == 2 and said in out.stderr, (name, out.returncode, out.stderr)
    assert f"{tmp_path / 'deep.toml'}:1:" in doinstead("--world", str(tmp_path / "deep.toml")).stderr


def _world(tmp_path: Path, name: str, text: str) -> Path:
    path = tmp_path / f"{name}.toml"
    path.write_text(text)
    return path


def _line_of(text: str, pattern: str) -> int:
    return next(i for i, ln in enumerate(text.splitlines(), 1) if re.match(pattern, ln))


@pytest.mark.parametrize("value,said", [
    ("1" + "0" * 400, "must be between"), ("1e-300", "at least 0.001"), ("1e-320", "at least 0.001"),
    ("1e300", "must be"), ("-1e-310", "at least 0.001")])
def test_world_numbers_out_of_range_are_refused_at_their_line(tmp_path, value, said):
    text = re.sub(r"^size = 0\.1", f"size = {value}", OFFICE, count=1, flags=re.M)
    out = doinstead("--world", str(_world(tmp_path, "n", text)))
    _clean(out)
    assert out.returncode == 2 and said in out.stderr, out.stderr
    assert f"n.toml:{_line_of(text, r'size = ' + re.escape(value))}:" in out.stderr


def test_a_grid_too_fine_and_too_many_objects_are_refused_with_a_word(tmp_path):
    fine = OFFICE.replace('name = "office"', 'name = "office"\ngrid = 1e-320', 1)
    out = doinstead("--world", str(_world(tmp_path, "grid", fine)))
    assert out.returncode == 2 and "'grid' must be 0 or at least 0.001" in _clean(out), out.stderr
    many = OFFICE + "".join(f'\n[[object]]\nname = "x{i}"\nkind = "block"\ncolour = "red"\nsize = 0.1\non = "alpha_desk"\n'
                            for i in range(2100))
    out = doinstead("--world", str(_world(tmp_path, "many", many)), timeout=60)
    assert out.returncode == 2 and "a world has at most 2000" in _clean(out), out.stderr


def test_a_transcript_naming_a_hostile_world_fails_at_its_world_line(tmp_path, fifo):
    (tmp_path / "deep.toml").write_text(DEEP)
    cases = {"deep.toml": "nested more than 64 deep", str(fifo): "is a named pipe, not a file",
             "/dev/zero": "bad `# world:` value", "a" * 5000 + ".toml": "cannot open world", "b" * 5000: "no world named"}
    for world, said in cases.items():
        t = tmp_path / "t.transcript"
        t.write_text(f"# world: {world}\n> Go to the Beta desk.\n")
        out = doinstead("replay", str(t))
        assert out.returncode == 1 and f"{t}:1: " in _clean(out) and said in out.stdout, out.stdout[-600:]
        assert len(out.stdout) < 2000  # a 5,000-character name is cut short
    out = doinstead("replay", str(fifo))
    assert out.returncode == 1 and "is a named pipe, not a file" in _clean(out)


def test_a_huge_number_typed_gets_a_reply(tmp_path):
    for line in (f"Move left {'9' * 4301} metres.", f"Deliver meal number {'7' * 4301}.", f"go forward {'1' * 30} m"):
        out = doinstead(stdin=line + "\nGo to the Beta desk.\n")
        assert out.returncode == 0, out.stdout[-500:]
        assert "is too long for me" in _clean(out) and "robot: OK." in out.stdout


def test_a_megabyte_pasted_is_answered_at_once():
    out = doinstead(stdin="go to the beta desk " * 50_000 + "\nGo to the Alpha desk.\n", timeout=60)
    assert out.returncode == 0 and "more than 200 words" in _clean(out)
    assert "done: go to the Alpha desk" in out.stdout


def test_a_symlinked_store_is_written_through(tmp_path):
    real = tmp_path / "dotfiles" / "store.json"
    real.parent.mkdir()
    link = tmp_path / "store.json"
    link.symlink_to(real)
    out = doinstead("--world", "kitchen", "--store", str(link), stdin="Meal number 7 is the cereal and the milk.\n")
    assert out.returncode == 0, _clean(out)
    assert link.is_symlink() and real.is_file() and "cereal" in real.read_text()


@pytest.mark.parametrize("history", ["/dev/full", "fifo"])
def test_a_hostile_history_file_leaves_the_prompt_working(tmp_path, fifo, history):
    child = pexpect.spawn(sys.executable, ["-m", "repl", "--history", str(fifo) if history == "fifo" else history,
                                           "--store", str(tmp_path / "s.json")],
                          env={"TERM": "xterm", "PATH": "/usr/bin:/bin", "HOME": str(tmp_path), "NO_COLOR": "1",
                               "PROMPT_TOOLKIT_NO_CPR": "1", "PYTHONPATH": str(ROOT),
                               "DOINSTEAD_CONFIG": str(tmp_path / "none.toml")},
                          encoding="utf-8", dimensions=(40, 120), timeout=30, cwd=str(ROOT))
    try:
        child.expect("history not kept")
        child.expect("you>")
        child.sendline("Where is the blue block?")
        child.expect("robot:")
        child.sendline(":quit")
        child.expect(pexpect.EOF)
        child.close()
        assert (child.exitstatus, child.signalstatus) == (0, None)
    finally:
        child.terminate(force=True)
