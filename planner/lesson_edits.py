"""Edits of a lesson as it is taught (issue 23): the last step taken back or skipped, done again, or the step
before it corrected. Pure: each takes the lesson (a value) and gives the lesson after it, with the steps it
took back and the steps to do now when the lesson is shown while doing; or what to say when it cannot."""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import assert_never

from nlu import Context, Instruction
from nlu.semantics import EditLesson, Problem
from planner.phrasing import describe
from planner.lesson_things import lesson_context
from planner.teaching import Known, Lesson, replay


@dataclass(frozen=True)
class Edited:
    """A lesson edited: the lesson after it, what was said of it, the steps taken back (the last first) and
    the steps to do now, in order, when the lesson is shown while doing."""

    lesson: Lesson
    reply: str
    undone: tuple[Instruction, ...] = ()
    redo: tuple[Instruction, ...] = ()


Steps = list[tuple[Instruction | None, tuple[int, ...]]]


def edit_lesson(lesson: Lesson, said: EditLesson, known: Known) -> Edited | str:
    """The lesson after the edit `said`, or why it cannot be made."""
    steps = _steps(lesson, lesson.said, known)
    if isinstance(steps, str):
        return steps
    if not steps:
        return f"There is no step yet: show me the first step of how to {lesson.phrase}."
    match said.kind:
        case "scratch" | "skip":
            return take_back(lesson, steps, known, said.kind == "skip")
        case "again":
            return again(lesson, steps, said.times, known)
        case "before":
            return before(lesson, steps, said.rest, known)
        case "reorder":
            return reorder(lesson, steps, said.rest, known)
        case _:
            assert_never(said.kind)


def _steps(lesson: Lesson, said: tuple[str, ...], known: Known) -> Steps | str:
    """The lesson's steps with what was said for each; no step of None (what was said before the first)."""
    found = replay(said, known.lexicon, lesson_context(lesson, known.lexicon), lenient=True)
    if isinstance(found, Problem):
        return found.reply.split(": ", 1)[-1]
    return [(st.ins, st.said) for st in found if st.ins is not None]


def _without(lesson: Lesson, dropped: tuple[int, ...], added: tuple[str, ...] = (), at: int | None = None) -> Lesson:
    """The lesson without the things said at `dropped`, and with `added` said at `at` (else at its end)."""
    kept = [text for i, text in enumerate(lesson.said) if i not in dropped]
    where = len(kept) if at is None else at - sum(1 for i in dropped if i < at)
    return replace(lesson, said=(*kept[:where], *added, *kept[where:]), taken_back=())


def take_back(lesson: Lesson, steps: Steps, known: Known, skip: bool) -> Edited:
    """'Scratch that last step.' / 'Skip that.': the last step and its corrections are left out."""
    last, said_for = steps[-1]
    assert last is not None
    done = "skipped" if skip else "took back"
    kept = replace(_without(lesson, said_for), taken_back=tuple(lesson.said[i] for i in said_for))
    return Edited(kept, f"OK, I {done} the step '{describe(last, known.labels)}'.", (last,))


def again(lesson: Lesson, steps: Steps, times: int, known: Known) -> Edited:
    """'Do that twice.' / 'Again.': the last step, as said (with its corrections), `times` in all."""
    last, said_for = steps[-1]
    assert last is not None
    more = max(1, times - 1)
    texts = tuple(lesson.said[i] for i in said_for)
    said = f"{more + 1} times" if more > 1 else "again"
    return Edited(replace(lesson, said=(*lesson.said, *texts * more)),
                  f"OK, I will {describe(last, known.labels)} {said}.", (), (last,) * more)


