"""Robot primitives with the py_trees lifecycle (initialise / update / terminate), by name."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Literal

import pymunk

from .navigation import doorway_normal, path_length, route
from .physics import DT, EDGE
from .world_file import DOORWAY

if TYPE_CHECKING:
    from .world import World

Status = Literal["running", "succeeded", "failed"]


class Primitive:
    """Base class; the constructor validates args and raises ValueError for bad ones."""

    name = ""
    arity = 0

    def __init__(self, world: World, args: tuple[str, ...]) -> None:
        if len(args) != self.arity:
            raise ValueError(f"{self.name} takes {self.arity} argument(s), got {len(args)}: {args!r}")
        self.args = args
        self.failure: str | None = None  # set to a reason when update returns "failed"

    def initialise(self, world: World) -> None:
        pass

    def update(self, world: World) -> Status:
        raise NotImplementedError

    def terminate(self, world: World, status: str) -> None:
        """Called once with "succeeded", "failed" or "halted" (stopped or pre-empted)."""


def _heading_error(world: World, bearing: float) -> float:
    """Signed angle in (-pi, pi] from the robot's heading to `bearing` (radians)."""
    err = bearing - world.robot_body.angle
    return math.atan2(math.sin(err), math.cos(err))


def _the(name: str) -> str:
    """How a failure names a thing: red_block -> "the red block"."""
    return "the " + name.replace("_", " ")


class _Steer:
    """Drive to a point: rotate in place for big heading errors, slow down on the approach."""

    MAX_SPEED = 1.0  # m/s
    TURN_IN_PLACE = math.radians(30)  # larger heading errors: rotate before driving
    GAIN = 1.5  # speed per metre of remaining distance, so it slows in time to stop

    def __init__(self, brake_radius: float) -> None:
        self.brake_radius = brake_radius  # stop commanding motion this close

    CRUISE_ERROR = math.radians(2)  # on course to within this...
    CRUISE_REST = 0.4  # ...at full speed, the command holds for up to this long (s)
    SLOWING_REST = 5 * DT  # slowing down on course, a command holds this long (10 Hz; the gain is 1.5/s)

    def __call__(self, world: World, target: tuple[float, float], until: float = 0.0,
                 here: tuple[float, float] | None = None) -> float:
        """Command one step towards `target` from `here` (where the robot is, if the caller has read it);
        returns the remaining distance. On course at full speed, the command holds (World.rest) until it is
        time to slow down, or to be within `until` of the target."""
        body = world.robot_body
        x, y = body.position if here is None else here
        dx, dy = target[0] - x, target[1] - y
        dist = math.hypot(dx, dy)
        if dist < self.brake_radius:
            world.brake()
            world.rest(self.SLOWING_REST)  # coming to a stop: the joints brake by themselves
            return dist
        err = _heading_error(world, math.atan2(dy, dx))
        if abs(err) > self.TURN_IN_PLACE:
            world.drive(0.0, err)
            _rest_while_turning(world, abs(err) - self.TURN_IN_PLACE - 0.1)
        else:
            world.drive(min(self.MAX_SPEED, self.GAIN * dist) * math.cos(err), err)
            ahead = dist - max(self.MAX_SPEED / self.GAIN, until) - 0.1  # metres before it must look again
            if abs(err) < self.CRUISE_ERROR and ahead > 0 and body.velocity.length > 0.9 * self.MAX_SPEED:
                world.rest(min(self.CRUISE_REST, ahead / self.MAX_SPEED))
            else:
                world.rest(self.SLOWING_REST)  # slowing down or curving onto course: a new command at 10 Hz will do
        return dist


def _rest_while_turning(world: World, ahead: float) -> None:
    """Turning with `ahead` radians to go before it must look again: the command holds, since the gear turns
    the robot to the commanded angle by itself (at the full rate for a while, or a last small turn)."""
    if ahead > 0 and abs(world.robot_body.angular_velocity) > 0.9 * MAX_TURN_RATE:
        world.rest(min(_Steer.CRUISE_REST, ahead / MAX_TURN_RATE))
    else:
        world.rest(_Steer.SLOWING_REST)


PASS_RADIUS = 0.2  # a waypoint on the way is passed this close, without stopping


def _pass(world: World, steer: _Steer, point: tuple[float, float]) -> bool:
    """Steer one step towards a waypoint on the way; True once it is passed."""
    return steer(world, point, until=PASS_RADIUS) <= PASS_RADIUS


