"""Lessons used afterwards with other arguments and in other states do what the person meant (issue 23, item 4):
each lesson of tests/repl/lessons_general.toml is taught through the Session, the world set up, the lesson used,
and the facts read off the world; the expected facts must not hold before the use."""
from __future__ import annotations

from pathlib import Path

import pytest

from repl.lessons_study import STEP_LIMIT, Lesson, load
from repl.session import Session

LESSONS = load(Path(__file__).with_name("lessons_general.toml"))

# Not yet (2026-12-21): each with what is missing. strict: a lesson that starts to pass says so, and leaves this list.
# (The map's lessons with a direction or a count in their names left it: those are parameters, nlu/lessons.py.)
NOT_YET = {
    "kitchen-dish-out-while-holding": "'dish out': 'out' is not known (words: worktree stepwords/frames)",
    "tools-knock-with-it": "'knock' is a built-in word for hitting: the lesson ends at its first step",
}


def _say_all(session: Session, lines: tuple[str, ...], replies: list[str]) -> None:
    for k, line in enumerate(lines):
        if line.startswith("~ "):
            session.advance(float(line[2:]))
            continue
        if line.startswith("! "):
            replies.append(session.inject(line[2:]))
            continue
        replies.extend(session.say(line))
        if k + 1 >= len(lines) or not lines[k + 1].startswith("~ "):
            session.run_until_idle(STEP_LIMIT)


def _missing(lesson: Lesson, session: Session) -> list[str]:
    facts = session.facts()
    return ([" ".join(f) for f in lesson.expect if f not in facts]
            + ["not " + " ".join(f) for f in lesson.expect_not if f in facts])


def outcome(lesson: Lesson) -> tuple[list[str], list[str], list[str]]:
    """What was missing before the use, what is missing after it, and the replies."""
    session = Session(lesson.world)
    replies: list[str] = []
    _say_all(session, lesson.teach, replies)
    _say_all(session, lesson.setup, replies)
    before = _missing(lesson, session)
    _say_all(session, lesson.use, replies)
    return before, _missing(lesson, session), replies


@pytest.mark.parametrize("lesson", [
    pytest.param(lesson, marks=pytest.mark.xfail(reason=NOT_YET[lesson.id], strict=True)) if lesson.id in NOT_YET
    else lesson for lesson in LESSONS], ids=[lesson.id for lesson in LESSONS])
def test_a_lesson_used_with_other_arguments_or_in_another_state_does_what_was_meant(lesson):
    before, after, replies = outcome(lesson)
    assert before, "the expected facts held before the lesson was used: the use would prove nothing"
    assert not after, f"missing {after}; replies: {replies[-6:]}"


if __name__ == "__main__":
    learnt = 0
    for lesson in LESSONS:
        before, after, replies = outcome(lesson)
        learnt += bool(before) and not after
        print(f"{'ok  ' if before and not after else 'MISS'} {lesson.id}: {'; '.join(after) or '-'}"
              f"{'' if before else ' (held before)'} | {' / '.join(replies[-4:])}", flush=True)
    print(f"{learnt} of {len(LESSONS)}")
