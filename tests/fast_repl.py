"""`python -m repl`, with the REPL's ticker keeping pace with a clock that runs SCALE times faster than the wall
clock: the pseudo-terminal tests see a six-second drive in 6/SCALE s instead of waiting for it.

    python tests/fast_repl.py SCALE [doinstead arguments]

Only what repl/app.py reads as time.monotonic() is sped up; everything else (the prompt, the physics step of
Session.dt, the ticker and its catch-up bound) is the program as shipped. A scale of 1 is the real REPL."""
from __future__ import annotations

import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

import repl.app  # noqa: E402
from repl.cli import main  # noqa: E402


class FastClock:
    """The time module, but for monotonic(), which runs `scale` times as fast from now on."""

    def __init__(self, scale: float) -> None:
        self.scale = scale
        self.start = time.monotonic()

    def monotonic(self) -> float:
        return self.start + (time.monotonic() - self.start) * self.scale

    def __getattr__(self, name: str) -> object:
        return getattr(time, name)


if __name__ == "__main__":
    scale = float(sys.argv.pop(1))
    repl.app.time = FastClock(scale)  # type: ignore[assignment]
    sys.argv[0] = "doinstead"
    sys.exit(main())
