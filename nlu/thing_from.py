"""A thing and its place corrected together after an editing term: "no, the blue one from the Beta desk", "sorry,
the mug from the counter", "correction: the red block, from the Alpha desk to the Beta desk". The place says which
of the things that fit the words is meant (the one lying there now); the line is said again plainly with that
thing's own name ("no, the blue block"), and a place to take it to as "put it on" that place."""
from __future__ import annotations

import re

from nlu.context import Context
from nlu.lexicon import Entity, Lexicon

_LEAD = (r"(?:(?:no|nah|nope|sorry|actually|wait|oh|hmm|um|dear|ok|okay|correction|i mean|i meant|oh no|no wait|"
         r"not that one|not that|wrong one|oops|rather)(?: ,)? )+")
_SHAPE = re.compile(rf"^(?P<lead>{_LEAD})(?P<thing>(?:the |a |that )?[a-z' ]+?)(?: ,)? (?:from|off of|off|that is on|on) "
                    r"(?:the )?(?P<place>[a-z' ]+?)(?:(?: ,)? (?:to|onto|on to) (?:the )?(?P<to>[a-z' ]+?))?"
                    r"(?P<tail>(?: ,)? (?:not|the) [a-z' ,]+?)?$")
_EMPTY = frozenset("the a an that one thing please dear".split())


def _words(e: Entity) -> set[str]:
    return {e.kind, *e.synonyms, *e.names, *e.descriptors, *e.label.lower().split()}


def _place(words: str, lexicon: Lexicon) -> Entity | None:
    said = set(words.split()) - _EMPTY
    fits = [e for e in lexicon.entities if e.sem_type == "location" and said and said <= _words(e)]
    return fits[0] if len(fits) == 1 else None


def thing_by_place(said: str, lexicon: Lexicon, ctx: Context) -> str | None:
    """`said` (lower-case words and commas) said again plainly, or None when it is not a thing named with where
    it lies, or the place does not single out one thing."""
    m = _SHAPE.match(said)
    if m is None or not ctx.parts:
        return None
    tail = (m["tail"] or "").strip(" ,")
    extra = set(tail.split()) - _EMPTY if tail.startswith("the ") else set()  # "..., the round one"
    thing = (set(m["thing"].split()) - _EMPTY) | extra
    place = _place(m["place"], lexicon)
    if place is None or not (thing or re.search(r"\b(?:one|thing)\b", m["thing"])):  # "the one from the soda bin"
        return None
    there = [e for e in lexicon.entities if e.sem_type != "location" and thing <= _words(e)
             and ctx.where(e.symbol) == place.symbol]
    if len(there) != 1:
        return None
    name = there[0].label.lower()
    rejected = f", {tail}" if tail.startswith("not ") else ""
    if m["to"]:
        to = _place(m["to"], lexicon)
        return None if to is None else f"no, put {name} on {to.label.lower()}{rejected}"
    return f"no, {name}{rejected}"
