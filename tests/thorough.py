"""How hard the suite tries. The daily run (`python -m pytest`) leaves out the tests marked `thorough` and runs
property tests at their quick counts; the thorough run (DOINSTEAD_THOROUGH=1 python -m pytest, which CI runs
too) runs the `thorough` tests, and again every property test and every test marked `deeper`, at full strength.
DOINSTEAD_THOROUGH=long also runs what takes an hour (the soak of every world). See conftest.py."""
from __future__ import annotations

import os
from collections.abc import Callable, Iterable
from typing import Any

import pytest

_LEVEL = os.environ.get("DOINSTEAD_THOROUGH", "").strip().lower()
THOROUGH = _LEVEL not in ("", "0")
LONG = _LEVEL == "long"


def examples(quick: int, thorough: int) -> int:
    """A property test's max_examples: `quick` in the daily run, `thorough` when DOINSTEAD_THOROUGH is set."""
    return thorough if THOROUGH else quick


def sweep(cases: Iterable[Any], daily: Callable[[int, Any], bool]) -> list[Any]:
    """A parametrize list for a sweep: the cases `daily(index, case)` picks run in the daily run, the others
    are marked `thorough` (the thorough run runs them). Each case keeps its own id."""
    return [case if daily(i, case) else pytest.param(*(case if isinstance(case, tuple) else (case,)),
                                                      marks=pytest.mark.thorough)
            for i, case in enumerate(cases)]