class GoTo(Primitive):
    """goTo(place): drive to the centre of the place's zone, stop, then face the place.
    A place on a running belt is chased where it is now; the robot can only stop on it once
    the belt has stopped, so goTo(plate) also waits for the plate to reach the station.
    When walls stand in the straight line it drives through doorways (navigation.route),
    passing each waypoint without stopping."""

    name = "goTo"
    arity = 1
    MAX_SPEED = _Steer.MAX_SPEED
    BRAKE_RADIUS = 0.05  # the brake distance is tiny from this close
    ARRIVED = 0.1  # success: within this of the zone centre...
    STOPPED = 0.05  # ...and slower than this (m/s)
    FACED = math.radians(1)  # ...and facing the place's centre to within this
    FACE_MIN = 0.15  # a place centred on its zone (a map spot) has no direction to face
    STALL_TIME = 1.5  # s of driving forward with under STALL_DIST of headway: something is in the way
    STALL_DIST = 0.02

    def __init__(self, world: World, args: tuple[str, ...]) -> None:
        super().__init__(world, args)
        if args[0] not in world.places:
            known = ", ".join(world.places) or "none"
            raise ValueError(f"goTo: unknown place {args[0]!r} (known: {known})")
        self.steer = _Steer(self.BRAKE_RADIUS)
        self.deadline = 0.0
        self.arrived = False
        self.via: list[tuple[float, float]] = []  # waypoints still to pass before the zone
        self.stall = (0.0, (0.0, 0.0))  # (time, position) when it last made headway
        self.carried = world.places[args[0]].carried  # a place on the belt is chased where it is now

    def _aims(self, world: World) -> tuple[tuple[float, float], tuple[float, float]]:
        """The zone centre to stop at and the place centre to face, as they are now."""
        place = world.place_now(self.args[0]) if self.carried else world.places[self.args[0]]
        return (place.zone.x, place.zone.y), (place.x, place.y)

    def initialise(self, world: World) -> None:
        x, y, _ = world.robot_pose
        (tx, ty), _ = self._aims(world)
        dist = math.hypot(tx - x, ty - y)
        if (world.spec.walls or world.blocks) and not world.places[self.args[0]].carried:
            self.via = route(world, (x, y), (tx, ty))[:-1]
            dist = path_length((x, y), [*self.via, (tx, ty)])
        self.deadline = world.time + dist / self.MAX_SPEED * 3 + 10 + 3 * len(self.via)  # generous: turning, bumps
        self.stall = (world.time, (x, y))

    def stuck(self, world: World, here: tuple[float, float]) -> bool:
        """True when it has been driving into something: commanded forward for STALL_TIME with no headway."""
        if world.commanded_speed < 0.1 or math.dist(here, self.stall[1]) >= self.STALL_DIST:
            self.stall = (world.time, here)
            return False
        return world.time - self.stall[0] >= self.STALL_TIME

    def update(self, world: World) -> Status:
        body = world.robot_body
        target, centre = self._aims(world)
        x, y = body.position
        dist = math.hypot(target[0] - x, target[1] - y)
        if not self.arrived and self.stuck(world, (x, y)):
            self.failure = f"{world.blocker() or 'something'} is in the way ({dist:.2f} m from {_the(self.args[0])})"
            return "failed"
        # once arrived, only the final turn is left (it is in place, so it cannot un-arrive)
        self.arrived = self.arrived or (dist <= self.ARRIVED and body.velocity.length < self.STOPPED)  # speed read only when near
        err = 0.0
        if self.arrived:
            # face the desk, so a following driveUntilObstacle or grasp heads at it
            dx, dy = centre[0] - x, centre[1] - y
            if math.hypot(dx, dy) < self.FACE_MIN:
                return "succeeded"
            err = _heading_error(world, math.atan2(dy, dx))
            if abs(err) <= self.FACED and abs(body.angular_velocity) < 0.1:
                return "succeeded"
        if world.time >= self.deadline:
            self.failure = f"did not reach {self.args[0]} in time ({dist:.2f} m away)"
            return "failed"
        if self.arrived:
            world.drive(0.0, err)  # turn in place
            _rest_while_turning(world, abs(err) - 0.3)
        elif self.via:
            if _pass(world, self.steer, self.via[0]):
                self.via.pop(0)
        else:
            self.steer(world, target, here=(x, y))
        return "running"

    def terminate(self, world: World, status: str) -> None:
        world.brake()  # never leave the control body moving after we stop steering


