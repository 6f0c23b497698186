"""Nothing a person types, says or feeds stops the robot (issue 13): the guards around the loops input reaches,
the iterative task queue, bounded utterances and transcripts, and the CLI's options."""
from __future__ import annotations

import asyncio
import subprocess
import sys
from pathlib import Path

import pytest

from planner.strips import Goal
from planner.tasking import Planned
from repl.replay import replay_file
from repl.session import Session
from repl.transcript import TranscriptError, parse


@pytest.fixture(autouse=True)
def crash_dir(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> Path:
    monkeypatch.setenv("DOINSTEAD_DATA_DIR", str(tmp_path / "data"))
    return tmp_path / "data" / "crashes"


def _flaky_step(s: Session, fail_at: set[int]) -> list[int]:
    """Make the session's step raise on the given calls (counted from 0); returns the call counter."""
    calls = [0]
    real = s.step

    def step() -> None:
        calls[0] += 1
        if calls[0] - 1 in fail_at:
            raise RuntimeError("a bug in the physics")
        real()

    s.step = step  # type: ignore[method-assign]
    return calls


def test_a_long_queue_of_goals_already_met_does_not_overflow_the_stack() -> None:
    s = Session("office")
    assert s.say("Go to the Beta desk.") == ["OK."]
    for i in range(3000):  # more than Python's recursion limit
        s.goals.submit(Planned.goal_only(Goal()), f"nothing {i}")
    assert s.run_until_idle(60)
    achieved = [e.text for e in s.log if e.kind == "achieved"]
    assert len(achieved) == 3001 and achieved[-1] == "nothing 2999"
    assert s.say("Go to the Alpha desk.") == ["OK."]  # and the robot still moves afterwards
    assert s.run_until_idle(60) and s.holds(("at", "robot", "alpha_desk"))


def test_the_physics_clock_goes_on_after_an_internal_error(crash_dir: Path, capsys: pytest.CaptureFixture) -> None:
    from repl.app import EventPrinter, _tick

    s = Session("office")
    s.say("Go to the Beta desk.")
    _flaky_step(s, {3})
    printer = EventPrinter(s, color=False)

    async def run_a_while() -> None:
        task = asyncio.create_task(_tick(s, printer))
        await asyncio.sleep(0.6)
        task.cancel()

    asyncio.run(run_a_while())
    out = capsys.readouterr().out
    assert "internal error in the physics clock: RuntimeError: a bug in the physics. The robot stopped." in out
    assert s.time > 0.2  # the clock kept running after the error (about 0.5 s of wall time)
    assert s.idle()  # brought to a safe halt
    crashes = list(crash_dir.glob("crash-*.txt"))
    assert len(crashes) == 1 and "RuntimeError: a bug in the physics" in crashes[0].read_text()


def test_plain_mode_goes_on_after_a_line_that_fails(monkeypatch: pytest.MonkeyPatch,
                                                    capsys: pytest.CaptureFixture) -> None:
    from repl.app import run_plain

    s = Session("office")
    real = s.say

    def say(text: str) -> list[str]:
        if text == "boom":
            raise ValueError("a bug in understanding")
        return real(text)

    s.say = say  # type: ignore[method-assign]
    code = run_plain(s, ["Go to the Beta desk.", "boom", "Go to the Alpha desk."])
    out = capsys.readouterr().out
    assert code == 0
    assert "internal error in handling 'boom': ValueError: a bug in understanding." in out
    assert out.index("you> boom") < out.index("you> Go to the Alpha desk.")  # the line after it was read
    assert "done: go to the Alpha desk" in out  # and done, to the end of the run


def test_a_thousand_false_starts_get_one_reply_and_the_session_goes_on() -> None:
    s = Session("map")
    said = s.say("go to the lake" + ", no, lake" * 1000)
    assert said == ["That is more than 200 words; please say it in shorter parts."]
    assert s.say("Go to the lake, no, the city.") == ["OK."]


@pytest.mark.parametrize("marks", [",,,", "'", "...", "?!", "--"])
def test_marks_without_words_get_a_reply_not_an_ok(marks: str) -> None:
    s = Session("office")
    s.say("Go to the Beta desk.")
    assert s.say(marks) == ["I did not catch any words there."]
    assert s.running() == "goTo(beta_desk)"


# -- transcripts that ask too much -------------------------------------------------------------------

@pytest.mark.parametrize("text, message", [
    ("# world: office\n~ 999999999s\n", "t.transcript:2: a wait of 999999999s is longer than 3600s"),
    ("# world: office\n# limit: 99999s\n", "t.transcript:2: a limit of 99999s is longer than 3600s"),
    ("# world: office\n# seed: " + "9" * 5000 + "\n", "t.transcript:2: bad `# seed:` value '9999999999"),
    ("# world: office\n# seed: -3\n", "t.transcript:2: bad `# seed:` value '-3'"),
])
def test_transcripts_that_ask_too_much_are_refused_at_their_line(text: str, message: str) -> None:
    with pytest.raises(TranscriptError) as err:
        parse(text, "t.transcript")
    assert str(err.value).startswith(message)


def test_a_seed_starts_the_robot_a_little_off_and_the_same_seed_the_same_way() -> None:
    plain, seeded, again = Session("office"), Session("office", seed=7), Session("office", seed=7)
    assert plain.world.robot_pose == Session("office", seed=0).world.robot_pose
    assert seeded.world.robot_pose == again.world.robot_pose != plain.world.robot_pose
    dx, dy = (a - b for a, b in zip(seeded.world.robot_pose[:2], plain.world.robot_pose[:2]))
    assert 0 < max(abs(dx), abs(dy)) <= 0.05
    seeded.say("Go to the Beta desk.")
    assert seeded.run_until_idle(60) and seeded.holds(("at", "robot", "beta_desk"))


def test_a_session_bug_in_a_replay_is_reported_at_its_line_and_the_replay_goes_on(tmp_path: Path,
                                                                                crash_dir: Path) -> None:
    path = tmp_path / "bug.transcript"
    path.write_text("# world: office\n> boom\n> Go to the Beta desk.\n< OK.\n~ until idle\n? (at robot beta_desk)\n")

    class Buggy(Session):
        def say(self, text: str) -> list[str]:
            if text == "boom":
                raise KeyError("a bug")
            return super().say(text)

    result = replay_file(str(path), session_factory=Buggy)
    assert not result.passed
    assert len(result.messages) == 1
    assert result.messages[0].startswith(f"{path}:2: internal error in replaying {path}:2: KeyError: 'a bug'.")
    assert "cannot open world" not in result.messages[0]
    assert list(crash_dir.glob("crash-*.txt"))


# -- the command line ------------------------------------------------------------------------------

def _doinstead(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "repl", *args], capture_output=True, text=True, timeout=60)


def test_version_and_world_where_it_is_not_used() -> None:
    version = _doinstead("--version")
    assert version.returncode == 0 and version.stdout.startswith("doinstead ")
    replay = _doinstead("--world", "kitchen", "replay", "transcripts/office")
    assert replay.returncode == 2
    assert "--world is for the REPL; `replay` does not use it (a transcript names its world in `# world:`)" in replay.stderr
