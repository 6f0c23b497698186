"""The belt in the plan: the plate's room as facts the planner counts with, and sending the plate on.

The world says how much room the plate at the arm has left, `(room plate n2)`, and which plate stands there,
`(at-arm plate_1)`. Putting a thing on the plate takes one place (`n2` -> `n1`), taking one off gives one
back, so a meal that does not fit has no plan. `nextPlate()` carries the plate on, with all on it, and brings
an empty one: ground from the state it starts in, since which foods ride away and which bins bring out
another (those `stocked`) is read off that state. It cannot be undone."""
from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass

from planner.strips import Fact, GroundAction
from sim2d.catalog import SMALL_NUMBER_WORDS

ROBOT = "robot"
# The belt's record of the service: what each plate carried on held, the meals served, what each bin holds. Read by questions and
# checks; no action needs or changes it, so it is left out of what is planned over and exported.
RECORD = ("served", "served-on", "stock")


@dataclass(frozen=True)
class Belt:
    """The plate the belt brings, how many things it holds, and each food's bin (where another comes from)."""

    plate: str
    holds: int
    homes: tuple[tuple[str, str], ...] = ()


def room(n: int) -> str:
    return f"n{n}"


def free_places(state: Iterable[Fact], plate: str) -> int | None:
    """How many more things the plate at the arm takes, as the state says; None when it says nothing."""
    return next((int(f[2][1:]) for f in state if f[0] == "room" and f[1] == plate), None)


def plate_number(state: Iterable[Fact]) -> int | None:
    """Which plate is at the arm (1 for the first the belt brought), or None without a belt."""
    return next((int(f[1].rsplit("_", 1)[1]) for f in state if f[0] == "at-arm"), None)


def on_plate(state: Iterable[Fact], plate: str) -> list[str]:
    return sorted(f[1] for f in state if f[0] == "on" and len(f) == 3 and f[2] == plate)


def counted(actions: list[GroundAction], belt: Belt) -> list[GroundAction]:
    """The actions with each put on and take off the plate made to count its room (one ground action for
    each count it can start from); the rest as they are."""
    out: list[GroundAction] = []
    for a in actions:
        onto = a.name == "placeObject" and len(a.args) == 2 and a.args[1] == belt.plate
        off = a.name == "graspObject" and len(a.args) == 2 and a.args[1] == belt.plate
        if not (onto or off):
            out.append(a)
            continue
        for k in (range(1, belt.holds + 1) if onto else range(belt.holds)):
            before, after = ("room", belt.plate, room(k)), ("room", belt.plate, room(k - 1 if onto else k + 1))
            out.append(GroundAction(a.name, (*a.args, room(k)), a.pre | {before}, a.add | {after},
                                    a.delete | {before}, a.reversible, a.call_args))
    return out


def next_plate(state: frozenset[Fact], belt: Belt) -> GroundAction | None:
    """nextPlate() from `state`: the plate at the arm and all on it go; an empty plate, with all its room,
    comes; each bin that is stocked brings out another of the food that went. None without a belt."""
    k = plate_number(state)
    if k is None:
        return None
    homes: Mapping[str, str] = dict(belt.homes)
    going = on_plate(state, belt.plate)
    refills = {("on", f, homes[f]) for f in going if f in homes and ("stocked", homes[f]) in state}
    free = free_places(state, belt.plate)
    delete = {("on", f, belt.plate) for f in going} | {("at-arm", f"{belt.plate}_{k}")}
    if free is not None:
        delete.add(("room", belt.plate, room(free)))
    add = {("at-arm", f"{belt.plate}_{k + 1}")} | refills
    if belt.holds:
        add.add(("room", belt.plate, room(belt.holds)))
    return GroundAction("nextPlate", (), frozenset({("handempty", ROBOT)}), frozenset(add),
                        frozenset(delete - add), reversible=False)


def why_unreachable(goal_holds: Iterable[Fact], state: frozenset[Fact], plate: str, homes: Mapping[str, str],
                    label: Callable[[str], str]) -> str | None:
    """Why a goal of things on the plate has no plan, said before "OK.": a bin with none of what is wanted
    left, or too little room on the plate at the arm; None when it is neither."""
    new_plate = any(f[0] == "at-arm" for f in goal_holds)
    wanted = [f[1] for f in sorted(goal_holds) if f[0] == "on" and f[2] == plate and (new_plate or f not in state)]
    there = {f[1] for f in state if f[0] in ("on", "on-floor")} | {f[2] for f in state if f[0] == "holding"}
    if new_plate:  # what is on the plate now rides away with it
        there -= set(on_plate(state, plate))
    empty = [homes[f] for f in wanted if f not in there and ("empty", homes.get(f, "")) in state]
    if empty:
        return f"{listed_names([label(b) for b in empty])} {'is' if len(empty) == 1 else 'are'} empty"
    free = free_places(state, plate)
    if free is not None and len(wanted) > free and not new_plate:
        return f"it needs {_places(len(wanted))} on the plate; {_count(free)} {'is' if free == 1 else 'are'} free"
    return None


def listed_names(items: list[str]) -> str:
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def _count(n: int) -> str:
    return "none" if n == 0 else SMALL_NUMBER_WORDS.get(n, str(n))


def _places(n: int) -> str:
    return f"{_count(n)} place" + ("" if n == 1 else "s")


def fits(goal_holds: Iterable[Fact], goal_absent: Iterable[Fact], state: frozenset[Fact], belt: Belt) -> bool:
    """Whether the plate can take what the goal wants on it: a cheap bound that holds for every plan, so the
    search is not made to prove, step by step, that five things do not go on a plate of four. The room is the
    plate's free places and those of what the goal names (only that can be moved off: nothing else on the
    plate is involved), or the whole of an empty plate when the goal asks for the next one."""
    holds = list(goal_holds)
    if not belt.holds:
        return True
    wanted = sum(1 for f in holds if f[0] == "on" and len(f) == 3 and f[2] == belt.plate)
    if any(f[0] == "at-arm" for f in holds):
        return wanted <= belt.holds
    free = free_places(state, belt.plate)
    if free is None:
        return True
    named = {w for f in (*holds, *goal_absent) for w in f[1:]}
    return wanted <= free + sum(1 for f in on_plate(state, belt.plate) if f in named)