class Move(Primitive):
    """move(direction, distance): face up/down/left/right and drive `distance` map units
    from where the robot was when it started (metres when the world has no grid)."""

    name = "move"
    arity = 2
    DIRECTIONS = {"up": (0.0, 1.0), "down": (0.0, -1.0), "left": (-1.0, 0.0), "right": (1.0, 0.0)}
    ARRIVED = 0.05  # success: within this of the target point...
    STOPPED = 0.05  # ...and slower than this (m/s)

    def __init__(self, world: World, args: tuple[str, ...]) -> None:
        super().__init__(world, args)
        direction, distance = args
        if direction not in self.DIRECTIONS:
            raise ValueError(f"move: unknown direction {direction!r} (known: {', '.join(self.DIRECTIONS)})")
        try:
            units = float(distance)
        except ValueError:
            raise ValueError(f"move: distance must be a number of grid units, not {distance!r}") from None
        if not 0 < units < math.inf:
            raise ValueError(f"move: distance must be positive, not {distance!r}")
        self.metres = units * (world.spec.grid or 1.0)
        self.unit = self.DIRECTIONS[direction]
        self.steer = _Steer(brake_radius=0.02)
        self.target = (0.0, 0.0)
        self.deadline = 0.0
        self.turning = True

    def initialise(self, world: World) -> None:
        x, y, _ = world.robot_pose
        self.target = (x + self.unit[0] * self.metres, y + self.unit[1] * self.metres)
        if not world.within_bounds(*self.target):
            self.failure = "that would take me off the map"  # refused, not attempted
        self.deadline = world.time + self.metres / _Steer.MAX_SPEED * 3 + 10
        # face the direction first, so a robot facing the other way turns round rather than
        # steering on a curve; _Steer alone would do it too, but only from far enough away
        self.turning = True

    def update(self, world: World) -> Status:
        if self.failure is not None:
            return "failed"
        body = world.robot_body
        dist = math.hypot(self.target[0] - body.position.x, self.target[1] - body.position.y)
        if dist <= self.ARRIVED and body.velocity.length < self.STOPPED:
            return "succeeded"
        if world.time >= self.deadline:
            self.failure = f"did not get {self.args[1]} {self.args[0]} in time ({dist:.2f} m short)"
            return "failed"
        if self.turning:
            err = _heading_error(world, math.atan2(self.unit[1], self.unit[0]))
            if abs(err) > math.radians(3) or abs(body.angular_velocity) > 0.1:
                world.drive(0.0, err)
                return "running"
            self.turning = False
        self.steer(world, self.target)
        return "running"

    def terminate(self, world: World, status: str) -> None:
        world.brake()


class DriveUntilObstacle(Primitive):
    """driveUntilObstacle(): creep forward until a desk or wall is just ahead, then stop."""

    name = "driveUntilObstacle"
    arity = 0
    SPEED = 0.3  # m/s: slow, so it stops within a couple of centimetres
    CLEARANCE = 0.15  # stop when an obstacle is this close ahead of the robot's front
    TIMEOUT = 5.0  # s

    def __init__(self, world: World, args: tuple[str, ...]) -> None:
        super().__init__(world, args)
        self.deadline = 0.0
        self.stopping = False

    def initialise(self, world: World) -> None:
        self.deadline = world.time + self.TIMEOUT
        self.stopping = False

    def update(self, world: World) -> Status:
        if self.stopping:
            if world.robot_body.velocity.length < 0.02:
                return "succeeded"
            world.brake()
            return "running"
        if world.obstacle_ahead(self.CLEARANCE):
            self.stopping = True
            world.brake()
            return "running"
        if world.time >= self.deadline:
            self.failure = f"met no obstacle within {self.TIMEOUT:.0f} s"
            return "failed"
        world.drive(self.SPEED, 0.0)
        return "running"

    def terminate(self, world: World, status: str) -> None:
        world.brake()


class _Timed(Primitive):
    """A primitive that stands still for DURATION simulated seconds, then does its thing."""

    DURATION = 1.0

    def initialise(self, world: World) -> None:
        world.brake()
        self.done_at = world.time + self.DURATION

    def check(self, world: World) -> str | None:
        """Why it cannot be done now, or None; checked at the start and again at the end."""
        return None

    def finish(self, world: World) -> None:
        raise NotImplementedError

    def update(self, world: World) -> Status:
        self.failure = self.check(world)
        if self.failure is not None:
            return "failed"
        if world.time + 1e-9 < self.done_at:
            world.brake()
            return "running"
        self.finish(world)
        return "succeeded"


