"""The plate's room and nextPlate() in the exported PDDL (issue 26): Fast Downward, given the same files,
plans the meals doinstead plans (sending the full plate on for a new meal) and finds no plan for the meals
doinstead refuses. FD's tests are skipped when the `fd` extra is not installed."""
from __future__ import annotations

import pytest

from planner import fd
from planner.belt import why_unreachable
from planner.pddl import export
from planner.strips import Goal, plan
from repl.bench_kitchen import cases, kitchen, meal, served
from repl.session import Session
from repl.world_language import objects_by_type

needs_fd = pytest.mark.skipif(not fd.available(), reason="Fast Downward is not installed (the fd extra)")


def _small():
    """A kitchen of 6 foods and a plate of 2: small enough for FD to prove a meal does not fit."""
    return kitchen(foods=6, holds=2)


def _fd(domain, state, goal):
    return fd.solve_with_fd(state, Goal(goal.holds, goal.absent), [], schemas=list(domain.schemas),
                            objects={t: list(n) for t, n in domain.objects}, belt=domain.belt, timeout=120)


def _ours(domain, state, goal):
    return plan(state, goal, domain.ground(state, goal)) if domain.fits(state, goal) else None


def _run(state, steps):
    for a in steps:
        assert a.applicable(state), a
        state = a.apply(state)
    return state


def test_the_files_count_the_plate_and_can_send_it_on() -> None:
    """After meal three the plate has one place free; a new meal's files send the plate on and count room."""
    session = Session("kitchen")
    session.say("Deliver meal number three.")
    while not session.idle():
        session.step()
    state, domain = session.facts(), session.goals.domain
    assert ("room", "plate", "n1") in state and ("at-arm", "plate_1") in state
    new = Goal(frozenset({("at-arm", "plate_2"), ("on", "milk", "plate")}))
    task = export(list(domain.schemas), objects_by_type(session.world.spec), state, new, belt=domain.belt)
    assert "(:action nextPlate" in task.domain and "(room plate n1)" in task.problem
    assert "(follows plate_1 plate_2)" in task.problem and "(bounded plate)" in task.problem
    # a correction (no new plate asked for) cannot send the plate on, and keeps what is on it
    fix = Goal(frozenset({("on", "milk", "plate")}))
    kept = export(list(domain.schemas), objects_by_type(session.world.spec), state, fix, belt=domain.belt)
    assert "nextPlate" not in kept.domain and "(on soda plate)" in kept.problem.split("(:goal")[1]


@needs_fd
def test_fd_sends_the_full_plate_on_for_a_new_meal_as_we_do() -> None:
    domain, state = _small()
    full = served(domain, state, meal([0, 1]))
    assert ("room", "plate", "n0") in full
    goal = meal([2, 3], next_one=2)
    ours, theirs = _ours(domain, full, goal), _fd(domain, full, goal)
    assert ours is not None and theirs is not None and len(theirs) == len(ours)
    assert [a.name for a in theirs].count("nextPlate") == 1
    after = _run(full, theirs)  # read back as doinstead's own ground actions, which run in its model
    assert goal.satisfied(after) and ("at-arm", "plate_2") in after and ("on", "food0", "bin0") in after


@needs_fd
@pytest.mark.parametrize("what,foods,first", [("three on a plate of two", [0, 1, 2], None),
                                              ("two more with none free", [3, 4], [0, 1]),
                                              ("one more with none free", [5], [0, 1])])
def test_fd_finds_no_plan_where_we_refuse(what: str, foods: list[int], first: list[int] | None) -> None:
    domain, state = _small()
    if first is not None:
        state = served(domain, state, meal(first))
    goal = meal(foods)
    assert _ours(domain, state, goal) is None
    assert _fd(domain, state, goal) is None
    said = why_unreachable(goal.holds, state, "plate", dict(domain.belt.homes), lambda s: s)
    assert said is not None and "on the plate" in said


def test_the_bench_kitchen_fits_and_refuses_as_a_person_expects() -> None:
    """80 foods, a plate of 4, three plates: meals of 3 and 4 are planned, one on the third plate; a meal of
    5, two more on a plate with one place, and a food whose bin is empty are refused."""
    domain, state = kitchen()
    got = {c.what: _ours(domain, c.state, c.goal) for c in cases(domain, state)}
    assert [w for w, p in got.items() if p is None] == [w for w in got if "refused" in w]
    third = got["a new meal of 4 on the third plate"]
    assert third is not None and third[0].name == "nextPlate" and len(third) == 17


def test_a_script_step_onto_the_plate_counts_its_room() -> None:
    """A taught script's 'put the food on the plate' takes a place like a planned one: with one place free
    it leaves none, and with none free no way of doing it can be taken."""
    domain, state = _small()
    one = served(domain, state, meal([0]))
    ways = domain.matching("placeObject", ("food3", "plate"), one)
    took = [a for a in ways if ("room", "plate", "n1") in a.pre]
    assert took and ("room", "plate", "n0") in took[0].add and str(took[0]) == "placeObject(food3,plate)"
    none = served(domain, state, meal([0, 1]))
    held = none - {("handempty", "robot")} | {("holding", "robot", "food3"), ("at", "robot", "plate")}
    assert not [a for a in domain.matching("placeObject", ("food3", "plate"), held) if a.applicable(held)]


@pytest.mark.parametrize("said", ["Put the milk and the peaches on the plate.",
                                  "Put the milk and the peaches on the plate, please.",
                                  "Place the milk and the peaches onto the plate."])
def test_a_later_part_that_does_not_fit_says_why(said: str) -> None:
    """Meal three and the milk fill the plate; the milk again is nothing to do, and the peaches have no
    place: the robot says so, not 'from here'."""
    session = Session("kitchen")
    for line in ("Deliver meal number three.", "Put the milk on the plate."):
        session.say(line)
        while not session.idle():
            session.step()
    replies = session.say(said)
    while not session.idle():
        session.step()
    assert "I cannot put the peaches on the plate: it needs one place on the plate; none are free." in replies
    assert ("on", "peaches", "peaches_bin") in session.facts()
