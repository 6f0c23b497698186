"""Resolving referring expressions against the world's entities and what was said before."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

from nlu.lexicon import Entity
from nlu.words import GENERAL_NOUNS
from nlu.semantics import Instruction, Problem, Ref

# How a reply names a semantic type ("The red block is not a place.").
TYPE_NOUNS = {"location": "place", "object": "thing I can pick up", "tool": "tool", "workpiece": "thing to work on",
              "meal": "meal", "food": "food"}

# Which entity types may fill a slot of each type.
FILLS = {
    "location": ("location",),
    "object": ("object", "tool", "workpiece", "food"),
    "tool": ("tool",),
    "workpiece": ("workpiece", "object"),
    "meal": ("meal",),
    "food": ("food",),
    "any": ("location", "object", "tool", "workpiece", "meal", "food"),
}


@dataclass
class Discourse:
    """What has been talked about, most recent last: the referents of 'it' and 'one'."""

    mentioned: list[Entity] = field(default_factory=list)
    # what each correction replaced and by what, (old, new), most recent last: "the first one was right" undoes it
    replaced: list[tuple[Instruction, Instruction]] = field(default_factory=list)

    def mention(self, e: Entity) -> None:
        if e in self.mentioned:
            self.mentioned.remove(e)
        self.mentioned.append(e)

    def latest(self, sem_type: str) -> Entity | None:
        return next((e for e in reversed(self.mentioned) if e.sem_type in FILLS.get(sem_type, ())), None)


def _article(phrase: str) -> str:
    return ("an " if phrase[:1] in "aeiou" else "a ") + phrase


def _cap(s: str) -> str:
    return s[:1].upper() + s[1:]


def _matches(e: Entity, head: str | None, mods: tuple[str, ...]) -> bool:
    if head is not None and head != e.kind and head not in e.synonyms and GENERAL_NOUNS.get(e.sem_type) != head:
        # "tool": any tool; "table": a desk, where the world file says people call desks that
        return False
    return all(m in e.names or m in e.descriptors for m in mods)


def resolve(
    ref: Ref,
    sem_type: str,
    entities: list[Entity],
    discourse: Discourse | None = None,
    head: str | None = None,
    where: Callable[[str], str | None] | None = None,
    on: str | None = None,
    among: tuple[str, ...] = (),
    prefer: tuple[str, ...] = (),
    exclude: tuple[str, ...] = (),
    reject: tuple[str, ...] = (),
) -> Entity | Problem:
    """The one entity the expression picks out, or a reply saying why there is none.

    head: the kind noun 'one' stands for (inherited from the instruction a correction corrects);
    on/where: only things on that place count ("the block from the Alpha desk");
    among: only these symbols count (the candidates of a question just asked);
    prefer: when several fit, the one of these that fits wins (what a lesson is about);
    exclude: what "the other one" is not (the slot's filler before the correction); without it, the
    thing of that kind talked about last;
    reject: what a contrast ruled out ("not the Beta desk")."""
    discourse = discourse or Discourse()
    allowed = FILLS.get(sem_type, (sem_type,))
    pool = [e for e in entities if e.sem_type in allowed and (not among or e.symbol in among) and e.symbol not in reject]
    if ref.pronoun == "it":
        return _it(sem_type, pool, discourse)
    want_head = ref.head
    if want_head is None and ref.pronoun == "one":
        last = discourse.latest(sem_type)
        want_head = head or (last.kind if last else None)
    fit = _fitting(ref, want_head, pool, entities, discourse, exclude)
    candidates = fit.candidates
    if on is not None and where is not None:
        here = [e for e in candidates if where(e.symbol) == on]
        if not here and candidates:
            return Problem(f"I don't see {_article(' '.join([*ref.mods, fit.head or 'one']))} there.")
        candidates = here
    preferred = [e for e in candidates if e.symbol in prefer]
    if len(candidates) == 1 or (candidates and not ref.definite):
        return (preferred or candidates)[0]  # "a box": any box that fits will do
    if len(preferred) == 1:
        return preferred[0]
    if not candidates:
        return _none_fits(ref, fit.head, sem_type, entities)
    return _which(candidates, fit.head)


@dataclass(frozen=True)
class _Fit:
    """The entities an expression fits, and the kind noun it turned out to be about (None: any kind)."""

    candidates: list[Entity]
    head: str | None


def _it(sem_type: str, pool: list[Entity], discourse: Discourse) -> Entity | Problem:
    """'it': the thing of the slot's type talked about last."""
    last = discourse.latest(sem_type)
    if last is not None and last in pool:
        return last
    exact = [e for e in pool if e.sem_type == sem_type]
    if len(exact) == 1:  # nothing said yet, but only one thing of the slot's own type: the bolt
        return exact[0]
    return Problem("What do you mean by 'it'?", candidates=tuple(e.symbol for e in pool))


def _fitting(ref: Ref, want_head: str | None, pool: list[Entity], entities: list[Entity], discourse: Discourse,
             exclude: tuple[str, ...]) -> _Fit:
    """What in the pool fits the expression's head and modifiers; for "the other", without the one it is
    not (`exclude`, or the last fitting thing talked about)."""
    if not ref.other:
        # "the kitchen" is the room whose kind the word is, not the kitchen table and the kitchen doorway it names
        whole = [e for e in pool if want_head is None and len(ref.mods) == 1 and ref.mods[0] in (e.kind, *e.synonyms)]
        return _Fit(whole or [e for e in pool if _matches(e, want_head, ref.mods)], want_head)
    before = exclude or tuple(e.symbol for e in reversed(discourse.mentioned)
                              if e in pool and _matches(e, want_head, ref.mods))[:1]
    pool = [e for e in pool if e.symbol not in before]
    candidates = [e for e in pool if _matches(e, want_head, ref.mods)]
    if not candidates and ref.head is None:
        # "the other one" when there is no other of its kind: another thing of the same type (another tool)
        types = {e.sem_type for e in entities if e.symbol in before}
        return _Fit([e for e in pool if e.sem_type in types and _matches(e, None, ref.mods)], None)
    return _Fit(candidates, want_head)


def _none_fits(ref: Ref, want_head: str | None, sem_type: str, entities: list[Entity]) -> Problem:
    """Nothing fits: said of the one thing of another type it names ("The red block is not a place."), or
    that there is no such thing."""
    allowed = FILLS.get(sem_type, (sem_type,))
    elsewhere = [e for e in entities if e.sem_type not in allowed and _matches(e, want_head, ref.mods)]
    if len(elsewhere) == 1 and sem_type != "any":
        label = elsewhere[0].label or elsewhere[0].symbol
        return Problem(f"{_cap(label)} is not {_article(TYPE_NOUNS.get(sem_type, sem_type))}.")
    described = " ".join([*ref.mods, want_head or "one"])
    return Problem(f"I don't see {'another ' + described if ref.other else _article(described)}.")


MOST_LISTED = 9  # the most things a "Which ... do you mean" question names one by one (the kitchen's nine bins)


def _which(candidates: list[Entity], want_head: str | None) -> Problem:
    """Several fit a definite description: which one is meant, named by the kind they share."""
    kinds, types = {e.kind for e in candidates}, {e.sem_type for e in candidates}
    general = GENERAL_NOUNS.get(next(iter(types)), "one") if len(types) == 1 else "one"
    kind = want_head or (candidates[0].kind if len(kinds) == 1 else general)
    names = [e.label or e.symbol for e in candidates]
    symbols = tuple(e.symbol for e in candidates)
    if len(names) > MOST_LISTED or len(set(names)) < len(names):
        # a list of a thousand, or of names that do not tell them apart ("the block, the block, ..."), helps no one
        alike = " and their names do not tell them apart" if len(set(names)) < len(names) else ""
        return Problem(f"Which {kind} do you mean? There are {len(names):,} of them{alike}.", candidates=symbols)
    listed = ", ".join(names[:-1]) + " or " + names[-1]
    return Problem(f"Which {kind} do you mean: {listed}?", candidates=symbols)
