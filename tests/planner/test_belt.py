"""The belt in the plan: the plate's room counted, the plate sent on for a new meal, and replies in plain words."""
from __future__ import annotations

from planner.belt import Belt, next_plate, why_unreachable
from planner.domain import Domain
from planner.library import schemas_for
from planner.strips import Goal, plan
from planner.undo_words import be, undo_said

FOODS = ["soda", "fries", "chicken", "milk", "grapes"]
BELT = Belt("plate", 2, tuple((f, f"{f}_bin") for f in FOODS))


def _domain() -> Domain:
    places = ["plate", *(f"{f}_bin" for f in FOODS)]
    return Domain.of(schemas_for(["goTo", "graspObject", "placeObject"]), {"place": places, "object": FOODS}, BELT)


def _state(on_plate: tuple[str, ...] = (), plate: int = 1) -> frozenset:
    facts = {("handempty", "robot"), ("at-arm", f"plate_{plate}"), ("room", "plate", f"n{2 - len(on_plate)}")}
    facts |= {("on", f, "plate") if f in on_plate else ("on", f, f"{f}_bin") for f in FOODS}
    return frozenset(facts | {("stocked", f"{f}_bin") for f in FOODS})


def test_a_meal_that_does_not_fit_has_no_plan_and_the_reason_is_said() -> None:
    state, goal = _state(), Goal(frozenset({("on", "soda", "plate"), ("on", "fries", "plate"), ("on", "chicken", "plate")}))
    d = _domain()
    assert plan(state, goal, d.ground(state, goal)) is None
    why = why_unreachable(goal.holds, state, "plate", dict(BELT.homes), str)
    assert why == "it needs three places on the plate; two are free"


def test_two_foods_fit_and_the_room_is_counted_down() -> None:
    state, goal = _state(), Goal(frozenset({("on", "soda", "plate"), ("on", "fries", "plate")}))
    found = plan(state, goal, _domain().ground(state, goal))
    assert found is not None and [str(a) for a in found].count("placeObject(soda,plate)") == 1
    end = state
    for a in found:
        end = a.apply(end)
    assert ("room", "plate", "n0") in end


def test_a_new_plate_is_planned_only_when_the_goal_asks_for_it() -> None:
    full = _state(("milk", "grapes"))
    on = Goal(frozenset({("on", "soda", "plate")}))
    assert plan(full, on, _domain().ground(full, on)) is None  # the plate is full: nothing is cleared unasked
    anew = Goal(on.holds | {("at-arm", "plate_2")})
    found = plan(full, anew, _domain().ground(full, anew))
    assert found is not None and "nextPlate()" in map(str, found)


def test_sending_the_plate_on_brings_out_another_of_each_food_that_went() -> None:
    sent = next_plate(_state(("milk",)), BELT)
    assert sent is not None and not sent.reversible
    assert ("on", "milk", "milk_bin") in sent.add and ("on", "milk", "plate") in sent.delete
    assert ("room", "plate", "n2") in sent.add and ("at-arm", "plate_2") in sent.add


def test_an_empty_bin_is_the_reason() -> None:
    state = (_state() - {("on", "soda", "soda_bin"), ("stocked", "soda_bin")}) | {("empty", "soda_bin")}
    goal = Goal(frozenset({("on", "soda", "plate")}))
    assert why_unreachable(goal.holds, state, "plate", dict(BELT.homes), lambda s: "the " + s.replace("_", " ")) \
        == "the soda bin is empty"


def test_undo_is_said_as_things_put_back() -> None:
    name = lambda s: "the " + s.replace("_", " ")  # noqa: E731
    assert undo_said(Goal(absent=frozenset({("holding", "robot", "red_block")})), name) == "First I'll put the red block back."
    two = Goal(absent=frozenset({("on", "milk", "plate"), ("on", "peaches", "plate")}))
    assert undo_said(two, name) == "First I'll put the milk and the peaches back."


def test_plural_names_take_are() -> None:
    assert be("the fries") == "the fries are" and be("the grapes") == "the grapes are"
    assert be("the soda") == "the soda is" and be("the glass") == "the glass is" and be("the pliers") == "the pliers are"
