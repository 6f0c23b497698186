"""'Pick up the fries and the soda and put them on the plate': "them" is each of the things just named in turn, so
the line is read as the steps done with each ("pick up the fries and put it on the plate and then pick up the soda
and put it on the plate"); the robot holds one thing at a time."""
from __future__ import annotations

from nlu.lexicon import Token

THEM = "them"
_NP_KINDS = ("DET", "ADJ", "NAME", "NOUN", "FOOD", "OTHER", "ONE", "GENERIC")
_AND, _THEN, _IT = Token("AND", "and"), Token("THEN", "then"), Token("PRONOUN", "it")


def _clauses(tokens: list[Token]) -> list[list[Token]]:
    """The parts of a line between 'then', a comma, or an 'and' before a verb (the joining words left out)."""
    parts: list[list[Token]] = [[]]
    for i, t in enumerate(tokens):
        verb_next = i + 1 < len(tokens) and tokens[i + 1].kind.startswith("V_")
        if t.kind in ("THEN", "COMMA") or (t.kind == "AND" and (verb_next or tokens[i + 1].kind == "THEN")):
            if parts[-1]:
                parts.append([])
            continue
        parts[-1].append(t)
    return [p for p in parts if p]


def _things(clause: list[Token]) -> tuple[list[Token], list[list[Token]]] | None:
    """A part that names several things ('pick up the fries and the soda'): its verb words and each thing's words."""
    start = next((i for i, t in enumerate(clause) if t.kind in _NP_KINDS), None)
    if start is None or start == 0 or not clause[0].kind.startswith("V_"):
        return None
    things: list[list[Token]] = [[]]
    for t in clause[start:]:
        if t.kind in ("AND", "COMMA"):
            things.append([])
        elif t.kind in _NP_KINDS:
            things[-1].append(t)
        else:
            return None  # "put the fries on the plate and ...": not a list of things
    return (clause[:start], things) if len(things) > 1 and all(things) else None


def spread_them(tokens: list[Token]) -> list[Token]:
    """The line with "them" read as each of the things named before it, in turn; as it is when none were."""
    if not any(t.text == THEM for t in tokens):
        return tokens
    parts = _clauses(tokens)
    k = next(i for i, p in enumerate(parts) if any(t.text == THEM for t in p))
    named = next(((j, got) for j in range(k - 1, -1, -1) if (got := _things(parts[j])) is not None), None)
    if named is None:
        return tokens
    j, (verb, things) = named
    between = [[_IT if t.text == THEM else t for t in p] for p in parts[j + 1:k + 1]]
    flat = [*parts[:j], *(p for thing in things for p in ([*verb, *thing], *between)), *parts[k + 1:]]
    out: list[Token] = []
    for p in flat:
        out += [_AND, _THEN, *p] if out else p
    return out