def before(lesson: Lesson, steps: Steps, rest: str, known: Known) -> Edited | str:
    """'No, before that, approach the Beta desk.': the step before the last is corrected by `rest` (a whole
    step, or the part of it that changes), and the last step comes after it again."""
    if len(steps) < 2:
        return _inserted(lesson, steps, rest, known)
    (earlier, first), (last, second) = steps[-2], steps[-1]
    assert earlier is not None and last is not None
    # As a correction of that step, said right after it; else (a step of another kind) in its place.
    for tried in (_without(lesson, (), (f"actually, {rest}",), second[0]),
                  _without(lesson, first, (rest,), first[0])):
        found = _steps(tried, tried.said, known)
        if isinstance(found, list) and len(found) == len(steps) and found[-1][0] == last \
                and found[-2][0] is not None and found[-2][0] != earlier:
            now = found[-2][0]
            assert now is not None
            return Edited(tried, f"OK, the step before that is now '{describe(now, known.labels)}'.",
                          (last, earlier), (now, last))
    return f"I could not make '{rest.rstrip('.')}' the step before that."


def _inserted(lesson: Lesson, steps: Steps, rest: str, known: Known) -> Edited | str:
    """'No, before that, go to the door.' after the first step: a whole step, done before it."""
    (last, said_for), = steps
    assert last is not None
    tried = _without(lesson, (), (rest,), said_for[0])
    found = _steps(tried, tried.said, known)
    if not isinstance(found, list) or len(found) != 2 or found[1][0] != last or found[0][0] is None:
        return "There is no step before that one; say the step again instead."
    now = found[0][0]
    assert now is not None
    return Edited(tried, f"OK, before that I will {describe(now, known.labels)}.", (last,), (now, last))


def reorder(lesson: Lesson, steps: Steps, rest: str, known: Known) -> Edited | str:
    """'Actually, the river first, then the park.' / 'The other way round.': the last steps, each named by
    what changes in it, said again in the order given; what was said for them is left out."""
    named = [r for r in rest.split("\n") if r] or None
    count = len(named) if named else 2
    if len(steps) < count:
        return "There are not that many steps to put in another order."
    last = steps[-count:]
    order = list(reversed(last)) if named is None else _by_names(lesson, last, named, known)
    if order is None:
        return f"I could not tell which steps you mean by {' and '.join(repr(n) for n in named or ())}."
    dropped = tuple(i for _, said_for in last for i in said_for)
    texts = tuple(describe(ins, known.labels) + "." for ins, _ in order if ins is not None)
    tried = _without(lesson, dropped, texts)
    found = _steps(tried, tried.said, known)
    if not isinstance(found, list) or [_key(ins) for ins, _ in found[-count:]] != [_key(ins) for ins, _ in order]:
        return "I could not put those steps in that order."
    said = ", then ".join(describe(ins, known.labels) for ins, _ in order if ins is not None)
    return Edited(tried, f"OK, I will {said}.", tuple(ins for ins, _ in reversed(last) if ins is not None),
                  tuple(ins for ins, _ in order if ins is not None))


def _by_names(lesson: Lesson, last: Steps, named: list[str], known: Known) -> Steps | None:
    """The steps of `last` in the order `named` names them ('the river' names the step going to the river: said
    as its correction, it gives that step again), or None when a name fits no step or two names one step."""
    order: Steps = []
    for name in named:
        fits = [step for step in last if step not in order and _names(lesson, step, name, known)]
        if not fits:
            return None
        order.append(fits[0])
    return order if len(order) == len(last) else None


def _names(lesson: Lesson, step: tuple[Instruction | None, tuple[int, ...]], name: str, known: Known) -> bool:
    ins = step[0]
    if ins is None:
        return False
    text = describe(ins, known.labels) + "."
    found = _steps(lesson, (text, f"actually, {name}"), known)
    return isinstance(found, list) and len(found) == 1 and _key(found[0][0]) == _key(ins)


def _key(ins: Instruction | None) -> tuple[str, tuple[str | None, ...]] | None:
    """A step as what it does (its action and the things it names), whatever words named them."""
    return None if ins is None else (ins.action, tuple(a.symbol for a in ins.args))
