"""Faults injected into a running world, for tests, transcripts and demos: what the robot must notice.

One table, FAULTS, holds each kind with its arguments and what it does; `parse_fault` reads the text form
used by the REPL's `:fault` and a transcript's `!` line ("slip", "move red_block beta_desk",
"move red_block 1.5 2", "push 0.5 0", "block beta_desk", "block 1 2", "remove red_block")."""

from __future__ import annotations

import math
from dataclasses import dataclass
from .physics import ROBOT_MASS, ROBOT_PIVOT_FORCE, ROBOT_RADIUS
from .rooms import Rooms

BOX = 0.6  # m: the edge of the box that `block` puts in the way

# kind -> (the arguments it takes, what it does): the usage line and `:help` are made from this
FAULTS: dict[str, tuple[str, str]] = {
    "slip": ("", "whatever the gripper holds slips out of it and falls where it is"),
    "move": ("OBJECT PLACE | OBJECT X Y", "someone moves an object onto a place, or to a point"),
    "push": ("DX DY", "someone shoves the robot about (DX, DY) metres"),
    "block": ("PLACE | X Y", "a box is put in the way to a place (half way there), or at a point"),
    "remove": ("OBJECT", "someone takes an object away"),
    "grip": ("", "the grip breaks: what it holds slips and no grasp holds, until `grip` again mends it"),
}


class FaultError(ValueError):
    """A fault that cannot be injected: bad text, an unknown name, or no room for it."""


@dataclass(frozen=True)
class Fault:
    kind: str
    args: tuple[str, ...] = ()

    def __str__(self) -> str:
        return " ".join((self.kind, *self.args))


def usage() -> str:
    return "; ".join(f"{k} {a}".strip() for k, (a, _) in FAULTS.items())


def parse_fault(text: str) -> Fault:
    """'move red_block 1.5 2' -> Fault('move', ('red_block', '1.5', '2')); FaultError when it is not one."""
    words = text.split()
    if not words or words[0].lower() not in FAULTS:
        raise FaultError(f"unknown fault {text.strip()!r}; faults: {usage()}")
    kind, args = words[0].lower(), tuple(words[1:])
    counts = {"slip": (0,), "move": (2, 3), "push": (2,), "block": (1, 2), "remove": (1,), "grip": (0,)}[kind]
    if len(args) not in counts:
        raise FaultError(f"{kind} takes {FAULTS[kind][0] or 'nothing'}, not {' '.join(args) or 'nothing'!r}")
    return Fault(kind, args)


def _number(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise FaultError(f"{text!r} is not a number") from None
    if not math.isfinite(value) or abs(value) > 1e4:
        raise FaultError(f"{text!r} is not a usable number")
    return value


def _object(world: Rooms, name: str) -> str:
    if name not in world.objects.bodies:
        known = ", ".join(world.objects.bodies) or "none"
        raise FaultError(f"no object {name!r} in the world (objects: {known})")
    return name


def _place_or_point(world: Rooms, args: tuple[str, ...]) -> tuple[str | None, tuple[float, float]]:
    if len(args) == 2:
        x, y = _number(args[0]), _number(args[1])
        if not world.scene.within_bounds(x, y, 0.0):
            raise FaultError(f"({x:g}, {y:g}) is outside the world")
        return None, (x, y)
    name = args[0]
    if name not in world.places:
        raise FaultError(f"no place {name!r} in the world (places: {', '.join(world.places)})")
    place = world.conveyor.place_now(name)
    return name, (place.x, place.y)


def inject(world: Rooms, fault: Fault) -> str:
    """Do the fault to the world; returns what was done, for the log. FaultError when it cannot be done."""
    match fault.kind:
        case "slip":
            name = world.gripper.let_go()
            if name is None:
                raise FaultError("the gripper holds nothing")
            return f"{name} slipped from the gripper"
        case "move":
            name = _object(world, fault.args[0])
            place, point = _place_or_point(world, fault.args[1:])
            if place is not None:
                spot = world.objects.free_spot(world.conveyor.place_now(place), name, world.gripper.bound)
                if spot is None:
                    raise FaultError(f"no room for {name} on {place}")
                point = spot
            if world.gripper.bound == name:
                world.gripper.let_go()
            world.objects.unsettle(name)
            body = world.objects.bodies[name]
            body.position = point  # a person carried it there: the one teleport, and it is the fault
            world.scene.space.reindex_shapes_for_body(body)
            world.objects.settle(name)
            return f"{name} moved to {place or f'({point[0]:g}, {point[1]:g})'}"
        case "push":
            dx, dy = _number(fault.args[0]), _number(fault.args[1])
            d = math.hypot(dx, dy)
            if d == 0:
                raise FaultError("push by nothing")
            # the drive's joints brake at ROBOT_PIVOT_FORCE / ROBOT_MASS, so this speed coasts about d metres
            speed = math.sqrt(2 * ROBOT_PIVOT_FORCE / ROBOT_MASS * d)
            world.body.body.velocity += (dx / d * speed, dy / d * speed)
            return f"robot pushed by ({dx:g}, {dy:g})"
        case "block":
            place, point = _place_or_point(world, fault.args)
            if place is not None:
                zone = world.conveyor.place_now(place).zone
                rx, ry = world.body.position
                point = ((rx + zone.x) / 2, (ry + zone.y) / 2)
            return _add_box(world, point, place)
        case "remove":
            name = _object(world, fault.args[0])
            if world.gripper.bound == name:
                world.gripper.let_go()
            world.objects.remove(name)
            return f"{name} removed"
        case "grip":
            gripper = world.gripper
            gripper.broken = not gripper.broken
            if not gripper.broken:
                return "the grip is mended"
            name = gripper.let_go()
            return "the grip broke" + (f"; {name} slipped from the gripper" if name else "")
    raise FaultError(f"unknown fault {fault.kind!r}")


def _add_box(world: Rooms, point: tuple[float, float], place: str | None) -> str:
    x, y = point
    if math.dist(point, world.body.position) < BOX / 2 * math.sqrt(2) + ROBOT_RADIUS:
        raise FaultError(f"no room for a box at ({x:g}, {y:g}): the robot is there")
    world.scene.add_box(x, y, BOX / 2, "a box")
    return f"a box put at ({x:.2f}, {y:.2f})" + (f" on the way to {place}" if place else "")
