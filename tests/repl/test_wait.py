"""`:wait` lets simulated time pass in the REPL and in piped scripts as a transcript's `~` line does, so a
script can place a correction mid-drive."""
from __future__ import annotations

import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pexpect
import pytest

from repl.app import run_plain
from repl.commands import COMMANDS
from repl.replay import replay_file
from repl.session import Session
from repl.waiting import Wait, WaitError, WaitTooLong, parse_wait, wait_now

ROOT = Path(__file__).resolve().parents[2]
FAST_REPL = str(ROOT / "tests" / "fast_repl.py")


def piped(stdin: str) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "XDG_DATA_HOME": tempfile.mkdtemp(prefix="doinstead-test-")}
    return subprocess.run([sys.executable, "-m", "repl"], input=stdin, capture_output=True, text=True, cwd=ROOT,
                          timeout=120, env=env)


def plain(lines: list[str], capsys: pytest.CaptureFixture[str], world: str = "office") -> tuple[Session, str]:
    session = Session(world)
    assert run_plain(session, lines) == 0
    return session, capsys.readouterr().out


def test_the_wait_forms_of_a_transcript_are_the_forms_of_the_command() -> None:
    assert parse_wait("2s") == Wait(seconds=2.0) and parse_wait(" .5s ") == Wait(seconds=0.5)
    assert parse_wait("until idle") == Wait(until="idle")
    assert parse_wait("until done goTo( alpha_desk )") == Wait(until="done", action="goTo( alpha_desk )")
    assert parse_wait("until doing raiseArm()") == Wait(until="doing", action="raiseArm()")
    # as people type them: a bare number is seconds, "idle" is until idle
    assert parse_wait("2") == parse_wait("2 s") == parse_wait("2 seconds") == Wait(seconds=2.0)
    assert parse_wait("idle") == Wait(until="idle")
    for bad in ("2 minutes", "-2", "until forever", "until done goTo", "until done", "soon"):
        with pytest.raises(WaitError):
            parse_wait(bad)
    with pytest.raises(WaitTooLong):
        parse_wait("3601s")


def test_a_piped_script_places_a_correction_mid_drive() -> None:
    # The script of the README, as a person would pipe it.
    out = piped("Go to the Beta desk.\n:wait 2s\nActually, go to the Alpha desk.\n:wait until idle\n:facts\n")
    assert out.returncode == 0, out.stderr
    text = out.stdout
    assert "Waited 2s." in text
    # the correction came two simulated seconds into the drive, not at its start
    assert "halted goTo(beta_desk)  t=2.0s" in text and "started goTo(alpha_desk)  t=2.0s" in text
    # what happened while waiting is shown before the wait's outcome, and :facts after it
    assert text.index("done: go to the Alpha desk") < text.index("Idle after") < text.index(":facts\n(at robot alpha_desk)")
    assert "Traceback" not in out.stderr


def test_without_a_wait_piped_lines_come_at_once() -> None:
    out = piped("Go to the Beta desk.\nActually, go to the Alpha desk.\n")
    assert "halted goTo(beta_desk)  t=0.0s" in out.stdout


def test_wait_until_done_an_action_stops_when_it_finishes(capsys: pytest.CaptureFixture[str]) -> None:
    session, out = plain(["Retrieve the red block from the Alpha desk.", ":wait until done goTo(alpha_desk)",
                          ":facts"], capsys)
    assert "goTo(alpha_desk) done after" in out
    after_wait = out.split("goTo(alpha_desk) done after", 1)[1]
    # the grasp had not happened when the wait ended: the robot stood at the desk with its hand empty
    assert "(at robot alpha_desk)" in after_wait and "(handempty robot)" in after_wait.split("you>", 2)[1]
    assert ("holding", "robot", "red_block") in session.facts()  # and the run went on to the end


def test_wait_until_doing_an_action_stops_when_it_starts(capsys: pytest.CaptureFixture[str]) -> None:
    _, out = plain(["Retrieve the red block from the Alpha desk.", ":wait until doing graspObject(red_block)",
                    ":plan"], capsys)
    assert "graspObject(red_block) running after" in out
    assert out.index("started graspObject(red_block)") < out.index("graspObject(red_block) running after")


def test_a_wait_and_a_transcript_step_leave_the_robot_in_the_same_place(tmp_path: Path) -> None:
    path = tmp_path / "t.transcript"
    path.write_text("# world: office\n> Go to the Beta desk.\n~ 2.5s\n")
    by_transcript: list[Session] = []

    def factory(**kw: object) -> Session:
        by_transcript.append(Session(**kw))  # type: ignore[arg-type]
        return by_transcript[-1]

    assert replay_file(path, session_factory=factory).passed
    session = Session("office")
    session.say("Go to the Beta desk.")
    assert wait_now(session, "2.5s") == "Waited 2.5s."
    assert session.time == by_transcript[0].time and session.pose() == by_transcript[0].pose()


