"""A script's steps made to fit the state they start from (means-ends): before each step whose preconditions do
not hold in the state predicted there, the steps that make them hold are planned; its places tied to its things
are read off that world. A step that cannot be made to hold leaves the course without steps, which is said
before "OK.", not found out by failing."""
from __future__ import annotations

from typing import Mapping, Protocol

from planner.domain import Domain
from planner.library import PRIMITIVES
from planner.scripts import Call, ExpandError
from planner.strips import Fact, Goal, GroundAction


class Planner(Protocol):
    domain: Domain | None
    actions: list[GroundAction]

    def plan(self, state: frozenset[Fact], goal: Goal) -> list[GroundAction] | None: ...


def untie(calls: list[Call], facts: frozenset[Fact], homes: Mapping[str, str],
          doorways: Mapping[str, str] | None = None) -> list[Call]:
    """Each tied place ("fries.home", "fries.place", "lounge.doorway") as the place it is in this world: where the
    thing belongs, or where it lies when the script begins (where it belongs while it is in hand), or the doorway
    of the room it is or stands in."""
    on = {f[1]: f[2] for f in facts if f[0] == "on" and len(f) == 3}

    def place(arg: str) -> str:
        thing, dot, kind = arg.rpartition(".")
        if not dot or not thing:
            return arg
        if kind == "doorway":
            found = (doorways or {}).get(thing)
            if found is None:
                raise ExpandError(f"I do not know which doorway the {thing.replace('_', ' ')} is through")
            return found
        found = (homes.get(thing) or on.get(thing)) if kind == "home" else (on.get(thing) or homes.get(thing))
        if found is None:
            raise ExpandError(f"I do not know where the {thing.replace('_', ' ')} belongs")
        return found

    return [Call(c.name, tuple(place(a) for a in c.args)) for c in calls]


def fit(state: frozenset[Fact], given: tuple[GroundAction, ...], planner: Planner
        ) -> tuple[GroundAction, ...] | None:
    """The given steps from `state`, each preceded by what makes it possible there (putting down what is in
    hand, going where its thing now lies); None when a step cannot be made possible. A step the planner has
    no model of runs as it is."""
    out: list[GroundAction] = []
    for step in given:
        # grounded as said, without its model: no way of doing it fitted the world it was planned in
        unfitted = not step.pre and bool(PRIMITIVES[step.name].pre) if step.name in PRIMITIVES else False
        if unfitted or not step.pre <= state:
            options = _options(state, step, planner)
            fitting = [a for a in options if a.pre <= state]
            means, step = ([], fitting[0]) if fitting else _means(state, options, planner)
            if step is None:
                return None
            for m in means:
                out.append(m)
                state = m.apply(state)
        out.append(step)
        state = step.apply(state)
    return tuple(out)


def _options(state: frozenset[Fact], step: GroundAction, planner: Planner) -> list[GroundAction]:
    """The ways of doing `step`'s primitive call over `state` (where its thing lies there, say)."""
    if planner.domain is not None:
        return planner.domain.matching(step.name, step.call_args, state)
    return [a for a in planner.actions if a.name == step.name and a.call_args == step.call_args]


def _means(state: frozenset[Fact], options: list[GroundAction], planner: Planner
           ) -> tuple[list[GroundAction], GroundAction | None]:
    """The steps to the preconditions of the first way of doing a step that can be reached (the fewest unmet
    first), and that way; ([], None) when none can."""
    for option in sorted(options, key=lambda a: len(a.pre - state))[:4]:
        found = planner.plan(state, Goal(option.pre))
        if found is not None:
            return found, option
    return [], None
