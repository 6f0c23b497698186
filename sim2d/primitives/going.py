"""Going to places: goTo a place's zone and goThrough a doorway, routed through doorways past walls."""

from __future__ import annotations

import math

from ..navigation import doorway_normal, path_length, route
from ..rooms import Rooms
from ..world_file import DOORWAY
from .base import Primitive, Status, the
from .steering import Steer, heading_error, pass_waypoint, rest_while_turning


class GoTo(Primitive):
    """goTo(place): drive to the centre of the place's zone, stop, then face the place.
    A place on a running belt is chased where it is now; the robot can only stop on it once
    the belt has stopped, so goTo(plate) also waits for the plate to reach the station.
    When walls stand in the straight line it drives through doorways (navigation.route),
    passing each waypoint without stopping."""

    name = "goTo"
    arity = 1
    MAX_SPEED = Steer.MAX_SPEED
    BRAKE_RADIUS = 0.05  # the brake distance is tiny from this close
    ARRIVED = 0.1  # success: within this of the zone centre...
    STOPPED = 0.05  # ...and slower than this (m/s)
    FACED = math.radians(1)  # ...and facing the place's centre to within this
    FACE_MIN = 0.15  # a place centred on its zone (a map spot) has no direction to face
    STALL_TIME = 1.5  # s of driving forward with under STALL_DIST of headway: something is in the way
    STALL_DIST = 0.02

    def __init__(self, world: Rooms, args: tuple[str, ...]) -> None:
        super().__init__(world, args)
        if args[0] not in world.places:
            known = ", ".join(world.places) or "none"
            raise ValueError(f"goTo: unknown place {args[0]!r} (known: {known})")
        self.steer = Steer(self.BRAKE_RADIUS)
        self.deadline = 0.0
        self.arrived = False
        self.via: list[tuple[float, float]] = []  # waypoints still to pass before the zone
        self.stall = (0.0, (0.0, 0.0))  # (time, position) when it last made headway
        self.carried = world.places[args[0]].carried  # a place on the belt is chased where it is now

    def _aims(self, world: Rooms) -> tuple[tuple[float, float], tuple[float, float]]:
        """The zone centre to stop at and the place centre to face, as they are now."""
        place = world.conveyor.place_now(self.args[0]) if self.carried else world.places[self.args[0]]
        return (place.zone.x, place.zone.y), (place.x, place.y)

    def initialise(self, world: Rooms) -> None:
        x, y, _ = world.body.pose
        (tx, ty), _ = self._aims(world)
        dist = math.hypot(tx - x, ty - y)
        if (world.spec.walls or world.scene.blocks) and not world.places[self.args[0]].carried:
            self.via = route(world.scene, (x, y), (tx, ty))[:-1]
            dist = path_length((x, y), [*self.via, (tx, ty)])
        self.deadline = world.clock.time + dist / self.MAX_SPEED * 3 + 10 + 3 * len(self.via)  # generous: turning, bumps
        self.stall = (world.clock.time, (x, y))

    def stuck(self, world: Rooms, here: tuple[float, float]) -> bool:
        """True when it has been driving into something: commanded forward for STALL_TIME with no headway."""
        if world.body.commanded_speed < 0.1 or math.dist(here, self.stall[1]) >= self.STALL_DIST:
            self.stall = (world.clock.time, here)
            return False
        return world.clock.time - self.stall[0] >= self.STALL_TIME

    def update(self, world: Rooms) -> Status:
        body = world.body
        target, centre = self._aims(world)
        x, y = body.position
        dist = math.hypot(target[0] - x, target[1] - y)
        if not self.arrived and self.stuck(world, (x, y)):
            self.failure = f"{world.body.blocker() or 'something'} is in the way ({dist:.2f} m from {the(self.args[0])})"
            return "failed"
        # once arrived, only the final turn is left (it is in place, so it cannot un-arrive)
        self.arrived = self.arrived or (dist <= self.ARRIVED and body.velocity.length < self.STOPPED)  # speed read only when near
        err = 0.0
        if self.arrived:
            # face the desk, so a following driveUntilObstacle or grasp heads at it
            dx, dy = centre[0] - x, centre[1] - y
            if math.hypot(dx, dy) < self.FACE_MIN:
                return "succeeded"
            err = heading_error(world, math.atan2(dy, dx))
            if abs(err) <= self.FACED and abs(body.angular_velocity) < 0.1:
                return "succeeded"
        if world.clock.time >= self.deadline:
            self.failure = f"did not reach {self.args[0]} in time ({dist:.2f} m away)"
            return "failed"
        if self.arrived:
            world.body.drive(0.0, err)  # turn in place
            rest_while_turning(world, abs(err) - 0.3)
        elif self.via:
            if pass_waypoint(world, self.steer, self.via[0]):
                self.via.pop(0)
        else:
            self.steer(world, target, here=(x, y))
        return "running"

    def terminate(self, world: Rooms, status: str) -> None:
        world.body.brake()  # never leave the control body moving after we stop steering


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

    def __init__(self, world: Rooms, args: tuple[str, ...]) -> None:
        super().__init__(world, args)
        place = world.places.get(args[0])
        if place is None or place.kind != DOORWAY:
            doors = ", ".join(p.name for p in world.spec.places if p.kind == DOORWAY) or "none"
            raise ValueError(f"goThrough: {args[0]!r} is not a doorway (doorways: {doors})")
        self.steer = Steer(brake_radius=0.05)
        self.via: list[tuple[float, float]] = []
        self.target = (0.0, 0.0)
        self.deadline = 0.0

    def initialise(self, world: Rooms) -> None:
        door = world.places[self.args[0]]
        nx, ny = doorway_normal(world.scene, door)
        cx, cy = door.zone.x, door.zone.y
        body = world.body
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
            self.via = [*route(world.scene, (x, y), near), (cx, cy)]
        dist = path_length((x, y), [*self.via, self.target])
        self.deadline = world.clock.time + dist / Steer.MAX_SPEED * 3 + 10 + 3 * len(self.via)

    def update(self, world: Rooms) -> Status:
        body = world.body
        dist = math.hypot(self.target[0] - body.position.x, self.target[1] - body.position.y)
        if not self.via and dist <= self.ARRIVED and body.velocity.length < self.STOPPED:
            return "succeeded"
        if world.clock.time >= self.deadline:
            self.failure = f"did not get through {the(self.args[0])} in time ({dist:.2f} m short)"
            return "failed"
        if self.via:
            if pass_waypoint(world, self.steer, self.via[0]):
                self.via.pop(0)
        else:
            self.steer(world, self.target)
        return "running"

    def terminate(self, world: Rooms, status: str) -> None:
        world.body.brake()
