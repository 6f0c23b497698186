"""`python -m repl` with its world running SCALE times as fast as the wall clock (`--speed SCALE`): the
pseudo-terminal tests see a six-second drive in 6/SCALE s instead of waiting for it.

    python tests/fast_repl.py SCALE [doinstead arguments]

Kept for tests written against it; new tests can run `python -m repl --speed SCALE` themselves."""
from __future__ import annotations

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from repl.cli import main  # noqa: E402

if __name__ == "__main__":
    scale = sys.argv.pop(1)
    sys.exit(main(["--speed", scale, *sys.argv[1:]]))