class RaiseArm(Primitive):
    """raiseArm(): lift the arm (about a second); the arm's height is moved, so a halt leaves it part way."""

    name = "raiseArm"
    UP = True
    RATE = 1.0  # the arm's full travel per second

    def initialise(self, world: World) -> None:
        self.last = world.time  # the arm moves by the time since it was last commanded

    def update(self, world: World) -> Status:
        world.brake()
        goal = 1.0 if self.UP else 0.0
        if abs(world.arm_height - goal) <= 1e-9:
            world.arm_height = goal
            return "succeeded"
        step, self.last = self.RATE * (world.time - self.last + DT), world.time + DT
        world.arm_height = min(goal, world.arm_height + step) if self.UP else max(goal, world.arm_height - step)
        return "running"


class LowerArm(RaiseArm):
    """lowerArm(): lower the arm (about a second)."""

    name = "lowerArm"
    UP = False


def _object_arg(world: World, prim: str, name: str) -> None:
    if name not in world.object_sizes:
        known = ", ".join(world.object_sizes) or "none"
        raise ValueError(f"{prim}: unknown object {name!r} (known: {known})")


def _gone(world: World, name: str) -> str | None:
    return None if world.present(name) else f"{_the(name)} is not there any more"


class _Approach:
    """Creep towards a point until it is within `reach` of the robot's centre, stopping short of desks and
    walls: reach is geometry, so wherever a correction left the robot, the arm still gets there."""

    SPEED = 0.3  # m/s: slow, so it stops within a couple of centimetres of a desk
    CLEARANCE = 0.05
    STOPPED = 0.05
    TIMEOUT = 15.0

    def __init__(self, reach: float) -> None:
        self.reach = reach
        self.deadline: float | None = None

    def __call__(self, world: World, point: tuple[float, float]) -> Literal["there", "running", "blocked"]:
        body = world.robot_body
        dx, dy = point[0] - body.position.x, point[1] - body.position.y
        gap = math.hypot(dx, dy)
        if self.deadline is None:
            self.deadline = world.time + self.TIMEOUT
        if gap <= self.reach:
            world.brake()
            return "there" if body.velocity.length < self.STOPPED else "running"
        err = _heading_error(world, math.atan2(dy, dx))
        overhead = world.spec.robot.overhead  # above the work area: nothing is in its way
        if world.time >= self.deadline or (not overhead and abs(err) < math.radians(10)
                                           and world.obstacle_ahead(self.CLEARANCE)):
            world.brake()
            return "blocked"
        if abs(err) > math.radians(10):
            world.drive(0.0, err)
        else:
            world.drive(min(self.SPEED, 1.5 * (gap - self.reach) + 0.05), err)
        return "running"


class _ArmMove(Primitive):
    """Approach until the thing is in reach, then move the arm for DURATION, then settle; subclasses say
    what the arm does and what must hold throughout."""

    DURATION = 1.0
    CARRY = 0.8  # of DURATION the arm moves; the rest it waits for the object to sit where it put it
    REACH = 1.0  # m, from the robot's centre
    CREEP = 1.0  # m: it approaches a target at most this much further than REACH; further is for goTo

    def __init__(self, world: World, args: tuple[str, ...]) -> None:
        super().__init__(world, args)
        self.approach = _Approach(self.REACH - 0.1)
        self.started: float | None = None  # when the arm began to move

    def check(self, world: World) -> str | None:
        """Why it cannot be done now, or None; asked every step."""
        return None

    @property
    def target_name(self) -> str:
        """What the arm reaches for, as a failure names it."""
        return self.args[0]

    def aim(self, world: World) -> tuple[float, float]:
        raise NotImplementedError

    def begin(self, world: World) -> None:
        """The arm starts (the target is in reach)."""

    def move(self, world: World, fraction: float) -> None:
        """The arm is `fraction` of the way (0..1)."""

    def end(self, world: World) -> str | None:
        """The arm has finished: why it did not work, or None."""
        return None

    def update(self, world: World) -> Status:
        self.failure = self.check(world)
        if self.failure is not None:
            return "failed"
        if self.started is None:
            target = self.aim(world)
            if self.approach.deadline is None and math.dist(target, world.robot_body.position) > self.REACH + self.CREEP:
                gap = math.dist(target, world.robot_body.position)
                self.failure = f"{_the(self.target_name)} is out of reach ({gap:.2f} m away)"
                return "failed"
            where = self.approach(world, target)
            if where == "running":
                return "running"
            gap = math.dist(target, world.robot_body.position)
            if where == "blocked" and gap > self.REACH:
                self.failure = f"{_the(self.target_name)} is out of reach ({gap:.2f} m away)"
                return "failed"
            self.started = world.time
            self.begin(world)
        world.brake()
        t = (world.time - self.started) / self.DURATION
        if t + 1e-9 < 1.0:
            self.move(world, min(1.0, t / self.CARRY))
            return "running"
        self.move(world, 1.0)
        self.failure = self.end(world)
        return "failed" if self.failure is not None else "succeeded"


