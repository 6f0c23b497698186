"""The simulated world: a top-down pymunk space, facts read off it, and one running primitive."""

from __future__ import annotations

import math
import os

import pymunk

from .primitives import PRIMITIVES, Primitive
from .world_file import PlaceSpec, WorldSpec, load_world_spec

DT = 1 / 60  # fixed step: same calls give the same trajectory

ROBOT_RADIUS = 0.25
ROBOT_MASS = 10.0
# The control body drags the robot through these joints; max_force sets how hard it can
# accelerate/brake (25 N / 10 kg = 2.5 m/s^2) and how hard it resists being shoved.
ROBOT_PIVOT_FORCE = 25.0
ROBOT_GEAR_FORCE = 5.0
MAX_TURN = 2.0  # rad/s, the gear's max_bias caps how fast it corrects heading

OBJECT_MASS = 0.2
# Top-down there is no gravity, so table friction is emulated with joints to the static body.
OBJECT_FRICTION_FORCE = 1.0
OBJECT_FRICTION_TORQUE = 0.01

# Collision categories: blocks sit *on* desks, so they must not collide with them.
CAT_ROBOT, CAT_DESK, CAT_OBJECT = 0b001, 0b010, 0b100
ALL = pymunk.ShapeFilter.ALL_MASKS()


