"""Corrections injected at every step boundary and at many instants inside actions: the end state is always
what the corrected instruction asks for, and nothing else was undone (issue 4's property tests)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from thorough import THOROUGH, examples

from repl.session import Session

LIMIT = 120.0


def finish(s: Session) -> None:
    assert s.run_until_idle(LIMIT), f"still busy: {s.running()}"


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


def turned_with_the_pliers(s: Session) -> None:
    assert s.holds(("turned", "bolt", "pliers")) and s.holds(("holding", "robot", "pliers"))
    assert s.holds(("on", "socket", "bench"))  # put back if it had been picked up


def meal_one_only(s: Session) -> None:
    on_plate = {f[1] for f in s.facts() if f[0] == "on" and f[2] == "plate"}
    assert {"peaches", "cereal", "milk"} <= on_plate
    assert not on_plate & {"soda", "fries", "chicken"}  # nothing of meal three is left there
    for food in ("soda", "fries", "chicken"):
        assert s.holds(("on", food, f"{food}_bin"))  # put back where it came from


@dataclass(frozen=True)
class Case:
    world: str
    first: str
    correction: str
    steps: int  # primitives in the first instruction's plan: the step boundaries are 0..steps
    horizon: float  # simulated seconds the first instruction takes: instants are drawn below it
    check: Callable[[Session], None]


CASES = {
    "scenario3": Case("office", "Retrieve the block from the Alpha desk.", "Actually, use the Beta desk.", 4, 16.0,
                      scenario3),
    "move up instead": Case("map", "Move down.", "Move up instead.", 1, 6.0, moved_up),
    # the robot starts just short of the bench: once a zone too wide for the bench's ends to be in reach
    "tool correction": Case("tools", "Turn it with the socket.", "I mean, try the pliers.", 3, 6.0,
                            turned_with_the_pliers),
    "scenario5": Case("kitchen", "Deliver meal number three.", "Deliver meal number one instead.", 12, 60.0,
                      meal_one_only),
}


def _check(case: Case, *, boundary: int | None = None, instant: float | None = None) -> None:
    s = Session(case.world)
    assert s.say(case.first) == ["OK."]
    if boundary is not None:
        run_to_boundary(s, boundary)
    else:
        s.advance(instant or 0.0)
    assert s.say(case.correction)[0] == "OK."
    finish(s)
    case.check(s)


@pytest.mark.parametrize("name", CASES)
def test_correction_at_every_step_boundary(name):
    case = CASES[name]
    for k in range(case.steps + 1):
        _check(case, boundary=k)


@pytest.mark.parametrize("name", CASES)
@settings(max_examples=examples(15, 60), deadline=None)
@given(fraction=st.floats(min_value=0.0, max_value=1.0))
def test_correction_at_instants_inside_actions(name, fraction):
    case = CASES[name]
    _check(case, instant=fraction * case.horizon)


# -- Scenario 5 corrected while the chicken is being put on the plate ---------------------------------------
# 0.2 s into placeObject(chicken,plate) the chicken had not left the hand; the halt left the arm part way
# with the chicken still gripped, it drifted off the hand, and the robot said it had slipped onto the plate
# while still holding it, then could not grasp anything else: meal one was never served.
FOUND_BY_HYPOTHESIS = 0.513671875 * 60.0


def _meal_one_served_without_a_word(at: float) -> None:
    """What a person notices: the plate holds exactly meal one, meal three is back in its bins, and after
    agreeing (and saying what it will undo) the robot says nothing more: nothing slipped, nothing failed."""
    s = Session("kitchen")
    s.say("Deliver meal number three.")
    s.advance(at)
    answer = s.say("Deliver meal number one instead.")
    assert answer[0] == "OK."
    told = sum(e.kind == "reply" for e in s.log)
    finish(s)
    on_plate = {f[1] for f in s.facts() if f[0] == "on" and f[2] == "plate"}
    assert on_plate == {"peaches", "cereal", "milk"}, f"at {at:.4f} s the plate holds {sorted(on_plate)}"
    meal_one_only(s)
    later = [e.text for e in s.log if e.kind == "reply"][told:]
    assert later == [], f"at {at:.4f} s the robot went on to say {later}"


def test_scenario5_corrected_as_the_chicken_is_being_put_down() -> None:
    _meal_one_served_without_a_word(FOUND_BY_HYPOTHESIS)


@pytest.mark.deeper
def test_scenario5_corrected_at_each_instant_of_putting_the_chicken_down() -> None:
    s = Session("kitchen")
    s.say("Deliver meal number three.")
    finish(s)
    started = {e.text: e.time for e in s.log if e.kind == "started"}["placeObject(chicken,plate)"]
    ended = {e.text: e.time for e in s.log if e.kind == "finished"}["placeObject(chicken,plate)"]
    steps = round((ended - started) / s.dt)
    every = 1 if THOROUGH else 6  # every physics step in the thorough run; every sixth (11) by default
    for k in range(0, steps + 1, every):
        _meal_one_served_without_a_word(started + k * s.dt)
