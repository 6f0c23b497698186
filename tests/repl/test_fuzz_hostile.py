"""`doinstead fuzz`'s hostile kinds (issue 27): hostile TOML and device files for every path option, bad
heard-lines, huge numbers and answers at odd moments. A short run by default; a long one in the thorough suite."""
from __future__ import annotations

import random

import pytest

from repl import fuzz_hostile as H
from repl.fuzz import run


def test_every_hostile_file_kind_given_to_every_path_option_is_refused_in_time():
    rnd = random.Random(5)
    findings = [f for _ in range(60) if (f := H.file_case(rnd)[1]) is not None]
    assert findings == []


def test_bad_heard_lines_are_refused_at_their_line():
    rnd = random.Random(2)
    assert [f for _ in range(30) if (f := H.heard_line_case(rnd)[1]) is not None] == []


def test_answers_at_odd_moments_never_leave_the_robot_silently_busy():
    from repl.session import Session

    rnd = random.Random(7)
    findings = [f for _ in range(12) if (f := H.odd_moment_case(rnd, Session(rnd.choice(["office", "blocks"])))[1])]
    assert findings == []


@pytest.mark.thorough  # the long fuzz run: DOINSTEAD_THOROUGH=1
def test_a_long_fuzz_run_with_the_hostile_kinds_breaks_no_invariant():
    figures = run(5000, seed=27)
    assert figures.findings == []
