"""Driving by measure: move on the grid, drive and turn by amounts, face a bearing, creep to an obstacle."""

from __future__ import annotations

import math

from ..catalog import BEARINGS as COMPASS_BEARINGS, DIRECTIONS as GRID_DIRECTIONS
from ..physics import EDGE, ROBOT_RADIUS
from ..rooms import Rooms
from .base import Primitive, Status, number
from .steering import MAX_TURN_RATE, Steer, heading_error, rest_while_turning


class Move(Primitive):
    """move(direction, distance): face up/down/left/right and drive `distance` map units
    from where the robot was when it started (metres when the world has no grid)."""

    name = "move"
    arity = 2
    DIRECTIONS = {word: (float(dx), float(dy)) for word, (dx, dy) in GRID_DIRECTIONS.items()}
    ARRIVED = 0.05  # success: within this of the target point...
    STOPPED = 0.05  # ...and slower than this (m/s)

    def __init__(self, world: Rooms, args: tuple[str, ...]) -> None:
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
        self.steer = Steer(brake_radius=0.02)
        self.target = (0.0, 0.0)
        self.deadline = 0.0
        self.turning = True

    def initialise(self, world: Rooms) -> None:
        x, y, _ = world.body.pose
        self.target = (x + self.unit[0] * self.metres, y + self.unit[1] * self.metres)
        if not world.scene.within_bounds(*self.target, ROBOT_RADIUS):
            self.failure = "that would take me off the map"  # refused, not attempted
        self.deadline = world.clock.time + self.metres / Steer.MAX_SPEED * 3 + 10
        # face the direction first, so a robot facing the other way turns round rather than
        # steering on a curve; Steer alone would do it too, but only from far enough away
        self.turning = True

    def update(self, world: Rooms) -> Status:
        if self.failure is not None:
            return "failed"
        body = world.body
        dist = math.hypot(self.target[0] - body.position.x, self.target[1] - body.position.y)
        if dist <= self.ARRIVED and body.velocity.length < self.STOPPED:
            return "succeeded"
        if world.clock.time >= self.deadline:
            self.failure = f"did not get {self.args[1]} {self.args[0]} in time ({dist:.2f} m short)"
            return "failed"
        if self.turning:
            err = heading_error(world, math.atan2(self.unit[1], self.unit[0]))
            if abs(err) > math.radians(3) or abs(body.angular_velocity) > 0.1:
                world.body.drive(0.0, err)
                return "running"
            self.turning = False
        self.steer(world, self.target)
        return "running"

    def terminate(self, world: Rooms, status: str) -> None:
        world.body.brake()


