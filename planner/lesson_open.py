"""A lesson said in one line ("To close up, first go to the chair.", "X means ...", "When I say X, I mean ...") is
learnt at once and stays open for more: a line that orders a further step, corrects one or ends the lesson goes to
it; any other line first closes it (kept as it then is) and is then understood as usual."""
from __future__ import annotations

from dataclasses import replace

from nlu import semantics as U
from nlu.continuation import continues
from nlu.semantics import Reading
from planner import teaching
from planner.dialogue import Command, Conversation, Ended, Learn, Rehear, Reply, Teaching
from planner.teaching import Known, Lesson, Taught


def kept_open(lesson: Lesson | None, taught: Taught) -> Lesson | None:
    """The lesson a one-line frame just taught, open for the steps that may follow it; None when it was not
    learnt (its reply says why) or there was none."""
    if lesson is None or taught.learn is None:
        return None
    return replace(lesson, kept=len(lesson.said), learnt=lesson.said)


def goes_on(reading: Reading) -> bool:
    """Whether a line belongs to the lesson said in one line just before: an ending, an edit, an aside, a
    correction, or a step opened by a word that orders it ("then ...", "and the milk", "after that ...")."""
    said = reading.utterance
    if isinstance(said, U.EditLesson) and said.kind == "again" and not continues(reading.said):
        return False  # "Do it again." after "X means ...": nothing was shown to repeat, so it is X again
    if isinstance(said, (U.TeachEnd, U.EditLesson, U.Cancel, U.Halt, U.Negate, U.Fragment)):
        return True
    if isinstance(said, U.Teach) and said.instruction is None:  # "Are you ready?"
        return True
    return reading.corrects is not None or continues(reading.said)


def open_line(reading: Reading, talk: Conversation, known: Known) -> tuple[Command, ...] | None:
    """What a line does to a lesson said in one line and still open: None when it goes on with it (it is then
    taken like any line of a lesson); else the lesson closed, then the line understood again without it."""
    lesson = talk.lesson
    if lesson is None or lesson.kept is None:
        return None
    said = reading.utterance
    if isinstance(said, U.TeachEnd) and not said.steps and said.instruction is None and lesson.said == lesson.learnt:
        # "Done." after "X means ...": nothing more was said, and it was learnt already
        return (Teaching(None), Reply(f"I know how to {lesson.phrase} now."), Ended(lesson.phrase))
    if goes_on(reading):
        return None
    return (*closed(lesson, known), Rehear(reading.said), Ended(lesson.phrase))


def closed(lesson: Lesson, known: Known) -> tuple[Command, ...]:
    """The lesson ended by a line that is no part of it: kept as it is; said so when steps came after its line."""
    if lesson.said == lesson.learnt:
        return (Teaching(None),)  # learnt as it was said, and "OK." said then
    ended, taught = teaching.end(lesson, None, known)
    if ended is None and taught.learn is not None:
        return (Teaching(None, taught.call), Learn(taught.learn, None, f"I take it that was how to {lesson.phrase}."))
    return (Teaching(None), Reply(f"{taught.reply} I keep how to {lesson.phrase} as it was first said."))


def not_understood(lesson: Lesson | None, missed: list[tuple[str, str]]) -> str:
    """The reply to a line that opened a lesson but had steps the robot could not read: the lesson is open, and
    each step missed is named with why ("I'll learn how to make a sweet treat, but I did not understand 'just like
    I used to': I don't know the word 'used'.")."""
    what = lesson.phrase if lesson is not None and lesson.phrase else "do this"
    said = "; ".join(f"'{step}' ({why.rstrip('.')})" for step, why in missed)
    return f"I'll learn how to {what}, but I did not understand {said}. Say it again, or go on."


def partly_understood(lesson: Lesson | None, missed: list[tuple[str, str]], one_line: bool,
                      known: Known) -> tuple[Lesson | None, Taught]:
    """A lesson opened with steps the robot could not read. Opened for steps to follow, it stays open. Said in one
    line ("When I say tidy up, I mean ..."), what was understood of it is learnt and open like any lesson said so
    (a line that is no step of it closes it, and is done); with nothing understood, nothing is learnt, and the
    lesson is open for its steps shown while doing: nothing said next is swallowed undone."""
    if not one_line or lesson is None:
        return lesson, Taught(not_understood(lesson, missed))
    ended, taught = teaching.end(lesson, None, known) if lesson.said else (lesson, None)
    if ended is not None or taught is None or taught.learn is None:
        # nothing learnt: open for the steps to be shown, each done as it is said, so a command said next is
        # done all the same (and is a step if the lesson is ended)
        said = "; ".join(f"'{step}' ({why.rstrip('.')})" for step, why in missed)
        return replace(lesson, while_doing=True, unread=True), Taught(
            f"I did not understand {said}, so I have not learnt how to {lesson.phrase} yet. "
            "Say it again, or show me.")
    return kept_open(lesson, taught), replace(taught, reply=not_understood(lesson, missed))