class GraspObject(_ArmMove):
    """graspObject(obj): approach until the object is in reach, close the grip on it where it lies and carry
    it to the hand; from then on it moves with the robot. It is held only once it is at the hand."""

    name = "graspObject"
    arity = 1

    def __init__(self, world: World, args: tuple[str, ...]) -> None:
        super().__init__(world, args)
        _object_arg(world, self.name, args[0])
        self.start_local = (0.0, 0.0)

    def check(self, world: World) -> str | None:
        obj = self.args[0]
        gone = _gone(world, obj)
        if gone is not None:
            return gone
        bound = world.gripper.bound
        if self.started is None and bound is not None:
            return f"already holding {_the(bound)}"
        if self.started is not None and bound != obj:
            return f"{_the(obj)} slipped out of my hand"
        return None

    def aim(self, world: World) -> tuple[float, float]:
        p = world.object_bodies[self.args[0]].position
        return (p.x, p.y)

    def begin(self, world: World) -> None:
        world.gripper.take(self.args[0])
        self.start_local = tuple(world.gripper.anchor)  # type: ignore[assignment]

    def move(self, world: World, fraction: float) -> None:
        a, b = self.start_local, world.gripper.hand_local(self.args[0])
        world.gripper.carry(pymunk.Vec2d(a[0] + (b[0] - a[0]) * fraction, a[1] + (b[1] - a[1]) * fraction))

    def end(self, world: World) -> str | None:
        if world.held != self.args[0]:
            return f"could not lift {_the(self.args[0])}"
        world.gripper.rest = None  # in the hand: from now on it is where it is
        return None

    def terminate(self, world: World, status: str) -> None:
        world.brake()
        if status != "succeeded" and world.gripper.bound == self.args[0]:
            world.gripper.stop()  # stopped half way: the arm puts it back where it lay


class PlaceObject(_ArmMove):
    """placeObject(obj, place): approach until a free spot on the place is in reach, carry the held object
    there, let go and let it settle. It fails on a place the belt is still moving (rather than waiting for
    it: goTo waits), and when the object did not come to rest on the place."""

    name = "placeObject"
    arity = 2

    def __init__(self, world: World, args: tuple[str, ...]) -> None:
        super().__init__(world, args)
        _object_arg(world, self.name, args[0])
        if args[1] not in world.places:
            known = ", ".join(world.places) or "none"
            raise ValueError(f"placeObject: unknown place {args[1]!r} (known: {known})")
        self.spot: tuple[float, float] | None = None
        self.hand = (0.0, 0.0)

    def check(self, world: World) -> str | None:
        obj, place = self.args
        gone = _gone(world, obj)
        if gone is not None:
            return gone
        if self.started is None and world.held != obj:
            return f"not holding {_the(obj)}"
        if self.started is not None and world.gripper.bound != obj:
            return f"{_the(obj)} slipped out of my hand"
        if self.started is None and world.place_moving(place):
            return f"{_the(place)} is still moving"
        if self.spot is None:
            self.spot = world.free_spot(world.place_now(place), obj)
            if self.spot is None:
                return f"no room for {_the(obj)} on {_the(place)}"
        return None

    @property
    def target_name(self) -> str:
        return self.args[1]

    def aim(self, world: World) -> tuple[float, float]:
        assert self.spot is not None
        return self.spot

    def begin(self, world: World) -> None:
        self.hand = tuple(world.gripper.anchor)  # type: ignore[assignment]
        world.gripper.rest = self.spot  # from now on it is being set down there

    def move(self, world: World, fraction: float) -> None:
        assert self.spot is not None
        b = world.robot_body.world_to_local(self.spot)
        a = self.hand
        world.gripper.carry(pymunk.Vec2d(a[0] + (b[0] - a[0]) * fraction, a[1] + (b[1] - a[1]) * fraction))

    def end(self, world: World) -> str | None:
        obj, place = self.args
        world.gripper.let_go()
        if ("on", obj, place) not in world.facts():
            return f"{_the(obj)} did not come to rest on {_the(place)}"
        return None

    def terminate(self, world: World, status: str) -> None:
        world.brake()
        if status != "succeeded" and self.started is not None and world.gripper.bound == self.args[0]:
            world.gripper.stop()  # stopped half way: the arm goes on to set it down on the spot


