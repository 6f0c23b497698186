"""Loose objects: boxes on the tables, held where they lie by friction joints or pinned to a carried place."""

from __future__ import annotations

import math

import pymunk

from .conveyor import Conveyor
from .physics import HAND_GAP, OBJECT_FILTER, OBJECT_FRICTION_FORCE, OBJECT_FRICTION_TORQUE, OBJECT_MASS
from .world_file import PlaceSpec, WorldSpec


class LooseObjects:
    """Each object's body and size, and the joints holding a loose one where it lies (removed while held)."""

    def __init__(self, space: pymunk.Space, spec: WorldSpec, conveyor: Conveyor) -> None:
        self.space, self.spec, self.conveyor = space, spec, conveyor
        self.bodies: dict[str, pymunk.Body] = {}
        self.sizes: dict[str, float] = {o.name: o.size for o in spec.objects}
        self.removed: set[str] = set()  # objects taken out of the world (a fault): named, but not there
        # table friction, or a pin to a carried place so it rides the belt
        self._holds: dict[str, tuple[pymunk.Constraint, ...]] = {}

    def build(self) -> None:
        """Add every object of the spec to the space and settle it where it lies."""
        for o in self.spec.objects:
            body = pymunk.Body(OBJECT_MASS, pymunk.moment_for_box(OBJECT_MASS, (o.size, o.size)))
            body.position = (o.x, o.y)
            shape = pymunk.Poly.create_box(body, (o.size, o.size))
            shape.friction = 0.5
            shape.filter = OBJECT_FILTER
            self.space.add(body, shape)
            self.bodies[o.name] = body
            self.settle(o.name)

    def unsettle(self, name: str) -> None:
        """Free a loose object from what holds it where it lies (before the gripper takes it)."""
        self.space.remove(*self._holds.pop(name, ()))

    def settle(self, name: str) -> None:
        """Hold a loose object where it lies: pinned to a carried place it is on, else table friction."""
        body = self.bodies[name]
        body.velocity, body.angular_velocity = (0.0, 0.0), 0.0  # it is set down, not thrown
        for pname, carrier in self.conveyor.carried.items():
            if self.conveyor.place_now(pname).contains(body.position.x, body.position.y):
                pin = pymunk.PivotJoint(carrier, body, body.position)
                turn = pymunk.GearJoint(carrier, body, body.angle - carrier.angle, 1.0)
                self.space.add(pin, turn)
                self._holds[name] = (pin, turn)
                return
        static = self.space.static_body
        pivot = pymunk.PivotJoint(static, body, (0, 0), (0, 0))
        pivot.max_bias = 0
        pivot.max_force = OBJECT_FRICTION_FORCE
        gear = pymunk.GearJoint(static, body, 0.0, 1.0)
        gear.max_bias = 0
        gear.max_force = OBJECT_FRICTION_TORQUE
        self.space.add(pivot, gear)
        self._holds[name] = (pivot, gear)

    def present(self, name: str) -> bool:
        """True if object `name` is in the world (not removed by a fault)."""
        return name in self.bodies

    def where(self, name: str) -> tuple[float, float] | None:
        """Where object `name` is now, or None when it is not in the world."""
        body = self.bodies.get(name)
        return None if body is None else (body.position.x, body.position.y)

    def remove(self, name: str) -> None:
        """Take an object out of the world altogether (let go of it first if it is gripped)."""
        body = self.bodies.pop(name)
        self.unsettle(name)
        self.space.remove(body, *body.shapes)
        self.removed.add(name)

    def free_spot(self, place: PlaceSpec, name: str, gripped: str | None) -> tuple[float, float] | None:
        """A point on `place`'s footprint where `name` fits without overlapping another object (the one
        `gripped` aside): the centre if it is clear, else the nearest clear point on a grid over the
        footprint. Pass a carried place as it is now (Conveyor.place_now)."""
        size = self.sizes[name]
        step = size + HAND_GAP
        # keep the whole object on the footprint when it is big enough, else just its centre
        hw, hd = max(place.width - size, 0.0) / 2, max(place.depth - size, 0.0) / 2
        nx, ny = int(hw // step), int(hd // step)
        spots = sorted(
            ((place.x + i * step, place.y + j * step) for i in range(-nx, nx + 1) for j in range(-ny, ny + 1)),
            key=lambda p: (math.hypot(p[0] - place.x, p[1] - place.y), p),
        )
        others = [(b.position, self.sizes[n]) for n, b in self.bodies.items() if n != name and n != gripped]
        for x, y in spots:
            if all(max(abs(x - pos.x), abs(y - pos.y)) >= (size + s) / 2 + HAND_GAP for pos, s in others):
                return (x, y)
        return None
