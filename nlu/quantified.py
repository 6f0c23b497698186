"""'Put both blocks on the Alpha desk', 'move all the boxes from the blue table to the white table', 'put every
red block on the blue table', 'put everything on the Beta desk': a quantified noun phrase is the things it counts,
named one by one ("the red block and the blue block"), so the line is read as the same step done with each
(nlu/plural.py and step_tokens spread a list of things over its verb). The things are counted from the world:
of that kind, with those colours, and where a place is said ("on/from the blue table"), those there now."""
from __future__ import annotations

import re
from dataclasses import dataclass

from nlu.context import Context
from nlu.lexicon import Entity, Lexicon
from nlu.words import SMALL_NUMBERS

_COUNTS = {**{w: n for w, n in SMALL_NUMBERS.items() if 2 <= n <= 9}, **{str(n): n for n in range(2, 10)}}
# A quantifier's words before the things it counts: "all (of) the", "both (of) (the)", "every", "each of the", "the two".
_N = "|".join(sorted(_COUNTS, key=len, reverse=True))  # "two", "2": the catalog's number words
_QUANT = re.compile(r"\b(?P<q>all\s+(?:of\s+)?(?:the\s+|my\s+|these\s+|those\s+)?(?:(?P<n1>" + _N + r")\s+)?"
                    r"|both\s+(?:of\s+)?(?:the\s+|these\s+|those\s+)?|every\s+(?:single\s+)?|each\s+(?:of\s+the\s+)?"
                    r"|(?:the|these|those)\s+(?P<n2>" + _N + r")\s+)", re.IGNORECASE)
_LISTED = re.compile(r"\b(?P<q>the\s+)(?=[a-z]+\s*(?:,\s*[a-z]+\s*)*,?\s+(?:and|or)\s+[a-z]+)", re.IGNORECASE)
_EVERYTHING = re.compile(r"\b(?P<q>everything|all\s+(?:of\s+)?the\s+(?:things|stuff|objects|items))\b", re.IGNORECASE)
_WORD = re.compile(r"[A-Za-z0-9']+|,")
_WHERE_NOW = ("on", "from", "off", "in", "at")
_MOVABLE = ("object", "food", "tool", "workpiece")
_ALL_OF_TYPE = {"thing": _MOVABLE, "object": _MOVABLE, "item": _MOVABLE, "tool": ("tool",), "food": ("food",)}
_PUTTING = re.compile(r"\b(put|place|set|move|stack|drop|leave|lay|pile|stick|bring|carry|shift|transfer|bring)\b", re.IGNORECASE)
# taking hold of several at once cannot be done in turn with one hand: the parser asks which one
_HOLDING = re.compile(r"\b(pick|grab|take|get|fetch|lift|hold|grasp|retrieve|carry)\b", re.IGNORECASE)
_LATER_PLACE = re.compile(r"\b(on|onto|to|in|into|at)\b", re.IGNORECASE)


@dataclass(frozen=True)
class Counted:
    """What a quantified phrase counts in this world: the line with them named, or why it cannot be done."""

    text: str | None = None
    reply: str | None = None


def _singular(word: str) -> str:
    for end, to in (("ies", "y"), ("ches", "ch"), ("shes", "sh"), ("xes", "x"), ("ses", "s"), ("s", "")):
        if word.endswith(end) and len(word) > len(end) + 1:
            return word[: len(word) - len(end)] + to
    return word


def _kind_of(e: Entity, head: str) -> bool:
    return head in (e.kind, *e.synonyms) or (head in _ALL_OF_TYPE and e.sem_type in _ALL_OF_TYPE[head])


def _places(said: list[str], lexicon: Lexicon) -> list[Entity]:
    """The places 'blue table' (the words after 'the') may name."""
    return [e for e in lexicon.entities if e.sem_type == "location" and said
            and said[-1] in (e.kind, *e.synonyms, *e.names) and all(w in e.names or w in (e.kind, *e.synonyms) for w in said)]


def _place(said: list[str], lexicon: Lexicon) -> Entity | None:
    fits = _places(said, lexicon)
    return fits[0] if len(fits) == 1 else None


