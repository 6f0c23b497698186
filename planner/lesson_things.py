"""What a lesson is about while its steps are read: the things its name stands for (issue 23).

A lesson named with things ("hide a brick", "relocate the red block") has steps that speak of them without naming
them again: "Pick it up." as the first step is the thing the lesson is about, and a step that says the lesson's own
verb ("like hide the blue brick", "Example: check the office.") is an example of the lesson, not a step of it (taken
as a step, the script would call itself without end). The example says which thing the lesson was shown with.

Each thing of the name is, in this order: the one the name said ("the red block"); the one an example said; else,
for a thing said as "a brick", a stand-in of that kind, so a step's "it" or "the brick" has something to be (the
script's parameter takes its place when the lesson is learnt)."""
from __future__ import annotations

from typing import Callable, Protocol, Sequence

from nlu import Context, Instruction, Lexicon, understand
from nlu.grounding import resolve_instruction
from nlu.opening_forms import said_inside
from nlu.lexicon import Entity
from nlu.semantics import Arg, Problem
from planner.library import GOAL_PHRASES, GOALS, PRIMITIVES

Where = Callable[[str], "str | None"]


class Lesson(Protocol):
    """What is read here of a lesson (planner/teaching.py's Lesson, which imports this module)."""

    action: str
    said: tuple[str, ...]
    named: Instruction | None

    def place(self, thing: str) -> str | None: ...


def examples(said: Sequence[str], action: str, lexicon: Lexicon, where: Where) -> list[Instruction]:
    """The examples of the lesson `action` said among its lines, in order: a line (or part of one) that asks for the
    lesson's own action."""
    out: list[Instruction] = []
    for text in said:
        reading = understand(text, lexicon, Context(where=where, teaching=True, lesson_steps=True))
        if reading.problem is not None:
            continue
        for ins in reading.steps or ([reading.resolved] if reading.resolved is not None else []):
            if is_example(ins, action):
                out.append(ins)
    return out


def is_example(ins: Instruction | None, action: str) -> bool:
    """Whether a step says the lesson's own action, a verb the robot was not built with: an example of the lesson,
    never a step of it. (A built-in script's lesson that calls itself, "approach the Beta desk" by approaching the
    Alpha desk, is refused as calling itself without end.)"""
    return ins is not None and bool(action) and ins.action == action and _new(action)


def _new(action: str) -> bool:
    return action not in PRIMITIVES and action not in GOALS and action not in GOAL_PHRASES


def _stand_in(arg: Arg, entities: Sequence[Entity]) -> str | None:
    """A thing of the kind "a brick" says (the first of the world's), for a lesson shown with no one thing."""
    head = arg.ref.head
    if arg.ref.definite or arg.ref.pronoun or not head:
        return None
    return next((e.symbol for e in entities if head == e.kind or head in e.synonyms), None)


def _named(ins: Instruction, lexicon: Lexicon, where: Where) -> tuple[str | None, ...]:
    """Each of the name's things that it says as one thing ("the red block"); None for the others."""
    out: list[str | None] = []
    for arg in ins.args:
        if arg.symbol or not arg.ref.definite or arg.ref.pronoun:
            out.append(arg.symbol)
            continue
        got = resolve_instruction(Instruction(ins.action, (arg,), ins.verb), lexicon, Context(where=where), {})
        out.append(None if isinstance(got, Problem) else got.args[0].symbol)
    return tuple(out)


def named_things(lesson: Lesson, lexicon: Lexicon) -> tuple[Entity, ...]:
    """The things a lesson's name says as one thing each ("stash the red box"): what a first step's "it" is while
    the lesson is shown (its steps done as they are said)."""
    said = _named(lesson.named, lexicon, lesson.place) if lesson.named is not None else ()
    return tuple(e for x in said if x for e in lexicon.entities if e.symbol == x)


def lesson_things(lesson: Lesson, lexicon: Lexicon) -> tuple[str | None, ...]:
    """The thing each of the lesson's name's things stands for while its steps are read (see the module's note)."""
    named = lesson.named
    if named is None or not named.args:
        return ()
    said = list(_named(named, lexicon, lesson.place))
    shown = examples(lesson.said, lesson.action, lexicon, lesson.place)
    example = next((ins for ins in shown if len(ins.args) == len(named.args)), None)
    for k, arg in enumerate(named.args):
        if said[k] is None and example is not None:
            said[k] = example.args[k].symbol
        if said[k] is None:
            said[k] = _stand_in(arg, lexicon.entities)
    return tuple(said)


def lesson_context(lesson: Lesson, lexicon: Lexicon) -> Context:
    """The context a lesson's steps are read in: the world as teaching began, with the lesson's things mentioned
    (the referents of a first step's "it") and winning a tie, and the lesson's own action (a step saying it is an
    example)."""
    ctx = Context(where=lesson.place, lesson_action=lesson.action)
    things = tuple(x for x in lesson_things(lesson, lexicon) if x)
    for symbol in things:
        entity = next((e for e in lexicon.entities if e.symbol == symbol), None)
        if entity is not None:
            ctx.discourse.mention(entity)
    for entity in said_inside(lesson.named, lexicon) if lesson.named is not None else ():
        ctx.discourse.mention(entity)  # "send the orange star block home", learnt whole: its steps' "it"
    ctx.salient = things
    return ctx
