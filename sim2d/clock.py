"""Simulated time, and when the running primitive is next due for an update."""

from __future__ import annotations


class Clock:
    """Seconds since the world began; `wake` is when the running primitive is next updated (Clock.rest)."""

    def __init__(self) -> None:
        self.time = 0.0
        self.wake = 0.0

    def rest(self, seconds: float) -> None:
        """The running primitive's command holds for `seconds`: it is not updated again until then. A cruise
        at a steady speed and heading needs no new command every step, and stepping then costs little more
        than pymunk's own step."""
        self.wake = self.time + seconds