def _matching(words: list[str], lexicon: Lexicon, listed: bool = False) -> list[Entity] | None:
    """The things 'red and blue blocks' names (maybe none); None when the words name no kind of this world.
    `listed`: after a bare 'the', only a plural after a list of colours counts ('the red and blue blocks')."""
    if listed and ("and" not in words[:-1] or _singular(words[-1]) == words[-1]):
        return None
    words = [w for w in words if w not in ("and", "or", ",")]
    if not words:  # "every and ...": no thing said
        return None
    head = _singular(words[-1])
    pool = [e for e in lexicon.entities if _kind_of(e, head)]
    mods = words[:-1]
    if not pool or not all(any(m in e.names or m in e.descriptors for e in pool) for m in mods):
        return None
    if len(mods) > 1:  # "the red and blue blocks": each that is one of them
        return [e for e in pool if any(m in e.names or m in e.descriptors for m in mods)]
    return [e for e in pool if all(m in e.names or m in e.descriptors for m in mods)]


def _longest(words: list[re.Match[str]], test) -> tuple[int, object] | None:  # type: ignore[no-untyped-def]
    """The most words from the start (up to five) that `test` accepts, and what it made of them."""
    for n in range(min(5, len(words)), 0, -1):
        got = test([w.group().lower() for w in words[:n]])
        if got is not None:
            return n, got
    return None


def _where_now(after: list[re.Match[str]], lexicon: Lexicon) -> tuple[str, Entity | None, int] | None:
    """'on the blue table' right after the things: (the word, the place if one fits, words used)."""
    if len(after) < 3 or after[0].group().lower() not in _WHERE_NOW or after[1].group().lower() != "the":
        return None
    found = _longest(after[2:], lambda said: _place(said, lexicon))
    return (after[0].group().lower(), None, 3) if found is None else (after[0].group().lower(), found[1], found[0] + 2)  # type: ignore[return-value]


def _counted(text: str, start: int, end: int, things: list[Entity], plural: str, want: int | None,
             words_after: list[re.Match[str]], lexicon: Lexicon, ctx: Context) -> Counted:
    place = _where_now(words_after, lexicon)
    if place is not None:
        prep, where, used = place
        rest_after = text[words_after[used - 1].end():]
        if prep in ("from", "off") or _LATER_PLACE.search(rest_after) or not _PUTTING.search(text[:start]):
            # where they are now, not where they go ("pick up all the blocks on the blue table")
            if where is None:  # "from the purple table", "from the table" (which?): left to the parser
                return Counted(text=text)
            things = [e for e in things if ctx.where(e.symbol) == where.symbol]
            end = words_after[used - 1].end()
            if not things:
                return Counted(reply=f"There are no {plural} on {where.label}.")
    if not things:
        return Counted(reply=f"There are no {plural} here.")
    if len(things) > 1 and _HOLDING.search(text[:start]) and not _PUTTING.search(text[:start]) \
            and not _LATER_PLACE.search(text[end:]):  # "pick up each block": one hand, so the parser asks which
        head = things[0].kind if len({e.kind for e in things}) == 1 else "thing"
        return Counted(text=f"{text[:start]}the {head}{text[end:]}")
    if want is not None and want != len(things):
        return Counted(reply=f"I see {len(things)} {plural}, not {want}; which do you mean? Name them.")
    return Counted(text=text[:start] + " and ".join(e.label or f"the {e.kind}" for e in things) + text[end:])


_BOTH_NAMED = re.compile(r"\b(?:both|all)\s+(?:of\s+)?(?=(?:the|my)\s+[^,]+?\s+and\s+)", re.IGNORECASE)


def count_out(text: str, lexicon: Lexicon, ctx: Context) -> Counted:
    """The line with its quantified phrase named thing by thing; Counted() when it has none this world counts.
    'both the fries and the soda' names them already: the 'both' is left out."""
    text = _BOTH_NAMED.sub("", text)
    words = list(_WORD.finditer(text))
    every = _EVERYTHING.search(text)
    if every is not None:
        after = [w for w in words if w.start() >= every.end()]
        movable = [e for e in lexicon.entities if e.sem_type in _MOVABLE]
        return _counted(text, every.start(), every.end(), movable, "things", None, after, lexicon, ctx)
    for q in [*_QUANT.finditer(text), *_LISTED.finditer(text)]:
        after = [w for w in words if w.start() >= q.end()]
        found = _longest(after, lambda said: _matching(said, lexicon, listed=q.re is _LISTED))
        if found is None:
            continue
        n, things = found
        plural = after[n - 1].group().lower()
        want = None if q.re is _LISTED else 2 if q.group("q").lower().startswith("both") else _COUNTS.get((q.group("n1") or q.group("n2") or "").lower())
        return _counted(text, q.start(), after[n - 1].end(), things, plural, want, after[n:], lexicon, ctx)  # type: ignore[arg-type]
    return Counted(text=text)
