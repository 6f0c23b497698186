"""When the second reader is asked (nlu/second_reader.py): a line the grammar could not read, said as an
instruction, outside a lesson and with no question waiting. Its proposal goes on the Reading; the policy asks
"Do you want me to ...?" and a yes says the proposed line again."""
from __future__ import annotations

from typing import Callable

from nlu.context import Context
from nlu.lexicon import SKIPPED_KINDS, Lexicon
from nlu.second_reader import propose
from nlu.semantics import Reading
from nlu.taught import said_in_part


def read_second(reading: Reading, text: str, lexicon: Lexicon, ctx: Context,
                read: Callable[[str], Reading]) -> Reading:
    problem = reading.problem
    if problem is None or problem.pending or problem.candidates or reading.question or reading.talk \
            or ctx.teaching or ctx.lesson_steps or (ctx.question is not None and ctx.question.pending):
        return reading
    if said_in_part(reading.unknown, lexicon.taught) is not None:  # a taught phrase said in part is said so
        return reading
    tokens = [t for t in lexicon.tag(text) if t.kind not in SKIPPED_KINDS]
    proposal = propose(reading, tokens, lexicon, read)
    if proposal is not None:
        reading.proposal = proposal.instruction
        reading.proposed = proposal.said
        reading.notes.append(f"the grammar could not read the line; the second reader offers '{proposal.said}'"
                             + (f", leaving {', '.join(repr(w) for w in proposal.left)}" if proposal.left else ""))
        reading.unknown = list(dict.fromkeys([*reading.unknown, *proposal.left]))
    return reading
