"""Resolving referring expressions against the world's entities."""
from __future__ import annotations

from nlu.lexicon import Entity
from nlu.semantics import Problem, Ref


# How a reply names a semantic type ("The red block is not a place.").
TYPE_NOUNS = {"location": "place", "object": "thing I can pick up"}


def _article(phrase: str) -> str:
    return ("an " if phrase[:1] in "aeiou" else "a ") + phrase


def _matches(e: Entity, ref: Ref) -> bool:
    if ref.head is not None and ref.head != e.kind:
        return False
    return all(m in e.names or m in e.descriptors for m in ref.mods)


def resolve(ref: Ref, sem_type: str, entities: list[Entity]) -> str | Problem:
    """The one entity of the right type the expression fits, or a reply saying why there is none."""
    candidates = [e for e in entities if e.sem_type == sem_type and _matches(e, ref)]
    if len(candidates) == 1:
        return candidates[0].symbol
    described = " ".join([*ref.mods, ref.head or "one"])
    if not candidates:
        elsewhere = [e for e in entities if e.sem_type != sem_type and _matches(e, ref)]
        if len(elsewhere) == 1:
            label = elsewhere[0].label or elsewhere[0].symbol
            return Problem(f"{label[:1].upper()}{label[1:]} is not {_article(TYPE_NOUNS.get(sem_type, sem_type))}.")
        return Problem(f"I don't see {_article(described)}.")
    kind = ref.head or candidates[0].kind
    names = [e.label or e.symbol for e in candidates]
    listed = ", ".join(names[:-1]) + " or " + names[-1]
    return Problem(f"Which {kind} do you mean: {listed}?")
