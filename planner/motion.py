"""Steps for motion by distance, angle and compass, and what a correction of a relative motion undoes.

The normative answers (issue 11, after the paper's relative-move question, §5): a corrected relative motion
undoes the part already moved or turned, then makes the corrected motion from where the corrected one began;
an absolute heading or place is reached from where the robot is; a distance corrected mid-drive ends at the
corrected distance from where the drive began."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

from nlu.semantics import Instruction
from planner.undo import Corrected
from planner.strips import GroundAction
from sim2d.catalog import DIRECTIONS, RELATIVE_MOTIONS

_RELATIVE = RELATIVE_MOTIONS
_CLOSE = 0.02  # metres: less than this still to drive is nothing to drive
_SMALL_TURN = 1.0  # degrees


def _num(x: float) -> str:
    return f"{x:.3f}".rstrip("0").rstrip(".") or "0"


def own_steps(ins: Instruction) -> list[GroundAction]:
    """The primitives of a motion, from wherever it starts."""
    a = {arg.sem_type: arg.symbol or "" for arg in ins.args}
    match ins.action:
        case "turn":
            sign = 1 if a["direction"] == "left" else -1  # counter-clockwise is left
            return [GroundAction("turn", (_num(sign * float(a["angle"])),))]
        case "drive":
            return [GroundAction("drive", (_num(float(a["sense"]) * float(a["distance"])),))]
        case "face":
            return [GroundAction("face", (a["heading"],))]
        case "driveHeading":
            return [GroundAction("face", (a["heading"],)), GroundAction("drive", (_num(float(a["distance"])),))]
        case "goThrough":
            return [GroundAction("goThrough", (a["location"],))]
        case "takePicture":
            return [GroundAction("takePicture", ())]
    raise ValueError(f"not a motion: {ins.action}")


def _direction(ins: Instruction, start_heading: float) -> tuple[float, float] | None:
    """The unit vector a drive goes along: its sense along the heading it began with, or its compass bearing."""
    a = {arg.sem_type: arg.symbol or "" for arg in ins.args}
    if ins.action == "drive":
        s = float(a["sense"])
        return (s * math.cos(start_heading), s * math.sin(start_heading))
    if ins.action == "driveHeading":
        bearing = math.radians(float(a["heading"]))
        return (math.sin(bearing), math.cos(bearing))  # compass 0 = +y, 90 = +x
    return None


def motion_plan(ins: Instruction, old: Instruction | None, corrected: Corrected | None,
                pose: tuple[float, float, float]) -> tuple[list[GroundAction], int] | None:
    """(steps, how many of them undo) for a motion, or None when it is not one."""
    try:
        steps = own_steps(ins)
    except (ValueError, KeyError):
        return None
    if corrected is None or old is None or old.action not in _RELATIVE or corrected.start_pose is None:
        return steps, 0
    x0, y0, h0 = corrected.start_pose
    x, y, h = pose
    if ins.action == "turn" and str(ins) == str(old):
        # the same turn again (going on after "hold on"): on to where it was turning to
        target = math.degrees(h0) + float(steps[0].args[0])
        rest = target - math.degrees(h)
        return ([GroundAction("turn", (_num(rest),))] if abs(rest) > _SMALL_TURN else []), 0
    old_line, new_line = _direction(old, h0), _direction(ins, h0)
    if old_line is not None and new_line is not None and math.dist(old_line, new_line) < 1e-6:
        # the same line, another distance: on from here to the corrected distance from where it began
        travelled = (x - x0) * new_line[0] + (y - y0) * new_line[1]
        metres = float(next(a.symbol for a in ins.args if a.sem_type == "distance") or 0)
        rest = metres - travelled
        face = steps[:-1]  # a compass drive faces its bearing first
        return face + ([GroundAction("drive", (_num(rest if ins.action == "driveHeading" or _forward(ins) else -rest),))]
                       if abs(rest) > _CLOSE else []), 0
    if ins.action not in _RELATIVE:
        return steps, 0  # an absolute heading or place: from where the robot is
    undo: list[GroundAction] = []
    back = (x - x0) * math.cos(h) + (y - y0) * math.sin(h)  # how far it went along the way it faces now
    if math.hypot(x - x0, y - y0) > _CLOSE:
        undo.append(GroundAction("drive", (_num(-back),)))
    turned = math.degrees(h - h0)
    if abs(turned) > _SMALL_TURN:
        undo.append(GroundAction("turn", (_num(-turned),)))
    return undo + steps, len(undo)


def _forward(ins: Instruction) -> bool:
    return float(next(a.symbol for a in ins.args if a.sem_type == "sense") or 1) > 0


@dataclass(frozen=True)
class Exit:
    """Where a planned motion would leave the map: the step, how far it can go (in the step's own units),
    and the line it would leave along (from `start`, along the unit vector `along`, `metres` long inside)."""

    step: GroundAction
    far: float
    start: tuple[float, float]
    along: tuple[float, float]
    metres: float


def off_the_map(steps: list[GroundAction], pose: tuple[float, float, float], grid: float,
                inside: Callable[[float, float], bool]) -> Exit | None:
    """The first step that would take the robot off the map, starting from `pose` (x, y, heading in radians);
    None when every step stays inside, or a step is not one whose end can be worked out beforehand (a goTo is
    routed and stays inside by itself)."""
    x, y, h = pose
    for step in steps:
        match step.name, step.args:
            case "move", (direction, units) if direction in DIRECTIONS:
                (ux, uy), length, scale = DIRECTIONS[direction], float(units) * grid, grid
            case "drive", (metres,):
                (ux, uy), length, scale = (math.cos(h), math.sin(h)), float(metres), 1.0
            case "turn", (degrees,):
                h += math.radians(float(degrees))
                continue
            case "face", (bearing,) if _is_number(bearing):
                h = math.radians(90.0 - float(bearing))
                continue
            case "takePicture", ():
                continue
            case _:
                return None
        sense = 1.0 if length >= 0 else -1.0
        if not inside(x + ux * length, y + uy * length):
            lo, hi = 0.0, abs(length)
            for _ in range(30):  # bisect for how far it can go: the map is convex, so inside is an interval
                mid = (lo + hi) / 2
                lo, hi = (mid, hi) if inside(x + ux * sense * mid, y + uy * sense * mid) else (lo, mid)
            return Exit(step, lo / scale, (x, y), (ux * sense, uy * sense), lo)
        x, y = x + ux * length, y + uy * length
    return None


def _is_number(text: str) -> bool:
    try:
        return math.isfinite(float(text))
    except ValueError:
        return False
