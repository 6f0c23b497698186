"""The simulated world: a top-down pymunk space, facts read off it, and one running primitive."""

from __future__ import annotations

import dataclasses
import math
import os

import pymunk

from .faults import Fault, inject, parse_fault
from .gripper import Gripper
from .physics import (  # noqa: F401  (re-exported: tests and render read them here)
    ALL, CAT_DESK, CAT_OBJECT, CAT_ROBOT, CAT_WALL, DT, EDGE, HAND_GAP, HELD_FILTER, MAX_TURN, OBJECT_FILTER,
    OBJECT_FRICTION_FORCE, OBJECT_FRICTION_TORQUE, OBJECT_MASS, OBSTACLES, OVERHEAD_FILTER, ROBOT_GEAR_FORCE,
    ROBOT_MASS, ROBOT_PIVOT_FORCE, ROBOT_RADIUS, SWEEP_MARGIN,
)
from .primitives import PRIMITIVES, Primitive
from .spatial import PlaceGrid
from .world_file import PlaceSpec, WorldSpec, load_world_spec

COMPASS = ("north", "northeast", "east", "southeast", "south", "southwest", "west", "northwest")
FACING_WITHIN = 5.0  # degrees: ("facing", "robot", "east") holds only this close to due east
VIEW_ANGLE = 60.0  # degrees: takePicture's field of view, centred on the heading
VIEW_RANGE = 10.0  # metres
CONTROL_EVERY = 3  # physics steps per controller update: primitives command at 20 Hz, the physics runs at 60
FLOOR_REACH = 1.5  # m: a grasp creeps up to an object on the floor this close (GraspObject.REACH + a little)


@dataclasses.dataclass(frozen=True)
class Picture:
    """What takePicture saw: names of the places and objects in view, nearest first, and the pose."""

    time: float  # simulated seconds
    x: float
    y: float
    bearing: float  # compass degrees, 0 = north, 90 = east
    seen: tuple[str, ...]



