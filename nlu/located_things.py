"""A thing named by where it lies: "pick up the block on the Alpha desk", "grab the one that's on the Beta desk",
"the box sitting on the white table" (as an answer to "Which one do you mean?" too). The place is a modifier of
the noun phrase, resolved against the facts: of the things the words fit, the ones on that place now. When it
singles out one thing, the phrase is said again as that thing's own name ("pick up the red block"); when none
lies there, the reply says so. An "on" that may be where the thing goes ("put the blue block on the Beta desk")
is a modifier only when the line says another place to put it ("put the block on the Alpha desk on the Beta
desk") or its verb takes no place to put it."""
from __future__ import annotations

import re
from dataclasses import dataclass

from nlu.context import Context
from nlu.lexicon import Entity, Lexicon

# Words that say where a thing lies, and only that ("that is on"), before those that may say where it goes ("on").
_ONLY_WHERE = ("that is on", "that's on", "thats on", "which is on", "that is in", "that's in", "which is in",
               "that is at", "that's at", "sitting on", "lying on", "resting on", "that sits on", "that is sitting on",
               "that's sitting on", "that is lying on", "that's over on", "that is on top of",
               "that's on top of", "currently on", "that is currently on", "which sits on", "sat on", "already on")
# "put it over on the desk", "pop it on top of the box": these say where a thing goes as often as where it lies
_MAY_BE_WHERE_TO = ("on", "in", "at", "over on", "on top of")
_ASKING = frozenset({"is", "are", "was", "were", "does", "do", "did", "where", "what", "what's", "whats", "how", "which",
                     "who", "why", "has", "have", "isn't", "aren't"})
_DETS = frozenset({"the", "a", "an", "that", "this"})
_GENERIC = frozenset({"one", "thing", "object", "item"})
# Verbs that take a thing from where it lies: "pick up the box from the blue table".
_TAKING = frozenset({"take", "bring", "carry"})
# Verbs whose "on the P" says where the thing goes: there it is a modifier only if another place follows.
_PUTTING = frozenset({"put", "place", "set", "move", "drop", "stick", "pop", "lay", "leave", "stack", "bring", "take",
                      "carry", "shift", "transfer", "plonk", "chuck", "toss"})


@dataclass(frozen=True)
class Located:
    """The line said again with the thing's own name (`text`), or the reply when no such thing lies there."""

    text: str | None = None
    reply: str | None = None
    narrowed: tuple[str, ...] = ()  # the things offered that lie there, when a question waits and several do


def _words_of(e: Entity) -> set[str]:
    return {e.kind, *e.synonyms, *e.names, *e.descriptors, *e.label.lower().split()} - {"the"}


def _place_at(words: list[str], i: int, lexicon: Lexicon) -> tuple[Entity, int] | None:
    """The one place named from words[i] on (after an optional "the"), by its longest naming; and where it ends."""
    j = i + 1 if i < len(words) and words[i] == "the" else i
    places = [e for e in lexicon.entities if e.sem_type == "location"]
    for end in range(min(len(words), j + 4), j, -1):
        said = set(words[j:end])
        fits = [e for e in places if said <= _words_of(e)]
        if len(fits) == 1:
            return fits[0], end
    return None


def _thing_before(words: list[str], i: int, vocabulary: set[str]) -> int | None:
    """Where the description of a thing that ends just before words[i] begins (at its determiner), or None."""
    k = i - 1
    while k >= 0 and words[k] in vocabulary:
        k -= 1
    return k if k >= 0 and k < i - 1 and words[k] in _DETS else None


def by_location(text: str, lexicon: Lexicon, ctx: Context) -> Located | None:
    """The line with a thing named by where it lies said again by the thing's name; None when it names none."""
    words = re.findall(r"[a-z0-9']+", text.lower().replace("’", "'"))
    if words and words[0] in _ASKING:
        return None  # "is the red block on the Alpha desk?" asks where it lies
    things = [e for e in lexicon.entities if e.sem_type not in ("location", "meal")]
    vocabulary = {w for e in things for w in _words_of(e)} | _GENERIC
    relations = sorted(_ONLY_WHERE + _MAY_BE_WHERE_TO, key=lambda r: -len(r.split()))
    for i in range(1, len(words)):
        relation = next((r for r in relations if words[i:i + len(r.split())] == r.split()), None)
        start = _thing_before(words, i, vocabulary) if relation else None
        place = _place_at(words, i + len(relation.split()), lexicon) if relation and start is not None else None
        if relation is None or start is None or place is None:
            continue
        if relation in _MAY_BE_WHERE_TO and _may_be_where_to(words, start, place[1]):
            continue
        said = set(words[start + 1:i]) - _GENERIC
        fit = [e for e in things if said <= _words_of(e) and ctx.where(e.symbol) == place[0].symbol]
        described = " ".join(words[start + 1:i])
        if not fit:  # "on the P" may say where it goes after all ("the milk on the plate", "flump the box on ...")
            if relation in _MAY_BE_WHERE_TO or not [e for e in things if said <= _words_of(e)]:
                return None  # not a thing of this world at all: the grammar names the word
            return Located(reply=f"I see no {' '.join(words[start + 1:i])} on {place[0].label}.")
        asked = ctx.question.candidates if ctx.question is not None and ctx.question.pending else ()
        if asked and len(fit) > 1 and [e for e in fit if e.symbol in asked]:  # "Which one ...?" "The one on the P."
            fit = [e for e in fit if e.symbol in asked]
            if len(fit) > 1:
                return Located(narrowed=tuple(e.symbol for e in fit), reply=_which(fit, described, place[0]))
        if len(fit) > 1:  # several lie there: the place said as where to take it from, so the question names those
            if any(w in _PUTTING - _TAKING for w in words[:start]) or "from" in words:
                return None
            kept = words[:i] if said else words[:start]  # "no, the one on the blue table": "no, from the blue table"
            return Located(text=" ".join([*kept, "from", *words[i + len(relation.split()):]]))
        return Located(text=" ".join([*words[:start], fit[0].label.lower(), *words[place[1]:]]))
    return None


def _which(fit: list[Entity], described: str, place: Entity) -> str:
    names = [e.label for e in fit]
    return f"Which {described or 'one'} on {place.label} do you mean: {', '.join(names[:-1])} or {names[-1]}?"


def _may_be_where_to(words: list[str], start: int, end: int) -> bool:
    """Whether "on the P" may say where the thing goes: a putting verb before it, and no other place after it."""
    putting = any(w in _PUTTING for w in words[:start])
    goes_after = any(w in ("on", "onto", "to", "in", "into", "at") for w in words[end:])
    return putting and not goes_after
