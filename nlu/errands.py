"""Errands said the way people say them, as the parts the grammar reads:
- "take X from P to Q" (any verb that carries, or one the robot does not know: "carry", "lug") is two parts,
  "take X from P, then put it on Q";
- "bring/hand/give/deliver X to me" is "bring me X": the robot fetches it for the person (the worlds have no
  person in them, so it is held ready where the robot is, as "bring me X" always was)."""
from __future__ import annotations

from nlu.lexicon import Token

_NP = ("DET", "ADJ", "NAME", "NOUN", "FOOD", "OTHER", "ONE", "GENERIC", "PRONOUN", "MEAL", "NUM")
_JOINS = ("THEN", "COMMA", "SEQ", "AND")
_CARRY = ("V_GRASP", "V_MOVE", "V_GIVE", "V_RETRIEVE", "V_PUT", "V_DELIVER", "UNKNOWN")
_TO_ME = ("V_GIVE", "V_GRASP", "V_DELIVER", "V_RETRIEVE", "V_MOVE", "V_PUT")
_TAKE, _FROM, _THEN, _PUT, _IT, _ON = (Token("V_GRASP", "take"), Token("FROM", "from"), Token("THEN", "then"),
                                       Token("V_PUT", "put"), Token("PRONOUN", "it"), Token("ON", "on"))


def errands(tokens: list[Token]) -> list[Token]:
    return _fetch_me(_to_me(_from_to(tokens)))


def _fetch_me(tokens: list[Token]) -> list[Token]:
    """'fetch me the red box', 'get me the hammer': any verb that carries, said with 'me', is 'bring me'."""
    return [Token("V_GIVE", "bring", t.said) if t.kind in _TO_ME and i + 1 < len(tokens) and tokens[i + 1].kind == "ME"
            else t for i, t in enumerate(tokens)]


def _np_end(tokens: list[Token], i: int) -> int:
    j = i
    while j < len(tokens) and tokens[j].kind in _NP:
        j += 1
    return j


def _clause_start(tokens: list[Token], i: int) -> bool:
    return i == 0 or tokens[i - 1].kind in _JOINS


def _from_to(tokens: list[Token]) -> list[Token]:
    """'move the milk from the milk bin to the plate': take it from the one, then put it on the other."""
    out = list(tokens)
    i = 0
    while i < len(out):
        if out[i].kind in _CARRY and (out[i].kind != "UNKNOWN" or _clause_start(out, i)):
            a = _np_end(out, i + 1)
            if a > i + 1 and a < len(out) and out[a].kind == "FROM":
                b = _np_end(out, a + 1)
                if b > a + 1 and b < len(out) and out[b].kind in ("TO", "ON") and b + 1 < len(out) \
                        and out[b + 1].kind != "ME":
                    c = _np_end(out, b + 1)
                    if c > b + 1:
                        out[i:c] = [_TAKE, *out[i + 1:b], _THEN, _PUT, _IT, _ON, *out[b + 1:c]]
                        i = c + 3
                        continue
        i += 1
    return out


def _to_me(tokens: list[Token]) -> list[Token]:
    """'hand it to me', 'bring the milk to me': 'bring me it', 'bring me the milk'."""
    out = list(tokens)
    for i in range(len(out) - 2, 0, -1):
        if out[i].kind != "TO" or out[i + 1].kind != "ME" or (i + 2 < len(out) and out[i + 2].kind not in _JOINS):
            continue
        v = i - 1
        while v >= 0 and (out[v].kind in _NP or out[v].kind == "FROM"):
            v -= 1
        if v >= 0 and v < i - 1 and out[v].kind in _TO_ME:
            out[v:i + 2] = [Token("V_GIVE", "bring"), Token("ME", "me"), *out[v + 1:i]]
    return out
