"""What the conversation does about an edit of the lesson being taught: the lesson edited (planner/
lesson_edits.py) and, when it is shown while doing, what the steps taken back did put back in the world
(paper §3.6's undo, by planner/undo.py) and the steps that come after done again."""
from __future__ import annotations

from dataclasses import replace
from typing import Callable, Mapping, assert_never

import re

from nlu import Context, understand
from nlu import semantics as U
from nlu.lesson_lines import staying
from nlu.semantics import EditLesson, Reading
from planner.course import Planned
from planner.dialogue import (
    Cancel, Command, Conversation, Emit, Part, Rehear, Reply, Scene, Shown, Submit, Teaching, Undo,
)
from planner.instructing import Planning, instruct
from planner.lesson_edits import Edited, edit_lesson
from planner.phrasing import describe
from planner.strips import Fact, Goal, fact_str
from nlu.context import Context
from nlu.semantics import Problem
from planner.lesson_things import lesson_context
from planner.teaching import Known, Lesson, replay
from planner.undo import undo_goal


def edited(said: EditLesson, scene: Scene, talk: Conversation, planner: Planning, known: Known) -> tuple[Command, ...]:
    """'Scratch that last step.', 'Skip that.', 'Do that twice.', 'No, before that, ...' in a lesson."""
    lesson = talk.lesson
    if lesson is None:  # nlu hears lesson edits only while a lesson goes on
        return (Reply("I am not learning anything now."),)
    got = edit_lesson(lesson, said, known)
    if isinstance(got, str):
        return (Reply(got),)
    then = _step_after(said, known, lesson.place) if said.kind in ("scratch", "skip") else None
    meant = (Rehear(then),) if then else ()  # "Undo that! Put the cup on the tray.": the step meant instead
    if not lesson.while_doing or len(talk.shown) < len(got.undone):
        return (Teaching(got.lesson), Reply(got.reply), *meant)
    return (*_in_the_world(got, said, scene, talk, planner), *meant)


def _step_after(said: EditLesson, known: Known, where: Callable[[str], str | None]) -> str | None:
    """What followed the edit in its line when it is a step ("..., put the blue block on the Alpha desk"); an
    aside ("the box can stay where it was", "no milk tonight") is none. The step may follow an aside."""
    rest = staying(said.rest) or said.rest  # "don't put it down. keep holding it and wait at the Beta desk."
    starts = [0, *(m.end() for m in re.finditer(r"[.!?;,]+\s*", rest))]
    for start in starts:
        text = rest[start:].strip()
        if not text:
            return None
        reading = understand(text, known.lexicon, Context(where=where, teaching=True))
        if reading.problem is None and not reading.talk and isinstance(reading.utterance, (U.Instruct, U.Sequence)):
            return text
    return None


def _in_the_world(got: Edited, said: EditLesson, scene: Scene, talk: Conversation,
                  planner: Planning) -> tuple[Command, ...]:
    """A lesson shown while doing: the steps taken back are stopped and what they did put back, then the
    steps to do now are done; the lesson changes only if they can be."""
    back = talk.shown[len(talk.shown) - len(got.undone):]
    redo: tuple[Command, ...] = ()
    if got.redo:
        acted = instruct(Reading(said=said.text), list(got.redo), scene, talk, planner)
        if not acted.ok:
            return tuple(c for c in acted.commands if isinstance(c, Reply))
        if not any(isinstance(c, Submit) for c in acted.commands):  # the same step, still under way
            return (Reply("I am still doing that step; say \"again\" when it is done."),)
        redo = tuple(c for c in acted.commands if not isinstance(c, (Reply, Emit)))
    stop = tuple(Cancel(p.task) for p in reversed(back) if p.task in scene.pending)
    goal, cannot = _undo_of(back, scene.at.facts)
    put_back = _put_back(goal, scene.labels)
    undo: tuple[Command, ...] = ()
    if goal is not None and planner.plan(scene.at.facts, goal) is not None:
        undo = (Undo(Planned.goal_only(goal), put_back),)
    elif goal is not None:
        cannot = (f"I cannot {put_back} from here", *cannot)
    keep = len(talk.shown) - len(back)
    reply = _said(got, said, put_back if undo else None, cannot, scene.labels)
    return (Reply(reply), *stop, *undo, Teaching(got.lesson), *redo, Shown(keep))


