"""Which meals are served, taught meals included (issue 26): the world observes `(served M)` for the meals of its
file, from what each plate carried on held (`served-on`); a meal taught ("meal four is chicken and soda") or
changed ("meal two has chicken now") is served by the same rule, from the meals the robot knows now."""
from __future__ import annotations

from collections.abc import Mapping

from planner.strips import Fact


def with_meals_served(facts: frozenset[Fact], known: Mapping[str, tuple[str, ...]]) -> frozenset[Fact]:
    """`facts` with `(served M)` for each meal in `known` (meal -> its foods) some plate carried on held exactly,
    and none for a meal `known` gives other foods than some plate held."""
    if not known:
        return facts
    plates: dict[str, set[str]] = {}
    for f in facts:
        if f[0] == "served-on":
            plates.setdefault(f[2], set()).add(f[1])
    held = [sorted(foods) for foods in plates.values()]
    served = {("served", meal) for meal, foods in known.items() if foods and sorted(foods) in held}
    return frozenset(f for f in facts if not (f[0] == "served" and f[1] in known)) | served
