"""The planning domain of a world: its action schemas and typed objects, grounded per problem over only the
objects the problem involves, so planning cost follows the goal, not the size of the world."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Mapping

from planner.actions import ActionSchema, ground_all
from planner.belt import Belt, counted, fits, next_plate
from planner.strips import Fact, Goal, GroundAction

ROBOT = "robot"


@dataclass(frozen=True)
class Domain:
    """Schemas and objects by type (('place', ('alpha_desk', ...)), ...): frozen, passed between layers."""

    schemas: tuple[ActionSchema, ...]
    objects: tuple[tuple[str, tuple[str, ...]], ...]
    belt: Belt | None = None  # a plate the belt brings: its room is counted, and it can be sent on

    @classmethod
    def of(cls, schemas: Iterable[ActionSchema], objects: Mapping[str, Iterable[str]], belt: Belt | None = None) -> Domain:
        return cls(tuple(schemas), tuple((t, tuple(names)) for t, names in objects.items()), belt)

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
        """Ground actions over the objects `state` and `goal` involve (with the belt's, when there is one)."""
        names = self.involved(state, goal.holds | goal.absent)
        if self.belt is None:
            return self._over(names)
        # nothing else on the plate is involved: room is made only where the person asks for it
        names |= {self.belt.plate} | {home for food, home in self.belt.homes if food in names}
        # the plate is sent on only when a goal asks for the next one (a new meal), never to undo or clear
        sent = next_plate(state, self.belt) if any(f[0] == "at-arm" for f in goal.holds) else None
        return [*(counted(self._over(names), self.belt) if self.belt.holds else self._over(names)),
                *([sent] if sent is not None else [])]

    def fits(self, state: frozenset[Fact], goal: Goal) -> bool:
        """False when the goal cannot fit on the plate at the arm, whatever the plan (planner/belt.py)."""
        return self.belt is None or fits(goal.holds, goal.absent, state, self.belt)

    def matching(self, name: str, args: tuple[str, ...], state: frozenset[Fact]) -> list[GroundAction]:
        """Ground actions of primitive `name` called with `args` (a script's step), over what it involves."""
        facts = [(name, *args)]
        over = self._over(self.involved(state, facts))
        if self.belt is not None and self.belt.holds:  # a script's put on the plate takes a place too
            over = counted(over, self.belt)
        return [a for a in over if a.name == name and a.call_args == args]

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