class DriveUntilObstacle(Primitive):
    """driveUntilObstacle(): creep forward until a desk or wall is just ahead, then stop."""

    name = "driveUntilObstacle"
    arity = 0
    SPEED = 0.3  # m/s: slow, so it stops within a couple of centimetres
    CLEARANCE = 0.15  # stop when an obstacle is this close ahead of the robot's front
    TIMEOUT = 5.0  # s

    def __init__(self, world: Rooms, args: tuple[str, ...]) -> None:
        super().__init__(world, args)
        self.deadline = 0.0
        self.stopping = False

    def initialise(self, world: Rooms) -> None:
        self.deadline = world.clock.time + self.TIMEOUT
        self.stopping = False

    def update(self, world: Rooms) -> Status:
        if self.stopping:
            if world.body.velocity.length < 0.02:
                return "succeeded"
            world.body.brake()
            return "running"
        if world.body.obstacle_ahead(self.CLEARANCE):
            self.stopping = True
            world.body.brake()
            return "running"
        if world.clock.time >= self.deadline:
            self.failure = f"met no obstacle within {self.TIMEOUT:.0f} s"
            return "failed"
        world.body.drive(self.SPEED, 0.0)
        return "running"

    def terminate(self, world: Rooms, status: str) -> None:
        world.body.brake()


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

    def __init__(self, world: Rooms, args: tuple[str, ...]) -> None:
        super().__init__(world, args)
        self.metres = number(self.name, "the distance in metres", args[0])
        self.origin = (0.0, 0.0)
        self.unit = (1.0, 0.0)
        self.angle = 0.0
        self.deadline = 0.0
        self.stall = (0.0, 0.0)  # (time, progress) when progress was last made

    def initialise(self, world: Rooms) -> None:
        body = world.body
        self.origin = (body.position.x, body.position.y)
        self.angle = body.angle
        self.unit = (math.cos(body.angle), math.sin(body.angle))
        self.deadline = world.clock.time + abs(self.metres) / self.MAX_SPEED * 3 + 5
        self.stall = (world.clock.time, 0.0)
        sense = 1.0 if self.metres >= 0 else -1.0
        _, what = world.body.clearance((self.unit[0] * sense, self.unit[1] * sense), abs(self.metres) + self.STOP_GAP)
        if what == EDGE:  # the edge of the map is the first thing in the way: refused, not attempted
            self.failure = "that would take me off the map"

    def update(self, world: Rooms) -> Status:
        if self.failure is not None:
            return "failed"
        return self.drive_on(world)

    def progress(self, world: Rooms) -> float:
        """Signed metres moved along the starting heading so far."""
        p = world.body.position
        return (p.x - self.origin[0]) * self.unit[0] + (p.y - self.origin[1]) * self.unit[1]

    def drive_on(self, world: Rooms) -> Status:
        body = world.body
        got = self.progress(world)
        rem = self.metres - got
        speed = body.velocity.length
        if abs(rem) <= self.ARRIVED and speed < self.STOPPED:
            return "succeeded"
        sense = 1.0 if rem > 0 else -1.0
        free, what = world.body.clearance((self.unit[0] * sense, self.unit[1] * sense), abs(rem) + self.STOP_GAP + 0.5)
        allowed = min(abs(rem), max(0.0, free - self.STOP_GAP))
        if what is not None and allowed < abs(rem) - self.ARRIVED and allowed < self.ARRIVED and speed < self.STOPPED:
            self.failure = f"{what} is in the way after {abs(got):.2f} m"
            return "failed"
        if abs(got - self.stall[1]) >= self.STALL_DIST:
            self.stall = (world.clock.time, got)
        elif allowed > self.ARRIVED and world.clock.time - self.stall[0] >= self.STALL_TIME:
            self.failure = f"{what or 'something'} is in the way after {abs(got):.2f} m"
            return "failed"
        if world.clock.time >= self.deadline:
            self.failure = f"did not drive {self.metres:g} m in time ({abs(rem):.2f} m short)"
            return "failed"
        err = self.angle - body.angle  # hold the heading it began with
        if allowed <= self.BRAKE_AT:
            world.body.drive(0.0, err)
        else:
            world.body.drive(sense * min(self.MAX_SPEED, self.GAIN * allowed), err)
            ahead = allowed - self.MAX_SPEED / self.GAIN - 0.1  # metres of cruise before it must look again
            if ahead > 0 and abs(err) < Steer.CRUISE_ERROR and speed > 0.9 * self.MAX_SPEED:
                world.clock.rest(min(Steer.CRUISE_REST, ahead / self.MAX_SPEED))
        return "running"

    def terminate(self, world: Rooms, status: str) -> None:
        world.body.brake()


class Turn(Primitive):
    """turn(degrees): turn in place by a signed angle, positive = counter-clockwise (left), from the
    heading it had when it began, measured off the body and unwrapped (360 is a full turn)."""

    name = "turn"
    arity = 1
    DONE = math.radians(0.5)  # success: within this of the angle (the promise is 1 degree)...
    STILL = 0.05  # ...and turning slower than this (rad/s)

    def __init__(self, world: Rooms, args: tuple[str, ...]) -> None:
        super().__init__(world, args)
        self.radians = math.radians(number(self.name, "the angle in degrees", args[0]))
        self.target = 0.0
        self.deadline = 0.0

    def delta(self, world: Rooms) -> float:
        """How far to turn from the heading now (radians, counter-clockwise)."""
        return self.radians

    def initialise(self, world: Rooms) -> None:
        body = world.body
        self.target = body.angle + self.delta(world)  # pymunk's angle is unwrapped already
        self.deadline = world.clock.time + abs(self.target - body.angle) / MAX_TURN_RATE * 3 + 5

    def update(self, world: Rooms) -> Status:
        body = world.body
        err = self.target - body.angle
        if abs(err) <= self.DONE and abs(body.angular_velocity) < self.STILL:
            return "succeeded"
        if world.clock.time >= self.deadline:
            self.failure = f"did not turn {self.args[0]} degrees in time ({math.degrees(abs(err)):.1f} degrees short)"
            return "failed"
        world.body.drive(0.0, err)
        rest_while_turning(world, abs(err) - 0.3)
        return "running"

    def terminate(self, world: Rooms, status: str) -> None:
        world.body.brake()


BEARINGS = {word: float(bearing) for word, bearing in COMPASS_BEARINGS.items()}


class Face(Turn):
    """face(bearing): turn the shortest way to an absolute compass bearing in degrees, 0 = north (+y),
    90 = east (+x), 180 = south, 270 = west (any number; taken modulo 360). A compass word
    ("northwest", as Observation.facts spells it) is accepted too."""

    name = "face"

    def __init__(self, world: Rooms, args: tuple[str, ...]) -> None:
        word = args[0].strip().lower().replace(" ", "").replace("-", "") if len(args) == 1 else ""
        bearing = str(BEARINGS[word]) if word in BEARINGS else None
        super().__init__(world, args if bearing is None else (bearing,))
        self.args = args
        self.bearing = math.degrees(self.radians) % 360.0

    def delta(self, world: Rooms) -> float:
        return heading_error(world, math.radians(90.0 - self.bearing))