class World:
    """A world built from a WorldSpec; step() it headless or from a render loop."""

    def __init__(self, spec: WorldSpec) -> None:
        self.spec = spec
        self.places: dict[str, PlaceSpec] = {p.name: p for p in spec.places}
        self.time = 0.0
        # what tools did, as the workpiece records it: (use, workpiece, tool) -> fraction of the job done;
        # a job is done at 1.0 and cannot be undone
        self.work: dict[tuple[str, str, str], float] = {}
        self.arm_height = 0.0  # 0 = down, 1 = up; raiseArm/lowerArm move it at ARM_RATE
        self.removed: set[str] = set()  # objects taken out of the world (a fault): named, but not there
        self.blocks: list[tuple[pymunk.Shape, str]] = []  # obstacles put in the way (a fault), with their names
        self._status = "idle"
        self._current: Primitive | None = None
        self._wake = 0.0  # the running primitive is next updated at this time (World.rest)
        self.commanded_speed = 0.0  # m/s, the last drive command's (World.drive)
        self._last_failure: str | None = None
        self.pictures: list[Picture] = []  # every takePicture, oldest first
        self.obstacle_names: dict[pymunk.Shape, str] = {}  # static shape -> how a failure names it

        self.space = pymunk.Space()
        self.space.gravity = (0, 0)
        self.space.damping = 0.8  # keeps 80% of velocity per second, so loose bodies settle
        self.space.iterations = 10
        self._build_desks()
        self._build_walls()
        self._build_robot()
        # carried place -> the kinematic body the belt moves; its footprint and zone follow it
        self.carried_bodies: dict[str, pymunk.Body] = {}
        self._build_conveyor()
        self.object_bodies: dict[str, pymunk.Body] = {}
        self.object_sizes: dict[str, float] = {o.name: o.size for o in spec.objects}
        # the joints holding a loose object where it lies (removed while held): table friction,
        # or a pin to a carried place so it rides the belt; and gripping (while held)
        self._friction: dict[str, tuple[pymunk.Constraint, ...]] = {}
        self.gripper = Gripper(self)
        # places that never move, indexed by where their footprints lie: what an object is on is found fast
        self._fixed_places = [p for p in spec.places if not p.carried]
        self._place_grid = PlaceGrid(self._fixed_places)
        self._build_objects()
        self._build_bounds()

    @classmethod
    def from_name(cls, name_or_path: str | os.PathLike[str]) -> World:
        return cls(load_world_spec(name_or_path))

    # -- construction -------------------------------------------------------------

    def _build_desks(self) -> None:
        flt = pymunk.ShapeFilter(categories=CAT_DESK, mask=ALL ^ CAT_OBJECT)
        for p in self.spec.places:
            if not p.solid:
                continue  # a spot on a map: nothing to bump into
            hw, hd = p.width / 2, p.depth / 2
            verts = [(p.x - hw, p.y - hd), (p.x + hw, p.y - hd), (p.x + hw, p.y + hd), (p.x - hw, p.y + hd)]
            shape = pymunk.Poly(self.space.static_body, verts)
            shape.friction = 0.5
            shape.filter = flt
            self.space.add(shape)
            self.obstacle_names[shape] = "the " + p.label

    def _build_walls(self) -> None:
        flt = pymunk.ShapeFilter(categories=CAT_WALL, mask=ALL)
        for w in self.spec.walls:
            shape = pymunk.Segment(self.space.static_body, (w.x0, w.y0), (w.x1, w.y1), w.thickness / 2)
            shape.friction = 0.5
            shape.filter = flt
            self.space.add(shape)
            self.obstacle_names[shape] = "a wall"

    def _build_robot(self) -> None:
        r = self.spec.robot
        body = pymunk.Body(ROBOT_MASS, pymunk.moment_for_circle(ROBOT_MASS, 0, ROBOT_RADIUS))
        body.position = (r.x, r.y)
        body.angle = math.radians(r.heading)
        shape = pymunk.Circle(body, ROBOT_RADIUS)
        shape.friction = 0.5
        shape.filter = OVERHEAD_FILTER if r.overhead else pymunk.ShapeFilter(categories=CAT_ROBOT, mask=ALL)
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

    def _build_conveyor(self) -> None:
        # The belt itself is only drawn: nothing rests on it but the carried place, which is a
        # shapeless kinematic body (the arm passes over it, and what is on it is pinned to it).
        for p in self.spec.places:
            if p.carried:
                body = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
                body.position = (p.x, p.y)
                self.space.add(body)
                self.carried_bodies[p.name] = body

    def _build_objects(self) -> None:
        for o in self.spec.objects:
            body = pymunk.Body(OBJECT_MASS, pymunk.moment_for_box(OBJECT_MASS, (o.size, o.size)))
            body.position = (o.x, o.y)
            shape = pymunk.Poly.create_box(body, (o.size, o.size))
            shape.friction = 0.5
            shape.filter = OBJECT_FILTER
            self.space.add(body, shape)
            self.object_bodies[o.name] = body
            self.settle(o.name)

    def _build_bounds(self) -> None:
        """Walls along the world's bounds, so nothing leaves the map however it is pushed."""
        bounds = getattr(self.spec, "bounds", None)
        if bounds is None:
            return
        x0, y0, x1, y1 = bounds
        flt = pymunk.ShapeFilter(categories=CAT_WALL, mask=ALL)
        for a, b in (((x0, y0), (x1, y0)), ((x1, y0), (x1, y1)), ((x1, y1), (x0, y1)), ((x0, y1), (x0, y0))):
            shape = pymunk.Segment(self.space.static_body, a, b, 0.05)
            shape.filter = flt
            self.space.add(shape)
            self.obstacle_names[shape] = EDGE

    def within_bounds(self, x: float, y: float, margin: float = ROBOT_RADIUS) -> bool:
        """True if a circle of `margin` at (x, y) lies inside the world's bounds (always, without bounds)."""
        bounds = getattr(self.spec, "bounds", None)
        if bounds is None:
            return True
        x0, y0, x1, y1 = bounds
        return x0 + margin <= x <= x1 - margin and y0 + margin <= y <= y1 - margin

    def unsettle(self, name: str) -> None:
        """Free a loose object from what holds it where it lies (before the gripper takes it)."""
        self.space.remove(*self._friction.pop(name, ()))

    def settle(self, name: str) -> None:
        """Hold a loose object where it lies: pinned to a carried place it is on, else table friction."""
        body = self.object_bodies[name]
        body.velocity, body.angular_velocity = (0.0, 0.0), 0.0  # it is set down, not thrown
        for pname, carrier in self.carried_bodies.items():
            if self.place_now(pname).contains(body.position.x, body.position.y):
                pin = pymunk.PivotJoint(carrier, body, body.position)
                turn = pymunk.GearJoint(carrier, body, body.angle - carrier.angle, 1.0)
                self.space.add(pin, turn)
                self._friction[name] = (pin, turn)
                return
        static = self.space.static_body
        pivot = pymunk.PivotJoint(static, body, (0, 0), (0, 0))
        pivot.max_bias = 0
        pivot.max_force = OBJECT_FRICTION_FORCE
        gear = pymunk.GearJoint(static, body, 0.0, 1.0)
        gear.max_bias = 0
        gear.max_force = OBJECT_FRICTION_TORQUE
        self.space.add(pivot, gear)
        self._friction[name] = (pivot, gear)

    # -- motion commands used by primitives ---------------------------------------

    def drive(self, speed: float, turn: float) -> None:
        """Command forward `speed` (m/s) along the robot's heading and a heading change `turn` (rad)."""
        angle = self.robot_body.angle
        control = self.control_body  # a kinematic body that never spins by itself: its angle is all it needs
        control.velocity = (math.cos(angle) * speed, math.sin(angle) * speed)
        control.angle = angle + turn  # the gear closes this at <= MAX_TURN
        self.commanded_speed = abs(speed)

    def rest(self, seconds: float) -> None:
        """The running primitive's command holds for `seconds`: it is not updated again until then. A cruise
        at a steady speed and heading needs no new command every step, and stepping then costs little more
        than pymunk's own step."""
        self._wake = self.time + seconds

    def brake(self) -> None:
        """Stop commanding motion; the joints decelerate the robot with bounded force."""
        self.drive(0.0, 0.0)

    def obstacle_ahead(self, clearance: float) -> bool:
        """True if a solid static shape (desk, wall) is within `clearance` of the robot's front.
        Three rays (centre line and either side) so a desk corner off the axis is seen too."""
        body = self.robot_body
        ahead, side = body.rotation_vector, body.rotation_vector.perpendicular()
        flt = pymunk.ShapeFilter(mask=OBSTACLES)  # objects and the robot itself are not obstacles
        for lateral in (0.0, 0.7 * ROBOT_RADIUS, -0.7 * ROBOT_RADIUS):
            start = body.position + side * lateral
            reach = math.sqrt(ROBOT_RADIUS**2 - lateral**2) + clearance  # to the front at this offset
            if self.space.segment_query_first(start, start + ahead * reach, 0.0, flt) is not None:
                return True
        return False

    def clearance(self, direction: tuple[float, float], reach: float) -> tuple[float, str | None]:
        """How far the robot can move along the unit vector `direction` (up to `reach`) before its body
        meets a wall or solid place, and what that is (None when nothing is within reach).
        The swept circle is a little narrower than the body, so a wall it slides along is not in
        the way; a corner within that margin is met by the physics instead."""
        body = self.robot_body
        start = body.position
        end = start + pymunk.Vec2d(*direction) * reach
        hit = self.space.segment_query_first(start, end, ROBOT_RADIUS - SWEEP_MARGIN, pymunk.ShapeFilter(mask=OBSTACLES))
        if hit is None:
            return reach, None
        return max(0.0, hit.alpha * reach - SWEEP_MARGIN), self.obstacle_names.get(hit.shape, "something")

    def blocker(self) -> str | None:
        """What solid thing (desk, wall, box) the robot is up against, if any."""
        hit = self.space.point_query_nearest(self.robot_body.position, ROBOT_RADIUS + 0.1, pymunk.ShapeFilter(mask=OBSTACLES))
        return None if hit is None else self.obstacle_names.get(hit.shape, "something")

    def path_clear(self, a: tuple[float, float], b: tuple[float, float], radius: float) -> bool:
        """True if a circle of `radius` can slide from a to b without touching a wall or solid place."""
        return self.space.segment_query_first(a, b, radius, pymunk.ShapeFilter(mask=OBSTACLES)) is None

    def room_for(self, point: tuple[float, float], radius: float) -> bool:
        """True if a circle of `radius` at `point` touches no wall or solid place."""
        return not self.space.point_query(point, radius, pymunk.ShapeFilter(mask=OBSTACLES))

    def in_sight(self, a: tuple[float, float], b: tuple[float, float], near: float = 0.2) -> bool:
        """True if no wall stands between a and b (a wall within `near` of b is the one b hangs on)."""
        dist = math.hypot(b[0] - a[0], b[1] - a[1])
        hit = self.space.segment_query_first(a, b, 0.0, pymunk.ShapeFilter(mask=CAT_WALL))
        return hit is None or hit.alpha * dist >= dist - near

    # -- the gripper, used by graspObject / placeObject ----------------------------

    @property
    def held(self) -> str | None:
        """The object in the hand, read off the grip joint and where the object is (Gripper.holding)."""
        return self.gripper.holding

    @property
    def arm_up(self) -> bool:
        return self.arm_height >= 1.0 - 1e-9

    def hand_point(self, name: str) -> pymunk.Vec2d:
        """Where object `name`'s centre sits when held: just in front of the robot, or right
        under an overhead gripper."""
        return self.gripper.hand_point(name)

    def inject(self, fault: str | Fault) -> str:
        """Inject a fault (sim2d.faults: slip, move, push, block, remove); returns what was done.
        Raises FaultError when it cannot be done; the world is then unchanged."""
        return inject(self, fault if isinstance(fault, Fault) else parse_fault(fault))

    def present(self, name: str) -> bool:
        """True if object `name` is in the world (not removed by a fault)."""
        return name in self.object_bodies

    def remove_object(self, name: str) -> None:
        """Take an object out of the world altogether (a fault: someone took it away)."""
        if self.gripper.bound == name:
            self.gripper.let_go()
        body = self.object_bodies.pop(name)
        self.unsettle(name)
        self.space.remove(body, *body.shapes)
        self.removed.add(name)

    def free_spot(self, place: PlaceSpec, name: str) -> tuple[float, float] | None:
        """A point on `place`'s footprint where `name` fits without overlapping another object:
        the centre if it is clear, else the nearest clear point on a grid over the footprint.
        Pass a carried place as it is now (World.place_now)."""
        size = self.object_sizes[name]
        step = size + HAND_GAP
        # keep the whole object on the footprint when it is big enough, else just its centre
        hw, hd = max(place.width - size, 0.0) / 2, max(place.depth - size, 0.0) / 2
        nx, ny = int(hw // step), int(hd // step)
        spots = sorted(
            ((place.x + i * step, place.y + j * step) for i in range(-nx, nx + 1) for j in range(-ny, ny + 1)),
            key=lambda p: (math.hypot(p[0] - place.x, p[1] - place.y), p),
        )
        others = [(b.position, self.object_sizes[n]) for n, b in self.object_bodies.items()
                  if n != name and n != self.gripper.bound]
        for x, y in spots:
            if all(max(abs(x - pos.x), abs(y - pos.y)) >= (size + s) / 2 + HAND_GAP for pos, s in others):
                return (x, y)
        return None

    # -- primitives ---------------------------------------------------------------

    def primitives(self) -> list[str]:
        return sorted(PRIMITIVES)

    def check(self, action: str, args: tuple[str, ...] = ()) -> None:
        """Raise ValueError, saying why, if `action(*args)` is not a primitive this world can start; change nothing."""
        cls = PRIMITIVES.get(action)
        if cls is None:
            raise ValueError(f"unknown primitive {action!r} (known: {', '.join(self.primitives())})")
        cls(self, tuple(args))  # the constructor validates and touches nothing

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
        self._wake = 0.0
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
        """Advance DT: update the running primitive and the belt, then the physics."""
        prim = self._current
        if self.gripper.returning:  # the arm puts back what it carried before anything else moves
            self.brake()
            self.gripper.update()
        elif prim is not None and self.time + 1e-9 >= self._wake:
            result = prim.update(self)
            if result != "running":
                prim.terminate(self, result)
                self._current = None
                self._status = result
                self._last_failure = prim.failure
            elif self._wake <= self.time + 1e-9:
                self._wake = self.time + (CONTROL_EVERY - 1) * DT  # the controller's own period
        if self.carried_bodies:
            self._run_belt()
        self.space.step(DT)
        self.time += DT

    # -- the conveyor ---------------------------------------------------------------

    def _run_belt(self) -> None:
        """Carry the carried place towards the station at the belt's speed; stop it there."""
        belt = self.spec.conveyor
        for body in self.carried_bodies.values():
            assert belt is not None  # the loader allows carried places only with a conveyor
            remaining = belt.station - body.position.x
            # the last step covers just the remainder, so it stops exactly at the station
            vx = max(-belt.speed, min(belt.speed, remaining / DT)) if abs(remaining) > 1e-9 else 0.0
            body.velocity = (vx, 0.0)

    @property
    def belt_running(self) -> bool:
        """True while the belt is still carrying something to the station."""
        return any(self.place_moving(name) for name in self.carried_bodies)

    def place_now(self, name: str) -> PlaceSpec:
        """Place `name` where it is now: a carried place's footprint and zone moved with its body."""
        p = self.places[name]
        body = self.carried_bodies.get(name)
        if body is None:
            return p
        dx, dy = body.position.x - p.x, body.position.y - p.y
        zone = dataclasses.replace(p.zone, x=p.zone.x + dx, y=p.zone.y + dy)
        return dataclasses.replace(p, x=body.position.x, y=body.position.y, zone=zone)

    def place_moving(self, name: str) -> bool:
        """True if `name` is a carried place not yet at the station (the belt is still moving it)."""
        body, belt = self.carried_bodies.get(name), self.spec.conveyor
        return body is not None and belt is not None and abs(body.position.x - belt.station) > 1e-9

    # -- reading the world --------------------------------------------------------

    def grid_position(self) -> tuple[int, int] | None:
        """The robot's position in map units, rounded, when the world has a grid."""
        if self.spec.grid is None:
            return None
        x, y = self.robot_body.position
        return (round(x / self.spec.grid), round(y / self.spec.grid))

    @property
    def robot_pose(self) -> tuple[float, float, float]:
        b = self.robot_body
        return (b.position.x, b.position.y, math.degrees(b.angle) % 360.0)

    def heading_degrees(self) -> float:
        """The robot's compass bearing in degrees, 0 <= b < 360: 0 = north (+y), 90 = east (+x)."""
        b = (90.0 - math.degrees(self.robot_body.angle)) % 360.0
        return 0.0 if b >= 360.0 - 1e-9 else b  # float rounding can make due north 360

    def facing(self) -> str | None:
        """The compass word ("northwest") the robot faces, if it is within FACING_WITHIN of one."""
        b = self.heading_degrees()
        i = round(b / 45.0) % 8
        off = abs((b - 45.0 * i + 180.0) % 360.0 - 180.0)
        return COMPASS[i] if off <= FACING_WITHIN else None

    def in_view(self) -> tuple[str, ...]:
        """Names of the places and objects in the camera's view now, nearest first: within VIEW_RANGE
        and VIEW_ANGLE / 2 of the heading, and not hidden behind a wall. A place is seen at its centre."""
        rx, ry = self.robot_body.position
        heading = self.robot_body.angle
        points = [(p.name, p.x, p.y) for p in (self.place_now(q.name) for q in self.spec.places)]
        points += [(n, b.position.x, b.position.y) for n, b in self.object_bodies.items()]
        seen: list[tuple[float, str]] = []
        for name, x, y in points:
            d = math.hypot(x - rx, y - ry)
            if d > VIEW_RANGE:
                continue
            off = math.atan2(y - ry, x - rx) - heading
            if abs(math.atan2(math.sin(off), math.cos(off))) > math.radians(VIEW_ANGLE / 2):
                continue
            if self.in_sight((rx, ry), (x, y)):
                seen.append((d, name))
        return tuple(name for _, name in sorted(seen))

    def take_picture(self) -> Picture:
        """Record what is in view now (World.pictures keeps it)."""
        x, y = self.robot_body.position
        pic = Picture(round(self.time, 6), x, y, self.heading_degrees(), self.in_view())
        self.pictures.append(pic)
        return pic

    def body_positions(self) -> dict[str, tuple[float, float, float]]:
        """Name -> (x, y, angle in degrees) for every moving body, robot first, then carried places."""
        out = {"robot": self.robot_pose}
        for name, b in (*self.carried_bodies.items(), *self.object_bodies.items()):
            out[name] = (b.position.x, b.position.y, math.degrees(b.angle) % 360.0)
        return out

    def facts(self) -> frozenset[tuple[str, ...]]:
        """Facts read off the physics now (nothing is remembered between calls). Each predicate is
        defined here once:
        - holding: the grip binds the object and it is at the hand (Gripper.holding);
        - handempty: nothing is held;
        - on: an object not held has its centre over the place's footprint;
        - on-floor: an object not held is over no place; near: such an object within FLOOR_REACH.
        An object the arm is still carrying to or from the hand counts as where it is, not held: that is
        what a halt leaves (the arm opens), so a correction is planned from the state it will find.
        - at: the robot's centre is in the place's zone;
        - arm-up: the arm is all the way up;
        - turned/hit/tightened/loosened: the workpiece records the job done with that tool;
        - facing (compass worlds): the heading is within FACING_WITHIN of a compass point."""
        facts: set[tuple[str, ...]] = set()
        if self.arm_up:
            facts.add(("arm-up", "robot"))
        held = self.gripper.holding
        if held is None:
            facts.add(("handempty", "robot"))
        else:
            facts.add(("holding", "robot", held))
        rx, ry = self.robot_body.position
        carried = [self.place_now(name) for name in self.carried_bodies]
        for p in (*self._fixed_places, *carried):
            if math.hypot(rx - p.zone.x, ry - p.zone.y) <= p.zone.radius:
                facts.add(("at", "robot", p.name))
        for name in self.object_bodies:
            if name == held:
                continue
            x, y = self.gripper.resting_point(name)
            under = self._place_grid.under(x, y) + [p.name for p in carried if p.contains(x, y)]
            facts |= {("on", name, p) for p in under}
            if not under:  # lying on the floor: picked up from there when it is within a grasp's reach
                facts.add(("on-floor", name))
                if math.hypot(x - rx, y - ry) <= FLOOR_REACH:
                    facts.add(("near", "robot", name))
        facts |= {job for job, done in self.work.items() if done >= 1.0}
        if self.spec.compass:
            facing = self.facing()
            if facing is not None:
                facts.add(("facing", "robot", facing))
        return frozenset(facts)

    def where(self, name: str) -> tuple[float, float] | None:
        """Where object `name` is now, or None when it is not in the world."""
        body = self.object_bodies.get(name)
        return None if body is None else (body.position.x, body.position.y)