class _UseTool(_ArmMove):
    """turnWith(workpiece, tool) and its kin: work on a thing within reach with the tool in hand. The job
    is done bit by bit over DURATION, and the workpiece records how much of it (World.work): a tool that
    slips stops the job where it got to."""

    arity = 2
    DURATION = 1.5
    CARRY = 1.0
    REACH = 1.5  # the tool lengthens the arm
    PAST = ""  # the fact it leaves: ("turned", "bolt", "socket")

    def __init__(self, world: World, args: tuple[str, ...]) -> None:
        super().__init__(world, args)
        for name in args:
            _object_arg(world, self.name, name)

    def check(self, world: World) -> str | None:
        workpiece, tool = self.args
        gone = _gone(world, workpiece) or _gone(world, tool)
        if gone is not None:
            return gone
        if world.held != tool:
            return f"not holding {_the(tool)}"
        if self.started is not None:
            gap = math.dist(self.aim(world), world.robot_body.position)
            if gap > self.REACH:
                return f"{_the(workpiece)} is out of reach ({gap:.2f} m away)"
        return None

    def aim(self, world: World) -> tuple[float, float]:
        p = world.object_bodies[self.args[0]].position
        return (p.x, p.y)

    def move(self, world: World, fraction: float) -> None:
        job = (self.PAST, *self.args)
        world.work[job] = max(world.work.get(job, 0.0), fraction)  # ("turned", "bolt", "socket"): which tool matters


def _tool_use(name: str, past: str) -> type[_UseTool]:
    return type(name[0].upper() + name[1:], (_UseTool,), {"name": name, "PAST": past, "__doc__": _UseTool.__doc__})



def _number(prim: str, what: str, text: str) -> float:
    """A primitive's numeric argument (they arrive as strings): finite, or ValueError."""
    try:
        value = float(text)
    except ValueError:
        raise ValueError(f"{prim}: {what} must be a number, not {text!r}") from None
    if not math.isfinite(value):
        raise ValueError(f"{prim}: {what} must be a finite number, not {text!r}")
    return value


