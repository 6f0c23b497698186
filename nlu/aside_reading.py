"""A line read without the clauses in it that add no step (nlu/aside_clauses.py): the reading stands when it is
whole, and says what it skipped; a line of a lesson that is only such talk is heard as an aside, no step."""
from __future__ import annotations

from typing import Callable

from nlu.aside_clauses import cut_asides
from nlu.context import Context
from nlu.lexicon import Lexicon
from nlu.semantics import Fragment, Halt, Instruct, Reading, Sequence, SwapFoods, Teach

Read = Callable[[str], Reading]
STEP_KINDS = (Instruct, Fragment, Sequence, SwapFoods)  # what a lesson takes as a step


def read_around_asides(text: str, lexicon: Lexicon, ctx: Context, read: Read) -> Reading | None:
    """The reading of `text` without its asides; None when it has none, or when without them it is not read
    whole (then the line is read as it was said: "put the block where the cup is" names a place)."""
    cut = cut_asides(text, lexicon, ctx)
    if cut is None:
        return None
    if not cut.plain:  # "Oh, they loved that.": in a lesson, heard and no step; elsewhere, talk as ever
        if not ctx.teaching:
            return None
        # said to the learner, as "Are you ready?" is: the lesson answers "I'm listening: show me the next step ..."
        return Reading(said=text, utterance=Teach(None, text=text, words=tuple(cut.asides)),
                       skipped=list(cut.asides), notes=[f"an aside, no step: {listed(list(cut.asides))}"])
    told = set(ctx.told)  # the guesses announced: a reading that does not stand must not use them up
    trial = read(cut.plain)
    after_trial = set(ctx.told)
    _set(ctx.told, told)
    if trial.talk or isinstance(trial.utterance, Halt) or trial.problem is not None and not _a_step(trial, ctx):
        return None  # "Sorry, where are you?": no step left
    as_said = read(text)  # read as it was said too: when that comes to the same, it stands, and so its replies
    if as_said.problem is None and not as_said.talk and (trial.problem is not None or _same(as_said, trial)):
        as_said.notes.append(f"the same without the aside {listed(list(cut.asides))}")
        return as_said
    _set(ctx.told, after_trial)
    trial.said = text
    trial.skipped = [*cut.asides, *trial.skipped]
    trial.asides = list(cut.asides)
    trial.notes.append(f"read without the aside {listed(list(cut.asides))}: {cut.plain!r}")
    return trial


def listed(words: list[str]) -> str:
    """'a', 'a' and 'b', 'a', 'b' and 'c'."""
    quoted = [f"'{w}'" for w in words]
    return quoted[0] if len(quoted) == 1 else ", ".join(quoted[:-1]) + f" and {quoted[-1]}"


def _a_step(trial: Reading, ctx: Context) -> bool:
    """A step of a lesson, read alone ("Then the grapes"): what it means is settled with the steps before it."""
    return ctx.teaching and isinstance(trial.utterance, STEP_KINDS) and trial.problem is not None \
        and not trial.problem.candidates and not trial.problem.pending


def _set(told: set[tuple[str, str]], to: set[tuple[str, str]]) -> None:
    told.clear()
    told.update(to)


def _same(a: Reading, b: Reading) -> bool:
    """Two readings that come to the same: of the same kind, with the same instructions and lesson frame."""
    def frame(r: Reading) -> tuple[str, ...]:
        u = r.utterance
        return (type(u).__name__, str(getattr(u, "instruction", None)), *map(str, getattr(u, "steps", ())))
    return frame(a) == frame(b) and str(a.resolved) == str(b.resolved) and str(a.negated) == str(b.negated) \
        and list(map(str, a.steps)) == list(map(str, b.steps))


def skipped_remark(reading: Reading) -> str | None:
    """What the robot says of the asides it left out of a line it acts on: "(I skipped 'cuz it's funnier'.)"."""
    return f"(I skipped {listed(reading.asides)}.)" if reading.asides else None
