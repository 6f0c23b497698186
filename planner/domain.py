"""The planning domain of a world: its action schemas and typed objects, grounded per problem over only the
objects the problem involves, so planning cost follows the goal, not the size of the world."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Mapping

from planner.actions import ActionSchema, ground_all
from planner.strips import Fact, Goal, GroundAction

ROBOT = "robot"


@dataclass(frozen=True)
class Domain:
    """Schemas and objects by type (('place', ('alpha_desk', ...)), ...): frozen, passed between layers."""

    schemas: tuple[ActionSchema, ...]
    objects: tuple[tuple[str, tuple[str, ...]], ...]

    @classmethod
    def of(cls, schemas: Iterable[ActionSchema], objects: Mapping[str, Iterable[str]]) -> Domain:
        return cls(tuple(schemas), tuple((t, tuple(names)) for t, names in objects.items()))

    def everything(self) -> list[GroundAction]:
        """Every ground action of the world (what planning over the whole world would search)."""
        return ground_all(list(self.schemas), {t: list(n) for t, n in self.objects})

    def involved(self, state: frozenset[Fact], facts: Iterable[Fact]) -> set[str]:
        """The names a problem involves: those its goal facts name, what the robot holds, the places the robot
        is at, and the places where the named objects lie now. Nothing else can help reach such a goal in
        these domains (no stacking, no capacity), so plans over them are as short as over the whole world."""
        names = {a for f in facts for a in f[1:] if a != ROBOT}
        names |= {f[2] for f in state if f[0] in ("holding", "at") and f[1] == ROBOT}
        names |= {f[2] for f in state if f[0] == "on" and f[1] in names}
        return names

    def ground(self, state: frozenset[Fact], goal: Goal) -> list[GroundAction]:
        """Ground actions over the objects `state` and `goal` involve."""
        return self._over(self.involved(state, goal.holds | goal.absent))

    def matching(self, name: str, args: tuple[str, ...], state: frozenset[Fact]) -> list[GroundAction]:
        """Ground actions of primitive `name` called with `args` (a script's step), over what it involves."""
        facts = [(name, *args)]
        return [a for a in self._over(self.involved(state, facts)) if a.name == name and a.call_args == args]

    def _over(self, names: set[str]) -> list[GroundAction]:
        return ground_all(list(self.schemas), {t: [n for n in pool if n in names] for t, pool in self.objects})

    @property
    def size(self) -> int:
        """How many ground actions the whole world has (counted, not made)."""
        pools = dict(self.objects)
        total = 0
        for s in self.schemas:
            n = 1
            for _, t in s.params:
                n *= len(pools.get(t, ()))
            total += n
        return total
