"""Replaying transcripts against the real Session: pass, diff, --update, timeouts, bad files."""

from __future__ import annotations

from pathlib import Path

import pytest

from repl.replay import replay_file, replay_main
from repl.transcript import TranscriptError

CORRECTION = """\
# world: office
# The person changes their mind half way.

> Go to the Beta desk.
< ok
+ goTo( beta_desk )
~ until doing goTo(beta_desk)
~ 2s
> Actually, go to the Alpha desk.
< OK.
+ goTo(alpha_desk)
~ until done goTo(alpha_desk)
~ until idle
? (at robot alpha_desk)
? not (at robot beta_desk)
>
<
"""


def write(tmp_path: Path, text: str, name: str = "t.transcript") -> Path:
    path = tmp_path / name
    path.write_text(text, newline="")
    return path


def test_passing_transcript_reproduces_file_byte_for_byte(tmp_path: Path) -> None:
    path = write(tmp_path, CORRECTION)
    result = replay_file(path)
    assert result.messages == []
    assert result.passed and result.actual == CORRECTION and result.diff == ""


def test_passing_transcript_with_crlf_and_no_final_newline(tmp_path: Path) -> None:
    text = CORRECTION.replace("\n", "\r\n").rstrip()
    assert replay_file(write(tmp_path, text)).actual == text


def test_wrong_reply_shows_diff_and_fails(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = write(tmp_path, CORRECTION.replace("< ok\n", "< Banana banana.\n"))
    result = replay_file(path)
    assert not result.passed
    assert result.messages == [f"{path}:5: replies differ: expected ['Banana banana.'], got ['OK.']"]
    shown = str(path).lstrip("/")
    assert f"--- a/{shown}" in result.diff and f"+++ b/{shown}" in result.diff
    assert "-< Banana banana.\n+< OK.\n" in result.diff
    assert result.actual == CORRECTION.replace("< ok\n", "< OK.\n")

    assert replay_main([str(path)], update=False) == 1
    out = capsys.readouterr().out
    assert out.startswith(f"FAIL {path}\n")
    assert "-< Banana banana." in out and "replies differ" in out
    assert out.endswith("0 passed, 1 failed\n")


def test_wrong_action_fails(tmp_path: Path) -> None:
    path = write(tmp_path, CORRECTION.replace("+ goTo(alpha_desk)", "+ goTo(gamma_desk)"))
    result = replay_file(path)
    assert not result.passed and "actions differ" in result.messages[0]
    assert "-+ goTo(gamma_desk)\n++ goTo(alpha_desk)\n" in result.diff


def test_update_fixes_and_fills_in_replies_and_actions(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    bare = "# world: office\n> Go to the Beta desk.\n< Banana.\n~ until idle\n? (at robot beta_desk)\n"
    path = write(tmp_path, bare)
    assert replay_main([str(path)], update=True) == 0
    assert capsys.readouterr().out == f"PASS {path} (updated)\n1 passed, 0 failed\n"
    assert path.read_text() == (
        "# world: office\n> Go to the Beta desk.\n< OK.\n+ goTo(beta_desk)\n~ until idle\n? (at robot beta_desk)\n"
    )
    before = path.stat().st_mtime_ns
    assert replay_main([str(path)], update=False) == 0
    assert replay_file(path, update=True).updated is False  # unchanged files are not rewritten
    assert path.stat().st_mtime_ns == before


def test_update_keeps_matching_lines_verbatim(tmp_path: Path) -> None:
    path = write(tmp_path, CORRECTION)
    result = replay_file(path, update=True)
    assert result.passed and not result.updated and path.read_text() == CORRECTION


def test_update_does_not_hide_failing_checks(tmp_path: Path) -> None:
    path = write(tmp_path, "# world: office\n> Go to the Beta desk.\n~ until idle\n? (at robot alpha_desk)\n")
    result = replay_file(path, update=True)
    assert not result.passed and result.messages == [f"{path}:4: ? (at robot alpha_desk): does not hold"]
    assert "FAILED" not in path.read_text() and "< OK.\n+ goTo(beta_desk)\n" in path.read_text()


def test_failing_check_is_annotated(tmp_path: Path) -> None:
    path = write(tmp_path, "# world: office\n? (at robot alpha_desk)\n? not (at robot beta_desk)\n")
    result = replay_file(path)
    assert result.passed  # the robot starts at neither desk
    path = write(tmp_path, "# world: office\n> Go to the Beta desk.\n~ until idle\n? not (at robot beta_desk)\n")
    result = replay_file(path)
    assert not result.passed
    assert result.actual.endswith("? not (at robot beta_desk)  # FAILED: holds\n")


def test_until_that_never_comes_times_out(tmp_path: Path) -> None:
    path = write(tmp_path, "# world: office\n# limit: 3s\n> Go to the Beta desk.\n~ until done goTo(alpha_desk)\n")
    result = replay_file(path)
    assert not result.passed
    assert result.messages == [
        f"{path}:4: ~ until done goTo(alpha_desk): not reached after 3s (now: running goTo(beta_desk))"
    ]
    assert "~ until done goTo(alpha_desk)  # FAILED: not reached after 3s (now: running goTo(beta_desk))\n" in result.actual
    idle = replay_file(write(tmp_path, "# world: office\n# limit: 1s\n~ until doing goTo(beta_desk)\n"))
    assert idle.messages[0].endswith("not reached after 1s (now: idle)")


def test_missing_and_malformed_files_fail_cleanly(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    good = write(tmp_path, CORRECTION, "b.transcript")
    bad = write(tmp_path, "# world: office\n> hi\n< fine\nwhat\n", "a.transcript")
    missing = tmp_path / "missing.transcript"
    assert replay_main([str(missing), str(tmp_path)], update=False) == 1
    out = capsys.readouterr().out
    assert out == (
        f"FAIL {missing}\n{missing}: no such file\n"
        f"FAIL {bad}\n{bad}:4: unknown line prefix 'w'; lines start with > < ~ ! + ? or #\n"
        f"PASS {good}\n"
        "1 passed, 2 failed\n"
    )


def test_unknown_world_and_unknown_fact_name_the_line(tmp_path: Path) -> None:
    with pytest.raises(TranscriptError) as info:
        replay_file(write(tmp_path, "# comment\n# world: moonbase\n> hi\n"))
    assert str(info.value).startswith(f"{tmp_path / 't.transcript'}:2: cannot open world 'moonbase'")
    with pytest.raises(TranscriptError) as info:
        replay_file(write(tmp_path, "# world: office\n> hi\n? (flying robot)\n"))
    assert ":3: unknown fact 'flying'; known: " in str(info.value) and "at/2" in str(info.value)
    with pytest.raises(TranscriptError) as info:
        replay_file(write(tmp_path, "# world: office\n? (at robot)\n"))
    assert ":2: 'at' takes 2 arguments, not 1" in str(info.value)


def test_replay_never_sleeps(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    def no_sleep(_: float) -> None:
        raise AssertionError("headless replay slept")

    monkeypatch.setattr("time.sleep", no_sleep)
    assert replay_file(write(tmp_path, CORRECTION)).passed