class Drive(Primitive):
    """drive(metres): drive a signed distance along the heading it had when it began (negative:
    backwards), measured off the body as progress along that heading; it holds that heading.
    Range sensing stops it STOP_GAP short of a wall or solid place in the way: it then fails,
    saying what is in the way and how far it got."""

    name = "drive"
    arity = 1
    MAX_SPEED = 1.0  # m/s
    GAIN = 2.0  # speed per metre still to go; 2 m/s^2 at top speed, within what the joints can brake
    ARRIVED = 0.01  # success: within this of the distance (the promise is 2 cm)...
    STOPPED = 0.02  # ...and slower than this (m/s)
    BRAKE_AT = 0.004  # stop commanding motion this close
    STOP_GAP = 0.05  # stop this far short of an obstacle
    STALL_TIME = 1.0  # s of commanded motion with under STALL_DIST of progress: something is in the way
    STALL_DIST = 0.01

    def __init__(self, world: World, args: tuple[str, ...]) -> None:
        super().__init__(world, args)
        self.metres = _number(self.name, "the distance in metres", args[0])
        self.origin = (0.0, 0.0)
        self.unit = (1.0, 0.0)
        self.angle = 0.0
        self.deadline = 0.0
        self.stall = (0.0, 0.0)  # (time, progress) when progress was last made

    def initialise(self, world: World) -> None:
        body = world.robot_body
        self.origin = (body.position.x, body.position.y)
        self.angle = body.angle
        self.unit = (math.cos(body.angle), math.sin(body.angle))
        self.deadline = world.time + abs(self.metres) / self.MAX_SPEED * 3 + 5
        self.stall = (world.time, 0.0)
        sense = 1.0 if self.metres >= 0 else -1.0
        _, what = world.clearance((self.unit[0] * sense, self.unit[1] * sense), abs(self.metres) + self.STOP_GAP)
        if what == EDGE:  # the edge of the map is the first thing in the way: refused, not attempted
            self.failure = "that would take me off the map"

    def update(self, world: World) -> Status:
        if self.failure is not None:
            return "failed"
        return self.drive_on(world)

    def progress(self, world: World) -> float:
        """Signed metres moved along the starting heading so far."""
        p = world.robot_body.position
        return (p.x - self.origin[0]) * self.unit[0] + (p.y - self.origin[1]) * self.unit[1]

    def drive_on(self, world: World) -> Status:
        body = world.robot_body
        got = self.progress(world)
        rem = self.metres - got
        speed = body.velocity.length
        if abs(rem) <= self.ARRIVED and speed < self.STOPPED:
            return "succeeded"
        sense = 1.0 if rem > 0 else -1.0
        free, what = world.clearance((self.unit[0] * sense, self.unit[1] * sense), abs(rem) + self.STOP_GAP + 0.5)
        allowed = min(abs(rem), max(0.0, free - self.STOP_GAP))
        if what is not None and allowed < abs(rem) - self.ARRIVED and allowed < self.ARRIVED and speed < self.STOPPED:
            self.failure = f"{what} is in the way after {abs(got):.2f} m"
            return "failed"
        if abs(got - self.stall[1]) >= self.STALL_DIST:
            self.stall = (world.time, got)
        elif allowed > self.ARRIVED and world.time - self.stall[0] >= self.STALL_TIME:
            self.failure = f"{what or 'something'} is in the way after {abs(got):.2f} m"
            return "failed"
        if world.time >= self.deadline:
            self.failure = f"did not drive {self.metres:g} m in time ({abs(rem):.2f} m short)"
            return "failed"
        err = self.angle - body.angle  # hold the heading it began with
        if allowed <= self.BRAKE_AT:
            world.drive(0.0, err)
        else:
            world.drive(sense * min(self.MAX_SPEED, self.GAIN * allowed), err)
            ahead = allowed - self.MAX_SPEED / self.GAIN - 0.1  # metres of cruise before it must look again
            if ahead > 0 and abs(err) < _Steer.CRUISE_ERROR and speed > 0.9 * self.MAX_SPEED:
                world.rest(min(_Steer.CRUISE_REST, ahead / self.MAX_SPEED))
        return "running"

    def terminate(self, world: World, status: str) -> None:
        world.brake()


class Turn(Primitive):
    """turn(degrees): turn in place by a signed angle, positive = counter-clockwise (left), from the
    heading it had when it began, measured off the body and unwrapped (360 is a full turn)."""

    name = "turn"
    arity = 1
    DONE = math.radians(0.5)  # success: within this of the angle (the promise is 1 degree)...
    STILL = 0.05  # ...and turning slower than this (rad/s)

    def __init__(self, world: World, args: tuple[str, ...]) -> None:
        super().__init__(world, args)
        self.radians = math.radians(_number(self.name, "the angle in degrees", args[0]))
        self.target = 0.0
        self.deadline = 0.0

    def delta(self, world: World) -> float:
        """How far to turn from the heading now (radians, counter-clockwise)."""
        return self.radians

    def initialise(self, world: World) -> None:
        body = world.robot_body
        self.target = body.angle + self.delta(world)  # pymunk's angle is unwrapped already
        self.deadline = world.time + abs(self.target - body.angle) / MAX_TURN_RATE * 3 + 5

    def update(self, world: World) -> Status:
        body = world.robot_body
        err = self.target - body.angle
        if abs(err) <= self.DONE and abs(body.angular_velocity) < self.STILL:
            return "succeeded"
        if world.time >= self.deadline:
            self.failure = f"did not turn {self.args[0]} degrees in time ({math.degrees(abs(err)):.1f} degrees short)"
            return "failed"
        world.drive(0.0, err)
        _rest_while_turning(world, abs(err) - 0.3)
        return "running"

    def terminate(self, world: World, status: str) -> None:
        world.brake()


MAX_TURN_RATE = 2.0  # rad/s: the world's MAX_TURN, for deadlines

BEARINGS = {"north": 0.0, "northeast": 45.0, "east": 90.0, "southeast": 135.0, "south": 180.0,
            "southwest": 225.0, "west": 270.0, "northwest": 315.0}


