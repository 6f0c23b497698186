"""The goals of clearing and re-plating (issue 26; read by nlu/plate_clearing.py): every food on the plate at the
arm back in its bin (`clearPlate`), the foods named back in theirs (`putBack`), a meal on the plate at the arm with
what else is on it put back first (`deliver` with the plate said), the next plate at the arm (`sendPlate`), and
nothing at all (`undo`: what the corrected
task did is undone, §3.6, and nothing more is wanted)."""
from __future__ import annotations

from collections.abc import Mapping
from typing import Protocol

from nlu.semantics import Instruction
from planner.belt import on_plate, plate_number
from planner.strips import Fact, Goal


class Situation(Protocol):
    """What these goals read of planning's situation (planner/tasking.py)."""

    @property
    def facts(self) -> frozenset[Fact]: ...
    @property
    def plate(self) -> str | None: ...
    @property
    def homes(self) -> Mapping[str, str]: ...
    @property
    def meals(self) -> Mapping[str, tuple[str, ...]]: ...


def _home(at: Situation, things: list[str]) -> frozenset[Fact]:
    return frozenset(("on", t, at.homes[t]) for t in things if t in at.homes)


def plate_goal(at: Situation, ins: Instruction) -> Goal | None:
    """The goal of one of the kitchen's own instructions, or None when `ins` is none of them."""
    plate = at.plate
    held = [f[2] for f in at.facts if f[:2] == ("holding", "robot") and f[2] in at.homes]
    match ins.action:
        case "undo":
            return Goal()
        case "sendPlate" if plate is not None:
            k = plate_number(at.facts) or 1
            return Goal(frozenset({("at-arm", f"{plate}_{k + 1}")}), order=(("at-arm", f"{plate}_{k + 1}"),))
        case "clearPlate" if plate is not None:
            return Goal(_home(at, [*on_plate(at.facts, plate), *held]) | {("handempty", "robot")})
        case "putBack":
            return Goal(_home(at, [a.symbol or "" for a in ins.args]) | {("handempty", "robot")})
        case "deliver" if plate is not None and len(ins.args) > 1:
            foods = list(at.meals.get(ins.args[0].symbol or "", ()))
            for new, old in ins.swaps:
                foods = [new if f == old else f for f in foods]
            if not foods:
                return None
            meal = tuple(("on", f, plate) for f in foods)
            others = [f for f in [*on_plate(at.facts, plate), *held] if f not in foods]
            return Goal(frozenset(meal) | _home(at, others), order=(*sorted(_home(at, others)), *meal))
    return None
