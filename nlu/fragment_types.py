"""Of what type a fragment is by its words alone: "the juice" names a thing (its words are all of a thing's kind,
"orange juice") even where a place carries the same word ("the orange juice bin"); "the milk bin" names a place;
"the red one" could be either."""
from __future__ import annotations

from nlu.lexicon import Entity, Lexicon
from nlu.semantics import Ref

_EMPTY = frozenset("the a an one".split())


def thing_kind(ref: Ref, lexicon: Lexicon) -> str | None:
    """The kind of thing the words of `ref` say ("orange juice" for "the juice"), when they say one thing's kind
    (or synonym) and no place's; None otherwise."""
    words = (set(ref.words.lower().split()) | set(ref.mods) | ({ref.head} if ref.head else set())) - _EMPTY
    if not words or ref.pronoun is not None:
        return None

    def kinds(e: Entity) -> dict[str, set[str]]:
        return {k: set(k.split()) for k in (e.kind, *e.synonyms)}
    if any(words & w for e in lexicon.entities if e.sem_type == "location" for w in kinds(e).values()):
        return None
    said = {k for e in lexicon.entities if e.sem_type != "location" for k, w in kinds(e).items() if words <= w}
    return next(iter(said)) if len(said) == 1 else None
