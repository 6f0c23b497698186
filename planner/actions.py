"""Action schemas with typed parameters, and their grounding over the world's objects."""
from __future__ import annotations

import itertools
from dataclasses import dataclass

from planner.strips import Fact, GroundAction


@dataclass(frozen=True)
class ActionSchema:
    """A lifted action: facts are written 'at robot ?to'; a delete may name a free variable
    with its type ('at robot ?any:place'), meaning every object of that type."""

    name: str
    params: tuple[tuple[str, str], ...] = ()  # (variable, type)
    pre: tuple[str, ...] = ()
    add: tuple[str, ...] = ()
    delete: tuple[str, ...] = ()
    reversible: bool = True
    call: tuple[str, ...] | None = None  # parameters passed to the primitive (default: all)

    def ground(self, objects: dict[str, list[str]]) -> list[GroundAction]:
        pools = [objects.get(t, []) for _, t in self.params]
        out = []
        for values in itertools.product(*pools):
            binding = {f"?{v}": x for (v, _), x in zip(self.params, values)}
            out.append(
                GroundAction(
                    self.name,
                    tuple(values),
                    frozenset(_bind_all(self.pre, binding, objects)),
                    frozenset(_bind_all(self.add, binding, objects)),
                    frozenset(_bind_all(self.delete, binding, objects)),
                    self.reversible,
                    None if self.call is None else tuple(binding[f"?{v}"] for v in self.call),
                )
            )
        return out


def _bind_all(templates: tuple[str, ...], binding: dict[str, str], objects: dict[str, list[str]]) -> list[Fact]:
    facts: list[Fact] = []
    for template in templates:
        facts += bind(template, binding, objects)
    return facts


def bind(template: str, binding: dict[str, str], objects: dict[str, list[str]] | None = None) -> list[Fact]:
    """Fill a fact template; a free '?x:type' variable expands to every object of that type."""
    words = template.split()
    choices: list[list[str]] = []
    for w in words:
        if w in binding:
            choices.append([binding[w]])
        elif w.startswith("?") and ":" in w:
            choices.append(list((objects or {}).get(w.split(":", 1)[1], [])))
        elif w.startswith("?"):
            raise KeyError(f"unbound variable {w} in '{template}'")
        else:
            choices.append([w])
    return [tuple(c) for c in itertools.product(*choices)]


def ground_all(schemas: list[ActionSchema], objects: dict[str, list[str]]) -> list[GroundAction]:
    return [g for s in schemas for g in s.ground(objects)]
