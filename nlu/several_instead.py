"""'Put the red block on the Beta desk.' ... 'Actually, both blocks.' / 'No, the red block and the blue block.':
a correction that names several things is the corrected instruction done with each of them in turn. Each thing is
read as a correction of its own ('Actually, the red block', 'Actually, the blue block'), so each is resolved
and fitted to the task as any correction is; the readings are then one sequence."""
from __future__ import annotations

from dataclasses import replace
from typing import Callable

from nlu.context import Context
from nlu.lexicon import Lexicon, Token
from nlu.quantified import count_out
from nlu.semantics import Reading

_LEADS = ("EDIT", "NO", "WAIT", "FILLER", "COMMA", "SKIP")
_THING = ("DET", "ADJ", "NAME", "NOUN", "FOOD", "OTHER", "ONE", "GENERIC")
_TAILS = ("SKIP", "COMMA", "FILLER")  # "..., please", "... too"


def _parts(tokens: list[Token]) -> tuple[list[Token], list[list[Token]]] | None:
    """The line's editing words and the things it lists after them; None when it is not that shape."""
    k = 0
    while k < len(tokens) and tokens[k].kind in _LEADS:
        k += 1
    lead = tokens[:k]
    if not any(t.kind in ("EDIT", "NO", "WAIT") for t in lead):
        return None
    end = len(tokens)
    while end > k and tokens[end - 1].kind in _TAILS:
        end -= 1
    things: list[list[Token]] = [[]]
    for t in tokens[k:end]:
        if t.kind in ("AND", "COMMA"):
            if things[-1]:
                things.append([])
        elif t.kind in _THING:
            things[-1].append(t)
        else:
            return None
    things = [t for t in things if t]
    return (lead, things) if len(things) > 1 else None


def read_several_instead(text: str, lexicon: Lexicon, ctx: Context, read: Callable[[str], Reading]) -> Reading | None:
    """Each thing as a correction of its own, then one sequence; None when the line is not such a correction."""
    if ctx.last is None:
        return None
    counted = count_out(text, lexicon, ctx)  # "actually, both blocks": the blocks named
    shape = _parts(lexicon.tag(counted.text or text)) if counted.reply is None else None
    if shape is None:
        return None
    lead, things = shape
    said = " ".join(t.text for t in lead if t.kind != "COMMA")
    readings = [read(f"{said}, {' '.join(t.text for t in thing)}") for thing in things]
    if any(r.problem is not None or r.resolved is None or r.corrects is None or r.steps for r in readings):
        return None
    if len({r.resolved.action for r in readings if r.resolved is not None}) != 1:
        return None
    first = readings[0]
    remarks = list(dict.fromkeys(m for r in readings for m in r.remarks))
    return replace(first, said=text, steps=[r.resolved for r in readings if r.resolved is not None], remarks=remarks)
