"""How fast the REPL's world runs against the wall clock (`--speed N`, or `speed` in the config file)."""
from __future__ import annotations

import math
import time

SLOWEST, FASTEST = 0.01, 1000.0


def parse_speed(text: str | float) -> float:
    """"4" -> 4.0; raises ValueError with a reason a person can act on."""
    try:
        speed = float(text)
    except (TypeError, ValueError):
        raise ValueError(f"speed must be a number, e.g. 2 or 0.5, not {text!r}") from None
    if not math.isfinite(speed) or not SLOWEST <= speed <= FASTEST:
        raise ValueError(f"speed must be between {SLOWEST:g} (slower) and {FASTEST:g} (faster), not {text!r}")
    return speed


class WorldClock:
    """A monotonic clock that runs `speed` times as fast as the wall clock, from when it is made: the ticker
    keeps the physics in step with it, and a recording's pauses are waited for on it."""

    def __init__(self, speed: float = 1.0) -> None:
        self.speed = speed
        self.start = time.monotonic()

    def __call__(self) -> float:
        return self.start + (time.monotonic() - self.start) * self.speed
