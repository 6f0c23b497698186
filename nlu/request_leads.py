"""Contractions expanded, and the ways people lead into a request, which fill no slot of it.

A pronoun's contraction ("I'd", "you'll", "we've") is read as its two words wherever it stands. A request's
lead-in is a subject, a modal, a hedge and a verb of wanting, in any of their combinations: "I'd really like
it if you'd", "I'll need you to", "what I'd love is for you to", "you will" -- each skipped as "please" is, and
listed by `:why`."""
from __future__ import annotations

from itertools import product

# Only a pronoun's 'd, 'll, 've and 're: "that's", "it's", "don't" and "what's" have tables of their own.
CONTRACTIONS = {f"{p}'{c}": f"{p} {w}" for p in ("i", "you", "we", "they", "he", "she")
                for c, w in (("d", "would"), ("ll", "will"), ("ve", "have"))}

_SUBJECTS = ("i", "we")
_MODALS = ("would", "will", "")
_HEDGES = ("", "really", "quite", "so", "just", "also")
_WANTS = ("like", "love", "want", "need", "prefer", "appreciate")
_THEN = ("", "you to", "it if you would", "it if you could", "for you to", "that you", "if you would",
         "if you could", "to have you", "you")
_OPENERS = ("", "what ", "basically what ", "so what ")
_ENDS = ("", " is", " is for you to", " is that you", " is if you")


def _leads() -> tuple[str, ...]:
    out: set[str] = set()
    for s, m, h, w, t in product(_SUBJECTS, _MODALS, _HEDGES, _WANTS, _THEN):
        out.add(" ".join(x for x in (s, m, h, w, t) if x))
    for o, s, m, h, w, e in product(_OPENERS[1:], _SUBJECTS, _MODALS, _HEDGES, ("like", "love", "want", "need"), _ENDS):
        out.add(o + " ".join(x for x in (s, m, h, w) if x) + e)
    out.update(f"you {m}" for m in ("will", "would", "shall", "must", "are going to", "are gonna"))
    out.update(("i will need you to", "i will have you", "we will need you to"))
    # "gonna go to the desk", "you're gonna grab it": said of what comes next ("going to" is left alone, as
    # "going to the desk" goes there)
    out.update(("gonna", "you gonna", "you're gonna", "youre gonna", "ur gonna", "we're gonna", "you are gonna"))
    return tuple(sorted(out))


REQUEST_LEADS = _leads()


# Two words run together as one: "goto the Beta desk".
RUN_TOGETHER = {"goto": "go to", "gotoo": "go to", "into": "into"}


def expanded(words: list[str]) -> list[str]:
    """The words with each pronoun's contraction as its two words (capitals kept on the first), and two words
    run together as one ("goto") as the two."""
    out: list[str] = []
    for w in words:
        if w.lower() in RUN_TOGETHER and " " in RUN_TOGETHER[w.lower()]:
            out.extend(RUN_TOGETHER[w.lower()].split())
            continue
        full = CONTRACTIONS.get(w.lower())
        out.extend([w.split("'")[0], full.split()[1]] if full else [w])
    return out
