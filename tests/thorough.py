"""How hard the suite tries: quick by default, at full strength with DOINSTEAD_THOROUGH=1 (see conftest.py)."""
from __future__ import annotations

import os

THOROUGH = os.environ.get("DOINSTEAD_THOROUGH", "").strip() not in ("", "0")


def examples(quick: int, thorough: int) -> int:
    """A property test's max_examples: `quick` in the default run, `thorough` when DOINSTEAD_THOROUGH=1."""
    return thorough if THOROUGH else quick
