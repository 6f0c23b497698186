"""Edits of a lesson as it is taught (issue 23), as pure functions of the lesson value, and heard only in one."""
from __future__ import annotations

from nlu import Context, understand
from nlu.lesson_edits import lesson_edit
from nlu.semantics import EditLesson
from planner.lesson_edits import Edited, edit_lesson
from planner.teaching import Known, Lesson, prune
from repl.session import Session

_SAID = ("First, approach the Beta desk.", "Actually, use the Alpha desk.", "Then, grab the blue block.")


def _known() -> Known:
    s = Session("office")
    return Known(s.lexicon, s.scripts, frozenset(s.world.primitives()), s.known.labels)


def _lesson(*said: str) -> Lesson:
    return Lesson("retrieveFrom", "retrieve something from the alpha desk", said=said,
                  where=(("blue_block", "beta_desk"), ("red_block", "alpha_desk")))


def _steps(lesson: Lesson, known: Known) -> list[str]:
    got = prune(lesson.said, known.lexicon, Context(where=lesson.place))
    assert isinstance(got, list)
    return [str(x) for x in got]


def _edit(text: str, lesson: Lesson, known: Known) -> Edited:
    said = lesson_edit(text)
    assert said is not None, text
    got = edit_lesson(lesson, said, known)
    assert isinstance(got, Edited), got
    return got


def test_each_everyday_variant_is_heard_as_its_edit():
    kinds = {"Scratch that last step.": "scratch", "Undo that.": "scratch", "Take that back, please.": "scratch",
             "Forget that step.": "scratch", "Never mind that step.": "scratch", "Oops, skip that.": "skip",
             "Do that twice.": "again", "Again.": "again", "Do that one more time.": "again",
             "No, before that, approach the Beta desk.": "before"}
    for text, kind in kinds.items():
        said = lesson_edit(text)
        assert said is not None and said.kind == kind, text
    assert lesson_edit("Do it three times.") == EditLesson(text="Do it three times.", words=("do", "it", "three", "times"),
                                                           kind="again", times=3)
    assert lesson_edit("No, before that, approach the Beta desk.").rest == "approach the Beta desk."  # type: ignore[union-attr]
    assert lesson_edit("Grab the red block again.") is None and lesson_edit("Go to the Beta desk.") is None


def test_edits_are_heard_only_in_a_lesson():
    s = Session("office")
    assert not isinstance(understand("Undo that.", s.lexicon, Context()).utterance, EditLesson)
    assert isinstance(understand("Undo that.", s.lexicon, Context(teaching=True)).utterance, EditLesson)


def test_scratch_takes_the_whole_last_step_back_with_its_correction_and_changes_nothing_else():
    known = _known()
    lesson = _lesson(*_SAID)
    got = _edit("Scratch that last step.", lesson, known)
    assert got.lesson.said == _SAID[:2] and lesson.said == _SAID  # a new value; the old one is as it was
    assert _steps(got.lesson, known) == ["approach(alpha_desk)"]
    again = _edit("Undo that.", got.lesson, known)
    assert again.lesson.said == () and [str(x) for x in again.undone] == ["approach(alpha_desk)"]
    assert edit_lesson(again.lesson, EditLesson(kind="skip"), known) == \
        "There is no step yet: show me the first step of how to retrieve something from the alpha desk."


def test_again_repeats_the_last_step_as_often_as_said():
    known = _known()
    got = _edit("Do that three times.", _lesson(*_SAID), known)
    assert _steps(got.lesson, known) == ["approach(alpha_desk)", *["graspObject(blue_block)"] * 3]
    assert [str(x) for x in got.redo] == ["graspObject(blue_block)"] * 2
    once = _edit("Again.", _lesson(*_SAID[:2]), known)  # the step with its correction, once more
    assert _steps(once.lesson, known) == ["approach(alpha_desk)"] * 2


def test_before_that_corrects_the_step_before_the_last_by_a_part_or_a_whole_step():
    known = _known()
    got = _edit("No, before that, the Beta desk.", _lesson(*_SAID), known)
    assert _steps(got.lesson, known) == ["approach(beta_desk)", "graspObject(blue_block)"]
    assert [str(x) for x in got.undone] == ["graspObject(blue_block)", "approach(alpha_desk)"]
    assert [str(x) for x in got.redo] == ["approach(beta_desk)", "graspObject(blue_block)"]
    other = _edit("No, before that, grab the red block.", _lesson(*_SAID), known)  # another kind of step
    assert _steps(other.lesson, known) == ["graspObject(red_block)", "graspObject(blue_block)"]
    # After the first step there is none before it to correct: the step said is put before it (issue 23: "no,
    # before that, go to the door")
    one = _edit("Before that, grab the red block.", _lesson(_SAID[0]), known)
    assert _steps(one.lesson, known) == ["graspObject(red_block)", "approach(beta_desk)"]
    assert [str(x) for x in one.redo] == ["graspObject(red_block)", "approach(beta_desk)"]


def test_a_lesson_shown_while_doing_undoes_the_step_taken_back_and_never_stays_halted():
    s = Session("office")
    s.say("Forget how to retrieve something.")
    for line in ("Let me show you how to retrieve something from the Alpha desk.", "Approach the Alpha desk.",
                 "Grab the red block."):
        assert s.say(line) == ["OK."]
        s.run_until_idle(60)
    assert s.say("Scratch that last step.") == ["OK, I took back that step: I'll put the red block back on the "
                                                "Alpha desk."]
    assert not s.talk.halted and not s.goals.paused
    s.run_until_idle(60)
    assert s.holds(("on", "red_block", "alpha_desk")) and len(s.talk.shown) == 1
    assert s.say("That is how you retrieve the block from the Alpha desk.") == ["OK."]
    assert [str(x) for x in s.scripts["retrieveFrom"].steps] == ["approach(?y)"]
