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
        # how many more of each object its place holds (a bin's supply), and what rides a served plate
        self.supply: dict[str, int] = {o.name: o.supply - 1 for o in spec.objects}
        self.served: list[tuple[pymunk.Body, str, pymunk.Body, tuple[pymunk.Constraint, ...]]] = []

    def build(self) -> None:
        """Add every object of the spec to the space and settle it where it lies."""
        for o in self.spec.objects:
            self._add(o.name, o.size, o.x, o.y)

    def _add(self, name: str, size: float, x: float, y: float) -> None:
        """A box of edge `size` at (x, y), settled where it lies."""
        body = pymunk.Body(OBJECT_MASS, pymunk.moment_for_box(OBJECT_MASS, (size, size)))
        body.position = (x, y)
        shape = pymunk.Poly.create_box(body, (size, size))
        shape.friction = 0.5
        shape.filter = OBJECT_FILTER
        self.space.add(body, shape)
        self.bodies[name] = body
        self.settle(name)

    def serve(self, plate: pymunk.Body, gone: pymunk.Body | None) -> list[str]:
        """The belt has carried `plate` on: what is pinned to it rides on with it, no longer one of the world's
        objects, and its place brings out another while its supply lasts; what rode `gone` (the plate off
        the belt's end) leaves the world. Returns the objects served."""
        out = []
        for name, joints in list(self._holds.items()):
            if joints and joints[0].a is plate:
                self.served.append((plate, name, self.bodies.pop(name), self._holds.pop(name)))
                out.append(name)
                spec = next(o for o in self.spec.objects if o.name == name)
                # a new one, where the first lay (before it settles, nothing is held by the old joints)
                if self.supply.get(name, 0) > 0 and spec.on is not None:
                    self.supply[name] -= 1
                    self._add(name, spec.size, spec.x, spec.y)
        for carrier, _, body, joints in [r for r in self.served if r[0] is gone]:
            self.space.remove(*joints, body, *body.shapes)
        self.served = [r for r in self.served if r[0] is not gone]
        return out

    def riding(self, plate: pymunk.Body) -> list[tuple[str, float, float, float]]:
        """What rides a plate carried on: each food's name, x, y and angle in degrees (for drawing)."""
        return [(name, b.position.x, b.position.y, math.degrees(b.angle) % 360.0)
                for carrier, name, b, _ in self.served if carrier is plate]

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
