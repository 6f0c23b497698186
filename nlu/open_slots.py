"""A thing or place the world has not, asked about ("I don't know a 'storage closet' here. Where should I put
it?"), waits for its answer like any "Which ... do you mean?": the line is read with that phrase as an open slot,
and the answer ("On the Beta desk.") fills it, from among every thing of the slot's kind."""
from __future__ import annotations

from dataclasses import replace
from typing import Callable

from nlu import talk
from nlu.context import Context
from nlu.lexicon import SKIPPED_KINDS, Lexicon, Token
from nlu.semantics import Reading

Read = Callable[[Reading, list[Token]], None]


def wait_for_answer(reading: Reading, tokens: list[Token], lexicon: Lexicon, ctx: Context, read: Read) -> None:
    """`reading`'s question about an unknown phrase made one its answer fills: the instruction with that slot
    open, and the candidates every thing of its kind. Left as it is when the line reads no other way, and in a
    lesson, whose steps are kept as said (the step is said again whole)."""
    if ctx.lesson_steps or reading.problem is None or not reading.problem.reply.endswith("?") or reading.problem.pending:
        return
    unknown = [i for i, t in enumerate(tokens) if t.kind == "UNKNOWN" and talk.in_slot(tokens, i)]
    if not unknown:
        return
    start = end = unknown[0]
    while start > 0 and tokens[start - 1].kind in ("UNKNOWN", "DET"):
        start -= 1
    while end + 1 < len(tokens) and tokens[end + 1].kind == "UNKNOWN":
        end += 1
    opened = [*tokens[:start], Token("SOMETHING", "something"), *tokens[end + 1:]]
    if any(t.kind == "UNKNOWN" for t in opened if t.kind not in SKIPPED_KINDS):
        return
    trial = Reading(said=reading.said)
    read(trial, opened)
    ins = trial.resolved
    if trial.problem is not None or ins is None or trial.steps:
        return
    slot = next((i for i, a in enumerate(ins.args) if a.ref.pronoun == "something" and a.symbol is None), None)
    if slot is None:
        return
    kind = ins.args[slot].sem_type
    candidates = tuple(e.symbol for e in lexicon.entities if e.sem_type == kind or kind == "any")
    if candidates:
        reading.problem = replace(reading.problem, pending=(ins, slot), candidates=candidates)
