"""Step and command lines as people say them (tests/repl/step_lines.py), each checked by the facts it leaves or the
steps a lesson learns: several steps in one line, the arm, pronouns, verbs met in an obvious frame, filler."""
from __future__ import annotations

import pytest

from repl.session import Session
from tests.repl.step_lines import COMMANDS, LESSONS, MORE_COMMANDS, Command, Lesson

LIMIT = 240.0  # simulated seconds a line may take


def run(s: Session, line: str) -> list[str]:
    replies = s.say(line)
    assert s.run_until_idle(LIMIT), f"{line!r} did not finish"
    return replies


def command_outcome(case: Command) -> tuple[bool, str]:
    s = Session(case.world)
    for line in case.before:
        run(s, line)
    missing = [x for x in case.ready if x not in s.facts()]
    if missing:
        return False, f"not ready: {missing} missing after {case.before}"
    replies = run(s, case.line)
    facts = s.facts()
    ok = all(f in facts for f in case.holds) and not any(f in facts for f in case.absent)
    return ok, f"{replies} facts={sorted(' '.join(x) for x in facts)}"


def lesson_outcome(case: Lesson) -> tuple[bool, str]:
    s = Session(case.world)
    said = [s.say("I'll teach you to shuffle.")]
    for line in case.lines:
        said.append(run(s, line))
    said.append(s.say("Done."))
    script = s.scripts.get("shuffle")
    steps = tuple(str(c) for c in script.steps) if script else ()
    if script:
        said.append(run(s, "Shuffle."))  # its use: the world is as it began, since a lesson's steps are not done
    facts = s.facts()
    ok = steps == case.steps and all(f in facts for f in case.holds)
    return ok, f"{said} steps={steps} facts={sorted(' '.join(x) for x in facts)}"


@pytest.mark.parametrize("case", COMMANDS + MORE_COMMANDS, ids=lambda c: f"{c.world}-{c.persona}-{c.line}")
def test_a_command_leaves_what_a_listener_expects(case: Command):
    ok, seen = command_outcome(case)
    assert ok, seen


@pytest.mark.parametrize("case", LESSONS, ids=lambda c: f"{c.world}-{c.persona}-{' / '.join(c.lines)}")
def test_a_lesson_learns_the_steps_a_listener_heard(case: Lesson):
    ok, seen = lesson_outcome(case)
    assert ok, seen


def test_a_line_the_robot_reads_as_put_says_so_and_why_lists_the_filler():
    s = Session("office")
    assert s.say("Flump the blue block all the way over on the Alpha desk.") == ["OK.", "(I took 'flump' as 'put'.)"]
    assert "all the way over" in s.readings[-1].skipped


def test_a_colloquial_verb_is_read_as_the_verb_it_means_without_a_guess():
    s = Session("office")
    assert s.say("Pop the blue block all the way over on the Alpha desk.") == ["OK."]
    s.run_until_idle(120)
    assert ("on", "blue_block", "alpha_desk") in s.facts()


def test_them_with_nothing_named_before_still_asks():
    s = Session("kitchen")
    assert s.say("Put them on the plate.") == ["Which things do you mean by 'them'? Name them in the same line."]
