"""Disfluency repair inside one utterance: fillers and repeated words go before meaning is built."""
from __future__ import annotations

from nlu.lexicon import Token


def repair(tokens: list[Token]) -> list[Token]:
    """Drop fillers ("uh", "um"), commas and immediate repetitions ("the the")."""
    out: list[Token] = []
    for tok in tokens:
        if tok.kind in ("FILLER", "COMMA"):
            continue
        if out and out[-1] == tok and tok.kind not in ("NAME", "ADJ"):
            continue
        out.append(tok)
    return out
