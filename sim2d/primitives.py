"""Robot primitives with the py_trees lifecycle (initialise / update / terminate), by name."""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, Literal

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


class GoTo(Primitive):
    """goTo(place): drive to the centre of the place's zone and stop there."""

    name = "goTo"
    arity = 1
    MAX_SPEED = 1.0  # m/s
    TURN_IN_PLACE = math.radians(30)  # larger heading errors: rotate before driving
    GAIN = 1.5  # speed per metre of remaining distance, so it slows in time to stop
    BRAKE_RADIUS = 0.05  # stop commanding motion this close; the brake distance is tiny then
    ARRIVED = 0.1  # success: within this of the zone centre...
    STOPPED = 0.05  # ...and slower than this (m/s)

    def __init__(self, world: World, args: tuple[str, ...]) -> None:
        super().__init__(world, args)
        if args[0] not in world.places:
            known = ", ".join(world.places) or "none"
            raise ValueError(f"goTo: unknown place {args[0]!r} (known: {known})")
        zone = world.places[args[0]].zone
        self.target = (zone.x, zone.y)
        self.deadline = 0.0

    def initialise(self, world: World) -> None:
        x, y, _ = world.robot_pose
        dist = math.hypot(self.target[0] - x, self.target[1] - y)
        self.deadline = world.time + dist / self.MAX_SPEED * 3 + 10  # generous: turning, bumps

    def update(self, world: World) -> Status:
        body = world.robot_body
        dx, dy = self.target[0] - body.position.x, self.target[1] - body.position.y
        dist = math.hypot(dx, dy)
        if dist <= self.ARRIVED and body.velocity.length < self.STOPPED:
            return "succeeded"
        if world.time >= self.deadline:
            self.failure = f"did not reach {self.args[0]} in time ({dist:.2f} m away)"
            return "failed"
        if dist < self.BRAKE_RADIUS:
            world.brake()
            return "running"
        # signed heading error in (-pi, pi]
        err = math.atan2(dy, dx) - body.angle
        err = math.atan2(math.sin(err), math.cos(err))
        if abs(err) > self.TURN_IN_PLACE:
            world.drive(0.0, err)
        else:
            speed = min(self.MAX_SPEED, self.GAIN * dist) * math.cos(err)
            world.drive(speed, err)
        return "running"

    def terminate(self, world: World, status: str) -> None:
        world.brake()  # never leave the control body moving after we stop steering


PRIMITIVES: dict[str, type[Primitive]] = {cls.name: cls for cls in (GoTo,)}