def _undo_of(back: tuple[Part, ...], now: frozenset[Fact]) -> tuple[Goal | None, tuple[str, ...]]:
    """What putting back what the tasks `back` did asks for (None: nothing), from the state their first begun
    one started in; and what cannot be undone."""
    begun = [p.task for p in back if p.task.start_facts is not None]
    if not begun or begun[0].start_facts is None:
        return None, ()
    executed = tuple(step for task in begun for step in task.standing().executed)
    found = undo_goal(begun[0].start_facts, now, Goal(), executed)
    cannot = tuple(f"I cannot undo {fact_str(f)}" for f in sorted(found.irreversible))
    return (found.goal if found.needed else None), cannot


def _put_back(goal: Goal | None, labels: Mapping[str, str]) -> str:
    """'put the red block back on the Alpha desk': what the undo goal asks, in words."""
    if goal is None:
        return ""
    name = lambda x: labels.get(x, "the " + x.replace("_", " "))  # noqa: E731
    placed = {f[1] for f in goal.holds if f[0] == "on"} | {f[2] for f in goal.holds if f[0] == "holding"}
    said = [f"put {name(f[1])} back on {name(f[2])}" for f in sorted(goal.holds) if f[0] == "on"]
    said += [f"pick {name(f[2])} up again" for f in sorted(goal.holds) if f[0] == "holding"]
    said += [f"make {fact_str(f)} hold again" for f in sorted(goal.holds) if f[0] not in ("on", "holding")]
    said += [f"undo {fact_str(f)}" for f in sorted(goal.absent) if not placed & set(f[1:])]
    return " and ".join(said)


def _said(got: Edited, said: EditLesson, put_back: str | None, cannot: tuple[str, ...],
          labels: Mapping[str, str]) -> str:
    """What the robot says of the edit it makes in the world."""
    steps = [describe(ins, labels) for ins in got.redo]
    match said.kind:
        case "scratch" | "skip":
            undone = f"I'll {put_back}" if put_back else "it left nothing to put back"
            text = f"OK, I {'skipped' if said.kind == 'skip' else 'took back'} that step: {undone}."
        case "again":
            text = got.reply
        case "before":
            first = f"I'll {put_back}, then {steps[0]}" if put_back else f"I'll {steps[0]}"
            text = f"{got.reply.rstrip('.')}: {first}, then {steps[1]} again."
        case "reorder":
            text = f"{got.reply.rstrip('.')}" + (f", once I {put_back}." if put_back else ".")
        case _:
            assert_never(said.kind)
    return " ".join((text, *(f"{c}." for c in cannot)))


def taken_back_done_again(before: Lesson, after: Lesson, said: str, scene: Scene, talk: Conversation,
                          planner: Planning, known: Known) -> tuple[Command, ...] | None:
    """A lesson shown while doing, a correction said right after a step was taken back ("We'll use the grapes
    instead."): it corrects the step taken back, so that step, corrected, is done as a new one (the step before
    it stays as it is, in the world too); None when `after` took the line as anything else."""
    if not before.taken_back or after.said[:len(before.said)] != before.said \
            or len(after.said) != len(before.said) + len(before.taken_back) + 1:
        return None
    got = replay(after.said, known.lexicon, lesson_context(after, known.lexicon), lenient=True)
    if isinstance(got, Problem) or not got or got[-1].ins is None:
        return None
    acted = instruct(Reading(said=said), [got[-1].ins], scene, replace(talk, parts=()), planner)
    return (Teaching(after), *acted.commands, Shown(len(talk.shown))) if acted.ok else acted.commands


def shown_with_the_end(lesson: Lesson | None, steps: tuple[str, ...], scene: Scene, talk: Conversation,
                       planner: Planning, known: Known) -> tuple[Command, ...]:
    """'Put the cup on the shelf. Done.' in a lesson shown while doing: the last steps, said with the ending,
    are carried out like every step before them (the ending then keeps them in the script)."""
    if lesson is None or not lesson.while_doing or not steps:
        return ()
    got = replay((*lesson.said, *steps), known.lexicon, lesson_context(lesson, known.lexicon), lenient=True)
    if isinstance(got, Problem):
        return ()
    now = [st.ins for st in got if st.ins is not None and st.settled and min(st.said) >= len(lesson.said)]
    if not now:
        return ()
    acted = instruct(Reading(said=", ".join(steps)), now, scene, talk, planner)
    return tuple(c for c in acted.commands if not isinstance(c, (Reply, Emit))) if acted.ok else ()
