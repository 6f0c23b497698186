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
          relations: Mapping[str, Mapping[str, str]] | None = None) -> list[Call]:
    """Each tied place ("fries.home", "fries.place", "lounge.doorway", "beta_desk.other") as the place it is in
    this world: where the thing belongs, or where it lies when the script begins (where it belongs while it is in
    hand), or how the world relates a place to it (its room's doorway, the other place of its kind); a tied thing
    ("beta_desk.on.red_block") as the one lying on that place when the script begins."""
    on = {f[1]: f[2] for f in facts if f[0] == "on" and len(f) == 3}
    others: set[str] = set()

    def place(arg: str) -> str:
        if arg.lstrip("-").replace(".", "", 1).isdigit():
            return arg  # a motion's amount (drive(1.5)), no tie
        if ".on." in arg:
            return _lying_on(*arg.split(".on.", 1), on)
        if ".in." in arg:
            return _standing_in(*arg.split(".in.", 1), relations or {})
        thing, dot, kind = arg.rpartition(".")
        if not dot or not thing:
            return arg
        if kind in (relations or {}):
            found = (relations or {})[kind].get(thing)
            if found is None:
                raise ExpandError(f"I do not know the {kind} of the {thing.replace('_', ' ')}")
            if kind == "other":
                others.add(found)
            return found
        found = (homes.get(thing) or on.get(thing)) if kind == "home" else (on.get(thing) or homes.get(thing))
        if found is None:
            raise ExpandError(f"I do not know where the {thing.replace('_', ' ')} belongs")
        return found

    return _taken_from_there([Call(c.name, tuple(place(a) for a in c.args)) for c in calls], others, on)


def _standing_in(room: str, taught: str, relations: Mapping[str, Mapping[str, str]]) -> str:
    """The place in `room` of the kind of the lesson's own (`taught`): that one if it stands there, else the
    one of its kind there, else the room itself (the office has no table: into the office)."""
    rooms, kinds = relations.get("room", {}), relations.get("kind", {})
    there = sorted(p for p, r in rooms.items() if r == room and kinds.get(p) == kinds.get(taught))
    return taught if taught in there else there[0] if len(there) == 1 else room


def _lying_on(place: str, taught: str, on: Mapping[str, str]) -> str:
    """The thing lying on `place` now: the lesson's own (`taught`) if it lies there, else the one thing there;
    ExpandError saying so when none does, or several and which one is not said."""
    there = sorted(t for t, p in on.items() if p == place)
    if taught in there:
        return taught
    if len(there) != 1:
        said = place.replace("_", " ")
        raise ExpandError(f"nothing lies on the {said}" if not there else
                          f"there are {len(there)} things on the {said}: say which one")
    return there[0]


def _taken_from_there(calls: list[Call], places: set[str], on: Mapping[str, str]) -> list[Call]:
    """A thing the lesson took from the other place ("grab the red block off the Alpha desk", the other desk then)
    is, when that place is another now, the one thing lying there: the lesson's thing where it lies there still."""
    swaps: dict[str, str] = {}
    at: str | None = None
    for c in calls:
        if c.name in ("goTo", "approach") and c.args:
            at = c.args[0]
        source = c.args[1] if c.name == "retrieveFrom" and len(c.args) > 1 else at if c.name == "graspObject" else None
        thing = c.args[0] if c.args and source in places else None
        if thing and thing not in swaps and on.get(thing) != source:
            there = [t for t, p in on.items() if p == source]
            if len(there) == 1:
                swaps[thing] = there[0]
    return [Call(c.name, tuple(swaps.get(a, a) for a in c.args)) for c in calls] if swaps else calls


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
