"""The camera: what is in view now, and the pictures takePicture took."""

from __future__ import annotations

import dataclasses
import math

from .body import RobotBody
from .clock import Clock
from .conveyor import Conveyor
from .objects import LooseObjects
from .scene import Scene

VIEW_ANGLE = 60.0  # degrees: takePicture's field of view, centred on the heading
VIEW_RANGE = 10.0  # metres


@dataclasses.dataclass(frozen=True)
class Picture:
    """What takePicture saw: names of the places and objects in view, nearest first, and the pose."""

    time: float  # simulated seconds
    x: float
    y: float
    bearing: float  # compass degrees, 0 = north, 90 = east
    seen: tuple[str, ...]


class Camera:
    """Looks along the robot's heading; `pictures` keeps every picture taken, oldest first."""

    def __init__(self, scene: Scene, body: RobotBody, conveyor: Conveyor, objects: LooseObjects,
                 clock: Clock) -> None:
        self.scene, self.body, self.conveyor, self.objects, self.clock = scene, body, conveyor, objects, clock
        self.pictures: list[Picture] = []

    def in_view(self) -> tuple[str, ...]:
        """Names of the places and objects in the camera's view now, nearest first: within VIEW_RANGE
        and VIEW_ANGLE / 2 of the heading, and not hidden behind a wall. A place is seen at its centre."""
        rx, ry = self.body.position
        heading = self.body.angle
        # a room is where the robot is, not a thing in view
        points = [(p.name, p.x, p.y) for p in (self.conveyor.place_now(q.name) for q in self.scene.spec.places)
                  if p.area is None]
        points += [(n, b.position.x, b.position.y) for n, b in self.objects.bodies.items()]
        seen: list[tuple[float, str]] = []
        for name, x, y in points:
            d = math.hypot(x - rx, y - ry)
            if d > VIEW_RANGE:
                continue
            off = math.atan2(y - ry, x - rx) - heading
            if abs(math.atan2(math.sin(off), math.cos(off))) > math.radians(VIEW_ANGLE / 2):
                continue
            if self.scene.in_sight((rx, ry), (x, y)):
                seen.append((d, name))
        return tuple(name for _, name in sorted(seen))

    def take(self) -> Picture:
        """Record what is in view now (Camera.pictures keeps it)."""
        x, y = self.body.position
        pic = Picture(round(self.clock.time, 6), x, y, self.body.heading_degrees(), self.in_view())
        self.pictures.append(pic)
        return pic
