"""Corrections injected at every step boundary and at many instants inside actions: the end state is always
what the corrected instruction asks for, and nothing else was undone (issue 4's property tests)."""
from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from repl.session import Session

LIMIT = 120.0


def finish(s: Session) -> None:
    end = s.time + LIMIT
    while not s.idle() and s.time < end:
        s.step()
    assert s.idle(), f"still busy: {s.running()}"


def run_to_boundary(s: Session, k: int) -> None:
    """Step until the k-th primitive has finished (k = 0: not at all)."""
    end = s.time + LIMIT
    while sum(e.kind == "finished" for e in s.log) < k and s.time < end and not s.idle():
        s.step()


def scenario3(s: Session) -> None:
    assert s.holds(("holding", "robot", "blue_block"))
    assert s.holds(("at", "robot", "beta_desk"))
    assert s.holds(("on", "red_block", "alpha_desk"))  # put back if it had been picked up, never lost


def moved_up(s: Session) -> None:
    assert s.holds(("cell", "robot", "0", "1"))


def meal_one_only(s: Session) -> None:
    on_plate = {f[1] for f in s.facts() if f[0] == "on" and f[2] == "plate"}
    assert {"peaches", "cereal", "milk"} <= on_plate
    assert not on_plate & {"soda", "fries", "chicken"}  # nothing of meal three is left there
    for food in ("soda", "fries", "chicken"):
        assert s.holds(("on", food, f"{food}_bin"))  # put back where it came from


CASES = {
    "scenario3": ("office", "Retrieve the block from the Alpha desk.", "Actually, use the Beta desk.", 4, scenario3),
    "move": ("map", "Move down.", "Move up instead.", 1, moved_up),
    "scenario5": ("kitchen", "Deliver meal number three.", "Deliver meal number one instead.", 12, meal_one_only),
}


def _check(case: str, *, boundary: int | None = None, instant: float | None = None) -> None:
    world, first, correction, _, check = CASES[case]
    s = Session(world)
    assert s.say(first) == ["OK."]
    if boundary is not None:
        run_to_boundary(s, boundary)
    else:
        s.advance(instant or 0.0)
    assert s.say(correction)[0] == "OK."
    finish(s)
    check(s)


def test_scenario3_at_every_step_boundary():
    for k in range(CASES["scenario3"][3] + 1):
        _check("scenario3", boundary=k)


@settings(max_examples=25, deadline=None)
@given(st.floats(min_value=0.0, max_value=16.0))
def test_scenario3_at_instants_inside_actions(t):
    _check("scenario3", instant=t)


def test_move_up_instead_at_every_step_boundary():
    for k in range(CASES["move"][3] + 1):
        _check("move", boundary=k)


@settings(max_examples=25, deadline=None)
@given(st.floats(min_value=0.0, max_value=6.0))
def test_move_up_instead_at_instants(t):
    _check("move", instant=t)


def test_scenario5_at_every_step_boundary():
    for k in range(CASES["scenario5"][3] + 1):
        _check("scenario5", boundary=k)


@settings(max_examples=12, deadline=None)
@given(st.floats(min_value=0.0, max_value=60.0))
def test_scenario5_at_instants_inside_actions(t):
    _check("scenario5", instant=t)