@pytest.mark.parametrize("arg, reply", [
    ("", "Say :wait 2s, :wait until idle, or :wait until done (or doing) ACTION(ARGS)."),
    ("soon", "Not a wait: 'soon'. Say :wait 2s"),
    ("until forever", "Not a wait: 'until forever'."),
    ("until done goTo", "Not a wait: 'until done goTo'."),
    ("5000s", "A wait of 5000s is longer than 3600s; wait in parts, or use :wait until idle."),
    ("until done goTo(beta_desk)", "Nothing to wait for: the robot is idle, so goTo(beta_desk) will not finish."),
    ("until doing goTo(beta_desk)", "Nothing to wait for: the robot is idle, so goTo(beta_desk) will not run."),
])
def test_bad_waits_get_a_clear_reply_and_the_session_goes_on(arg: str, reply: str,
                                                             capsys: pytest.CaptureFixture[str]) -> None:
    session, out = plain([f":wait {arg}", "Go to the Beta desk."], capsys)
    assert reply in out and "Traceback" not in out
    assert session.time == pytest.approx(6.0, abs=3.0)  # no time passed for the bad wait: only the drive's
    assert ("at", "robot", "beta_desk") in session.facts()


def test_a_wait_that_runs_out_says_what_the_robot_is_doing() -> None:
    session = Session("office")
    session.say("Go to the Beta desk.")
    reply = wait_now(session, "until done goTo(alpha_desk)", limit=1.0)
    assert reply == ("Stopped waiting until done goTo(alpha_desk): not reached after 1s "
                     "(now: running goTo(beta_desk)).")
    assert session.time == pytest.approx(1.0)


def test_help_lists_wait() -> None:
    assert "wait" in COMMANDS and "2s" in COMMANDS["wait"].help


@pytest.fixture
def repl(tmp_path: Path):  # type: ignore[no-untyped-def]
    # The REPL in a pseudo-terminal, its ticker on a clock 4x the wall clock (tests/fast_repl.py).
    child = pexpect.spawn(
        sys.executable, [FAST_REPL, "4", "--history", str(tmp_path / "history")],
        env={"TERM": "xterm", "PATH": "/usr/bin:/bin", "HOME": str(tmp_path), "NO_COLOR": "1",
             "PROMPT_TOOLKIT_NO_CPR": "1"},
        encoding="utf-8", dimensions=(40, 120), timeout=30, cwd=str(ROOT),
    )
    child.expect("you>")
    yield child
    child.terminate(force=True)


def test_in_the_repl_the_ticker_runs_while_waiting(repl) -> None:  # type: ignore[no-untyped-def]
    repl.sendline("Go to the Beta desk.")
    repl.expect(r"started goTo\(beta_desk\)")
    repl.sendline(":wait 2s")
    repl.expect("Waited 2s.")
    repl.sendline("Actually, go to the Alpha desk.")
    repl.expect(r"halted goTo\(beta_desk\)  t=([0-9.]+)s")
    assert float(repl.match.group(1)) >= 2.0  # the correction came after the wait's two seconds
    # the robot arrives while the prompt is away: the physics only runs on the ticker, so a wait that
    # blocked it would never see the robot idle
    repl.sendline(":wait until idle")
    repl.expect("done: go to the Alpha desk")
    repl.expect(r"Idle after [0-9.]+s\.")
    repl.sendline(":facts")
    repl.expect(r"\(at robot alpha_desk\)")


def test_in_the_repl_ctrl_c_stops_a_wait_and_the_session_goes_on(repl) -> None:  # type: ignore[no-untyped-def]
    repl.sendline("Go to the Beta desk.")
    repl.expect(r"started goTo\(beta_desk\)")
    repl.sendline(":wait until idle")
    repl.expect(":wait until idle")
    time.sleep(0.5)  # the prompt has gone: Ctrl-C now stops the wait, not a line being typed
    repl.sendcontrol("c")
    repl.expect(r"Stopped waiting until idle: Ctrl-C after [0-9.]+s \(now: running goTo\(beta_desk\)\)\.")
    repl.sendline(":wait soon")
    repl.expect("Not a wait: 'soon'.")
    repl.sendline(":wait until idle")
    repl.expect(r"Idle after")
    repl.sendline(":quit")
    repl.expect(pexpect.EOF)
    repl.close()  # leaving is behaviour too: exit 0, no signal
    assert (repl.exitstatus, repl.signalstatus) == (0, None)