class World:
    """A world built from a WorldSpec; step() it headless or from a render loop."""

    def __init__(self, spec: WorldSpec) -> None:
        self.spec = spec
        self.places: dict[str, PlaceSpec] = {p.name: p for p in spec.places}
        self.time = 0.0
        self.held: str | None = None  # hook for graspObject: name of the object in the gripper
        self._status = "idle"
        self._current: Primitive | None = None
        self._last_failure: str | None = None

        self.space = pymunk.Space()
        self.space.gravity = (0, 0)
        self.space.damping = 0.8  # keeps 80% of velocity per second, so loose bodies settle
        self.space.iterations = 10
        self._build_desks()
        self._build_robot()
        self.object_bodies: dict[str, pymunk.Body] = {}
        self._build_objects()

    @classmethod
    def from_name(cls, name_or_path: str | os.PathLike[str]) -> World:
        return cls(load_world_spec(name_or_path))

    # -- construction -------------------------------------------------------------

    def _build_desks(self) -> None:
        flt = pymunk.ShapeFilter(categories=CAT_DESK, mask=ALL ^ CAT_OBJECT)
        for p in self.spec.places:
            hw, hd = p.width / 2, p.depth / 2
            verts = [(p.x - hw, p.y - hd), (p.x + hw, p.y - hd), (p.x + hw, p.y + hd), (p.x - hw, p.y + hd)]
            shape = pymunk.Poly(self.space.static_body, verts)
            shape.friction = 0.5
            shape.filter = flt
            self.space.add(shape)

    def _build_robot(self) -> None:
        r = self.spec.robot
        body = pymunk.Body(ROBOT_MASS, pymunk.moment_for_circle(ROBOT_MASS, 0, ROBOT_RADIUS))
        body.position = (r.x, r.y)
        body.angle = math.radians(r.heading)
        shape = pymunk.Circle(body, ROBOT_RADIUS)
        shape.friction = 0.5
        shape.filter = pymunk.ShapeFilter(categories=CAT_ROBOT, mask=ALL)
        # Control-body idiom (pymunk examples/tank.py): we steer a kinematic body and joints
        # drag the real robot after it with bounded force, so motion stays physical.
        control = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
        control.position = body.position
        control.angle = body.angle
        pivot = pymunk.PivotJoint(control, body, (0, 0), (0, 0))
        pivot.max_bias = 0  # match velocity only, never snap position
        pivot.max_force = ROBOT_PIVOT_FORCE
        gear = pymunk.GearJoint(control, body, 0.0, 1.0)
        gear.error_bias = 0  # correct heading fully each step...
        gear.max_bias = MAX_TURN  # ...but no faster than MAX_TURN
        gear.max_force = ROBOT_GEAR_FORCE
        self.space.add(body, shape, control, pivot, gear)
        self.robot_body, self.control_body = body, control

    def _build_objects(self) -> None:
        flt = pymunk.ShapeFilter(categories=CAT_OBJECT, mask=ALL ^ CAT_DESK)
        static = self.space.static_body
        for o in self.spec.objects:
            body = pymunk.Body(OBJECT_MASS, pymunk.moment_for_box(OBJECT_MASS, (o.size, o.size)))
            body.position = (o.x, o.y)
            shape = pymunk.Poly.create_box(body, (o.size, o.size))
            shape.friction = 0.5
            shape.filter = flt
            pivot = pymunk.PivotJoint(static, body, (0, 0), (0, 0))
            pivot.max_bias = 0
            pivot.max_force = OBJECT_FRICTION_FORCE
            gear = pymunk.GearJoint(static, body, 0.0, 1.0)
            gear.max_bias = 0
            gear.max_force = OBJECT_FRICTION_TORQUE
            self.space.add(body, shape, pivot, gear)
            self.object_bodies[o.name] = body

    # -- motion commands used by primitives ---------------------------------------

    def drive(self, speed: float, turn: float) -> None:
        """Command forward `speed` (m/s) along the robot's heading and a heading change `turn` (rad)."""
        body = self.robot_body
        self.control_body.velocity = body.rotation_vector * speed
        self.control_body.angular_velocity = 0
        self.control_body.angle = body.angle + turn  # the gear closes this at <= MAX_TURN

    def brake(self) -> None:
        """Stop commanding motion; the joints decelerate the robot with bounded force."""
        self.drive(0.0, 0.0)

    # -- primitives ---------------------------------------------------------------

    def primitives(self) -> list[str]:
        return sorted(PRIMITIVES)

    def start(self, action: str, args: tuple[str, ...] = ()) -> None:
        """Begin primitive `action(*args)`, first terminating any running one."""
        cls = PRIMITIVES.get(action)
        if cls is None:
            raise ValueError(f"unknown primitive {action!r} (known: {', '.join(self.primitives())})")
        prim = cls(self, tuple(args))  # validates args before we disturb the running one
        if self._current is not None:
            self._current.terminate(self, "halted")
        self._current = prim
        self._status = "running"
        self._last_failure = None
        prim.initialise(self)

    def halt(self) -> None:
        """Terminate the running primitive (its status: "halted") and brake."""
        if self._current is not None:
            self._current.terminate(self, "halted")
            self._current = None
        self.brake()
        self._status = "idle"

    @property
    def status(self) -> str:
        return self._status

    @property
    def current(self) -> tuple[str, tuple[str, ...]] | None:
        return None if self._current is None else (self._current.name, self._current.args)

    @property
    def failure(self) -> str | None:
        """Why the most recent primitive failed, if it did."""
        return self._last_failure if self._status == "failed" else None

    def step(self) -> None:
        """Advance DT: update the running primitive, then the physics."""
        prim = self._current
        if prim is not None:
            result = prim.update(self)
            if result != "running":
                prim.terminate(self, result)
                self._current = None
                self._status = result
                self._last_failure = prim.failure
        self.space.step(DT)
        self.time += DT

    # -- reading the world --------------------------------------------------------

    @property
    def robot_pose(self) -> tuple[float, float, float]:
        b = self.robot_body
        return (b.position.x, b.position.y, math.degrees(b.angle) % 360.0)

    def body_positions(self) -> dict[str, tuple[float, float, float]]:
        """Name -> (x, y, angle in degrees) for every moving body, robot first."""
        out = {"robot": self.robot_pose}
        for name, b in self.object_bodies.items():
            out[name] = (b.position.x, b.position.y, math.degrees(b.angle) % 360.0)
        return out

    def facts(self) -> frozenset[tuple[str, ...]]:
        """Facts read off the physics now (nothing is remembered between calls)."""
        facts: set[tuple[str, ...]] = set()
        rx, ry = self.robot_body.position
        for p in self.spec.places:
            if math.hypot(rx - p.zone.x, ry - p.zone.y) <= p.zone.radius:
                facts.add(("at", "robot", p.name))
        for name, b in self.object_bodies.items():
            if name == self.held:
                facts.add(("holding", "robot", name))
                continue
            for p in self.spec.places:
                if p.contains(b.position.x, b.position.y):
                    facts.add(("on", name, p.name))
        return frozenset(facts)
