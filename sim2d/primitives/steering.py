"""Steering shared by the primitives that move: towards a point, past a waypoint, creeping into reach."""

from __future__ import annotations

import math
from typing import Literal

from ..physics import DT
from ..rooms import Rooms

MAX_TURN_RATE = 2.0  # rad/s: the world's MAX_TURN, for deadlines


def heading_error(world: Rooms, bearing: float) -> float:
    """Signed angle in (-pi, pi] from the robot's heading to `bearing` (radians)."""
    err = bearing - world.body.angle
    return math.atan2(math.sin(err), math.cos(err))


class Steer:
    """Drive to a point: rotate in place for big heading errors, slow down on the approach."""

    MAX_SPEED = 1.0  # m/s
    TURN_IN_PLACE = math.radians(30)  # larger heading errors: rotate before driving
    GAIN = 1.5  # speed per metre of remaining distance, so it slows in time to stop

    def __init__(self, brake_radius: float) -> None:
        self.brake_radius = brake_radius  # stop commanding motion this close

    CRUISE_ERROR = math.radians(2)  # on course to within this...
    CRUISE_REST = 0.4  # ...at full speed, the command holds for up to this long (s)
    SLOWING_REST = 5 * DT  # slowing down on course, a command holds this long (10 Hz; the gain is 1.5/s)

    def __call__(self, world: Rooms, target: tuple[float, float], until: float = 0.0,
                 here: tuple[float, float] | None = None) -> float:
        """Command one step towards `target` from `here` (where the robot is, if the caller has read it);
        returns the remaining distance. On course at full speed, the command holds (Clock.rest) until it is
        time to slow down, or to be within `until` of the target."""
        body = world.body
        x, y = body.position if here is None else here
        dx, dy = target[0] - x, target[1] - y
        dist = math.hypot(dx, dy)
        if dist < self.brake_radius:
            world.body.brake()
            world.clock.rest(self.SLOWING_REST)  # coming to a stop: the joints brake by themselves
            return dist
        err = heading_error(world, math.atan2(dy, dx))
        if abs(err) > self.TURN_IN_PLACE:
            world.body.drive(0.0, err)
            rest_while_turning(world, abs(err) - self.TURN_IN_PLACE - 0.1)
        else:
            world.body.drive(min(self.MAX_SPEED, self.GAIN * dist) * math.cos(err), err)
            ahead = dist - max(self.MAX_SPEED / self.GAIN, until) - 0.1  # metres before it must look again
            if abs(err) < self.CRUISE_ERROR and ahead > 0 and body.velocity.length > 0.9 * self.MAX_SPEED:
                world.clock.rest(min(self.CRUISE_REST, ahead / self.MAX_SPEED))
            else:
                world.clock.rest(self.SLOWING_REST)  # slowing down or curving onto course: a new command at 10 Hz will do
        return dist


def rest_while_turning(world: Rooms, ahead: float) -> None:
    """Turning with `ahead` radians to go before it must look again: the command holds, since the gear turns
    the robot to the commanded angle by itself (at the full rate for a while, or a last small turn)."""
    if ahead > 0 and abs(world.body.angular_velocity) > 0.9 * MAX_TURN_RATE:
        world.clock.rest(min(Steer.CRUISE_REST, ahead / MAX_TURN_RATE))
    else:
        world.clock.rest(Steer.SLOWING_REST)


PASS_RADIUS = 0.2  # a waypoint on the way is passed this close, without stopping


def pass_waypoint(world: Rooms, steer: Steer, point: tuple[float, float]) -> bool:
    """Steer one step towards a waypoint on the way; True once it is passed."""
    return steer(world, point, until=PASS_RADIUS) <= PASS_RADIUS


class Approach:
    """Creep towards a point until it is within `reach` of the robot's centre, stopping short of desks and
    walls: reach is geometry, so wherever a correction left the robot, the arm still gets there."""

    SPEED = 0.3  # m/s: slow, so it stops within a couple of centimetres of a desk
    CLEARANCE = 0.05
    STOPPED = 0.05
    TIMEOUT = 15.0

    def __init__(self, reach: float) -> None:
        self.reach = reach
        self.deadline: float | None = None

    def __call__(self, world: Rooms, point: tuple[float, float]) -> Literal["there", "running", "blocked"]:
        body = world.body
        dx, dy = point[0] - body.position.x, point[1] - body.position.y
        gap = math.hypot(dx, dy)
        if self.deadline is None:
            self.deadline = world.clock.time + self.TIMEOUT
        if gap <= self.reach:
            world.body.brake()
            return "there" if body.velocity.length < self.STOPPED else "running"
        err = heading_error(world, math.atan2(dy, dx))
        overhead = world.spec.robot.overhead  # above the work area: nothing is in its way
        if world.clock.time >= self.deadline or (not overhead and abs(err) < math.radians(10)
                                           and world.body.obstacle_ahead(self.CLEARANCE)):
            world.body.brake()
            return "blocked"
        if abs(err) > math.radians(10):
            world.body.drive(0.0, err)
        else:
            world.body.drive(min(self.SPEED, 1.5 * (gap - self.reach) + 0.05), err)
        return "running"
