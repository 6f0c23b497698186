"""A line said in a lesson that corrects the step just said among asides and negated parts ("Oh dear, not the
peaches, he never eats those. The grapes, please."): the correction it means, said plainly ("no, the grapes")."""
from __future__ import annotations

import re

from nlu import lesson_edit_words as E
from nlu import words as W
from nlu.lexicon import Lexicon, split_words

_CLAUSE = re.compile(r"[^.!?;,]+")
_AROUND = frozenset({*(t for t in W.EDITING_TERMS if " " not in t), *W.FILLERS, "please", "ok", "okay", "oh", "nope",
                     "actually", "sorry", "oops", "whoops", "no", *(w for w in E.LEAD_INS if " " not in w)})
_NEGATED = ("not", "don't", "do not", "never", "no not", "not the", "instead of")  # "not the fries", "don't tighten it"
_MEANT = ("i meant", "i mean", "i want", "i wanted", "it's", "it is", "but", "rather", "make it", "it should be")


def meant(text: str, lexicon: Lexicon) -> str | None:
    """The correction `text` means without its asides ("he never eats those"), apologies ("I make mistake") and
    the parts it negates ("not the fries", "don't tighten it"), as "no, ..."; None when it negates nothing."""
    kept: list[str] = []
    left_out = negated = False
    for clause in _CLAUSE.findall(text):
        words = _trimmed(split_words(clause))
        said = " ".join(words)
        if any(said == n or said.startswith(n + " ") for n in _NEGATED):
            left_out = negated = True
            continue
        if not words or said in E.LEAD_INS:
            left_out = left_out or bool(clause.strip())
            continue
        lead = next((m for m in _MEANT if said.startswith(m + " ")), None)
        if lead is not None:
            words, left_out = words[len(lead.split(" ")):], True
        if any(t.kind == "UNKNOWN" for t in lexicon.tag(" ".join(words))):
            left_out = True  # an aside: words the robot does not know, in a line that says the step elsewhere
            continue
        kept.append(" ".join(words))
    if not kept or not negated:  # only a line that negates what it corrects says it is a correction
        return None
    plain = "no, " + ", ".join(kept) + "."
    return plain if plain.lower() != text.strip().lower() else None


def _trimmed(words: list[str]) -> list[str]:
    while words and words[0] in _AROUND:
        words = words[1:]
    while words and words[-1] in _AROUND:
        words = words[:-1]
    return words


def sentences(text: str) -> list[str]:
    """The sentences of a line ("Put the juice on the plate. Oh sorry, no, the milk."), each heard in turn
    when the line as a whole is not understood in a lesson: a step, then its correction."""
    found = [m.group().strip() for m in re.finditer(r"[^.!?]+[.!?]*", text)]
    return [x for x in found if any(ch.isalnum() for ch in x)]