class Face(Turn):
    """face(bearing): turn the shortest way to an absolute compass bearing in degrees, 0 = north (+y),
    90 = east (+x), 180 = south, 270 = west (any number; taken modulo 360). A compass word
    ("northwest", as World.facts spells it) is accepted too."""

    name = "face"

    def __init__(self, world: World, args: tuple[str, ...]) -> None:
        word = args[0].strip().lower().replace(" ", "").replace("-", "") if len(args) == 1 else ""
        bearing = str(BEARINGS[word]) if word in BEARINGS else None
        super().__init__(world, args if bearing is None else (bearing,))
        self.args = args
        self.bearing = math.degrees(self.radians) % 360.0

    def delta(self, world: World) -> float:
        return _heading_error(world, math.radians(90.0 - self.bearing))


class GoThrough(Primitive):
    """goThrough(doorway): drive to the doorway (through others on the way if need be), line up square
    to its wall, and on through it to a point PAST metres beyond the gap, on the side away from
    where the robot began; it stops there facing on through."""

    name = "goThrough"
    arity = 1
    PAST = 1.0
    LINE_UP = 0.8  # the point square to the wall this far before the gap
    ARRIVED = 0.1
    STOPPED = 0.05

    def __init__(self, world: World, args: tuple[str, ...]) -> None:
        super().__init__(world, args)
        place = world.places.get(args[0])
        if place is None or place.kind != DOORWAY:
            doors = ", ".join(p.name for p in world.spec.places if p.kind == DOORWAY) or "none"
            raise ValueError(f"goThrough: {args[0]!r} is not a doorway (doorways: {doors})")
        self.steer = _Steer(brake_radius=0.05)
        self.via: list[tuple[float, float]] = []
        self.target = (0.0, 0.0)
        self.deadline = 0.0

    def initialise(self, world: World) -> None:
        door = world.places[self.args[0]]
        nx, ny = doorway_normal(world, door)
        cx, cy = door.zone.x, door.zone.y
        body = world.robot_body
        x, y = body.position
        along, across = (x - cx) * nx + (y - cy) * ny, abs((x - cx) * ny - (y - cy) * nx)
        if abs(along) < 1e-6:  # in the gap itself: on the way it is facing
            along = -(body.rotation_vector.x * nx + body.rotation_vector.y * ny)
        side = 1.0 if along > 0 else -1.0  # the side it starts on, along the normal
        self.target = (cx - side * nx * self.PAST, cy - side * ny * self.PAST)
        if abs(along) < self.LINE_UP and across < door.zone.radius:
            self.via = []  # already lined up in the gap
        else:
            near = (cx + side * nx * self.LINE_UP, cy + side * ny * self.LINE_UP)
            self.via = [*route(world, (x, y), near), (cx, cy)]
        dist = path_length((x, y), [*self.via, self.target])
        self.deadline = world.time + dist / _Steer.MAX_SPEED * 3 + 10 + 3 * len(self.via)

    def update(self, world: World) -> Status:
        body = world.robot_body
        dist = math.hypot(self.target[0] - body.position.x, self.target[1] - body.position.y)
        if not self.via and dist <= self.ARRIVED and body.velocity.length < self.STOPPED:
            return "succeeded"
        if world.time >= self.deadline:
            self.failure = f"did not get through {_the(self.args[0])} in time ({dist:.2f} m short)"
            return "failed"
        if self.via:
            if _pass(world, self.steer, self.via[0]):
                self.via.pop(0)
        else:
            self.steer(world, self.target)
        return "running"

    def terminate(self, world: World, status: str) -> None:
        world.brake()


class TakePicture(_Timed):
    """takePicture(): stand still for a short shutter time, then record what is in view
    (World.in_view: places and objects within 60 degrees and 10 m, not behind a wall) in World.pictures."""

    name = "takePicture"
    DURATION = 0.25

    def finish(self, world: World) -> None:
        world.take_picture()


TOOL_USES = {"turnWith": "turned", "hitWith": "hit", "tightenWith": "tightened", "loosenWith": "loosened"}

_ALL: tuple[type[Primitive], ...] = (GoTo, Move, DriveUntilObstacle, RaiseArm, LowerArm, GraspObject, PlaceObject,
                                     Drive, Turn, Face, GoThrough, TakePicture,
                                     *(_tool_use(n, p) for n, p in TOOL_USES.items()))
PRIMITIVES: dict[str, type[Primitive]] = {
    cls.name: cls
    for cls in _ALL
}
