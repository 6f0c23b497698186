"""Standing still for a moment: takePicture records what is in view."""

from __future__ import annotations

from ..rooms import Rooms
from .base import Primitive, Status


class Timed(Primitive):
    """A primitive that stands still for DURATION simulated seconds, then does its thing."""

    DURATION = 1.0

    def initialise(self, world: Rooms) -> None:
        world.body.brake()
        self.done_at = world.clock.time + self.DURATION

    def check(self, world: Rooms) -> str | None:
        """Why it cannot be done now, or None; checked at the start and again at the end."""
        return None

    def finish(self, world: Rooms) -> None:
        raise NotImplementedError

    def update(self, world: Rooms) -> Status:
        self.failure = self.check(world)
        if self.failure is not None:
            return "failed"
        if world.clock.time + 1e-9 < self.done_at:
            world.body.brake()
            return "running"
        self.finish(world)
        return "succeeded"


class TakePicture(Timed):
    """takePicture(): stand still for a short shutter time, then record what is in view
    (Camera.in_view: places and objects within 60 degrees and 10 m, not behind a wall) in Camera.pictures."""

    name = "takePicture"
    DURATION = 0.25

    def finish(self, world: Rooms) -> None:
        world.camera.take()
