"""The real REPL in a pseudo-terminal: a person types, sees "OK." and sees the robot arrive."""
from __future__ import annotations

import sys
from pathlib import Path

import pexpect
import pytest

# The REPL as shipped, its ticker on a clock that runs 4x the wall clock (tests/fast_repl.py): the physics keeps
# pace with that clock while the prompt waits, as it keeps pace with the wall clock for a person, so the drives
# below take about 1.5 s instead of 6 s. Corrections are still typed while the robot drives.
FAST_REPL = str(Path(__file__).resolve().parents[1] / "fast_repl.py")
SCALE = "4"


@pytest.fixture
def repl(tmp_path):
    child = pexpect.spawn(
        sys.executable,
        [FAST_REPL, SCALE, "--history", str(tmp_path / "history")],
        # No colour and no cursor-position requests, so the screen text can be matched as typed.
        env={"TERM": "xterm", "PATH": "/usr/bin:/bin", "HOME": str(tmp_path), "NO_COLOR": "1", "PROMPT_TOOLKIT_NO_CPR": "1"},
        encoding="utf-8",
        dimensions=(40, 120),
        timeout=30,
        cwd=str(Path(__file__).resolve().parents[2]),
    )
    child.expect("you>")
    yield child
    child.terminate(force=True)


def test_typed_instruction_is_acknowledged_and_the_robot_arrives(repl, tmp_path):
    repl.sendline("Go to the Beta desk.")
    repl.expect("robot: OK.")
    repl.expect(r"started goTo\(beta_desk\)")
    # The physics runs on the ticker's clock while the prompt waits: the drive takes about six seconds of it.
    repl.expect(r"done: go to the Beta desk", timeout=30)
    repl.sendline(":facts")
    repl.expect(r"\(at robot beta_desk\)")
    repl.sendline(":quit")
    repl.expect(pexpect.EOF)
    repl.close()  # leaving is behaviour too: exit 0, no signal
    assert (repl.exitstatus, repl.signalstatus) == (0, None)
    assert "Go to the Beta desk." in (tmp_path / "history").read_text()


def test_correction_typed_while_driving_turns_the_robot(repl):
    repl.sendline("Go to the Beta desk.")
    repl.expect(r"started goTo\(beta_desk\)")
    repl.sendline("Actually, go to the Alpha desk.")
    repl.expect(r"halted goTo\(beta_desk\)")
    repl.expect(r"done: go to the Alpha desk", timeout=30)
    repl.sendline(":facts")
    repl.expect(r"\(at robot alpha_desk\)")


def test_bad_input_and_ctrl_c_keep_the_session(repl):
    repl.sendline("Go to the flibber desk.")
    repl.expect("I don't know the word 'flibber'.")
    repl.send("half a line")
    repl.sendcontrol("c")
    repl.sendline(":nonsense")
    repl.expect("Unknown command ':nonsense'")
    repl.sendline(":help")
    repl.expect(":facts")
    repl.expect("Ctrl-D leaves.")
    repl.expect("you>")  # Ctrl-D at the next prompt, as a person would press it
    repl.sendcontrol("d")
    repl.expect(pexpect.EOF)
    repl.close()  # leaving is behaviour too: exit 0, no signal
    assert (repl.exitstatus, repl.signalstatus) == (0, None)


def _office_with_a_gamma_desk(desks: int) -> str:
    """The bench's generated office of `desks` desks, a block on each, desk 150 labelled "gamma desk"."""
    from repl.bench_scale import big_world_text, label

    return big_world_text(desks, desks).replace(f'label = "{label(150)} desk"\n', 'label = "gamma desk"\n')


@pytest.mark.skipif(not __import__("planner.fd").fd.available(), reason="Fast Downward is not installed (the fd extra)")
def test_a_slow_plan_shows_progress_and_a_stop_typed_meanwhile_stops_it(tmp_path):
    """Fast Downward takes about ten seconds to go to one of 200 desks (it grounds every pair of them): the
    prompt stays, "planning …" is said, and "Stop." typed meanwhile stops the planning at once."""
    world = tmp_path / "office200.toml"
    world.write_text(_office_with_a_gamma_desk(200))
    child = pexpect.spawn(
        sys.executable, ["-m", "repl", "--world", str(world), "--planner", "fd", "--history", str(tmp_path / "h")],
        env={"TERM": "xterm", "PATH": "/usr/bin:/bin", "HOME": str(tmp_path), "NO_COLOR": "1", "PROMPT_TOOLKIT_NO_CPR": "1",
             "DOINSTEAD_CONFIG": str(tmp_path / "none.toml")},
        encoding="utf-8", dimensions=(40, 160), timeout=60, cwd=str(Path(__file__).resolve().parents[2]),
    )
    try:
        child.expect("you>")
        child.sendline("Go to the gamma desk.")
        child.expect("planning \u2026")  # said once above the prompt; the toolbar counts the seconds
        child.sendline("Stop.")
        child.expect("I stopped planning go to the gamma desk.", timeout=5)
        child.sendline(":facts")
        child.expect(r"\(on block150 desk150\)")
    finally:
        child.terminate(force=True)
