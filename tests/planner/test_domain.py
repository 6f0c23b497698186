"""Grounding per problem (issue 14): plans over only what a problem involves are exactly as long as plans over
the whole world, from the worlds' real states, and the ground set does not grow with the world."""
from __future__ import annotations

import itertools

import pytest

from planner.domain import Domain
from planner.library import schemas_for
from planner.strips import OPTIMAL_UP_TO, Goal, plan, relevant
from repl.session import Session
from sim2d import list_worlds


def relevant_ops(state: frozenset, goal: Goal, actions: list) -> list:
    """The operators the planner searches for this problem (as strips._plan counts them, negative goals aside)."""
    return relevant(state, goal.holds, actions) if not goal.absent else actions


def _goals(s: Session) -> list[Goal]:
    spec = s.world.spec
    places = [p.name for p in spec.places]
    objects = [o.name for o in spec.objects]
    goals = [Goal(frozenset({("at", "robot", p)})) for p in places]
    goals += [Goal(frozenset({("holding", "robot", o)})) for o in objects]
    goals += [Goal(frozenset({("on", o, p), ("handempty", "robot")})) for o, p in
              itertools.islice(itertools.product(objects, places), 0, None, 3)]
    tools = [o.name for o in spec.objects if o.type == "tool"]
    pieces = [o.name for o in spec.objects if o.type == "workpiece"]
    goals += [Goal(frozenset({("turned", w, t), ("holding", "robot", t)})) for w in pieces for t in tools]
    if len(objects) >= 2:  # an undo: one thing back where it was and off where it went
        a, b = objects[0], objects[1]
        home = next(f[2] for f in s.facts() if f[0] == "on" and f[1] == b)
        goals.append(Goal(frozenset({("on", b, home), ("holding", "robot", a)}), frozenset({("on", b, places[-1])})))
    return goals


@pytest.mark.parametrize("world", list_worlds())
def test_plans_over_what_a_problem_involves_are_as_short_as_over_the_whole_world(world: str) -> None:
    s = Session(world)
    domain = s.goals.domain
    assert domain is not None
    everything = domain.everything()
    goals = _goals(s)  # from the start, where every object is on its place
    states = [s.facts()]
    s.say({"kitchen": "Put the soda on the plate.", "tools": "Pick up the socket.", "map": "Go to the lake."}
          .get(world, "Pick up the red block." if world == "office" else "Go to the " + s.world.spec.places[0].label + "."))
    s.advance(3.0)  # part way: holding something, at no place, or between
    states.append(s.facts())
    for state, goal in itertools.product(states, goals):
        whole = plan(state, goal, everything)
        some = plan(state, goal, domain.ground(state, goal))
        assert (whole is None) == (some is None), (world, goal)
        if whole is not None and some is not None:
            # as short where the whole world's plan is optimal (A* up to OPTIMAL_UP_TO operators); where it is
            # not (greedy search over thousands of operators), the smaller problem is solved optimally instead
            assert len(some) <= len(whole), (world, goal, whole, some)
            if len(relevant_ops(state, goal, everything)) <= OPTIMAL_UP_TO:
                assert len(some) == len(whole), (world, goal, whole, some)


def test_the_ground_set_follows_the_goal_not_the_world() -> None:
    def kitchen(foods: int) -> tuple[Domain, frozenset, Goal]:
        names = [f"food{i}" for i in range(foods)]
        domain = Domain.of(schemas_for(["goTo", "graspObject", "placeObject"]),
                           {"place": [f"bin{i}" for i in range(foods)] + ["plate"], "object": names})
        state = frozenset({("handempty", "robot")} | {("on", f, f"bin{i}") for i, f in enumerate(names)})
        order = tuple(("on", f, "plate") for f in names[:3])
        return domain, state, Goal(frozenset(order), order=order)

    small, large = kitchen(9), kitchen(200)
    assert len(small[0].ground(small[1], small[2])) == len(large[0].ground(large[1], large[2])) < 40
    assert large[0].size > 80_000
    found = plan(large[1], large[2], large[0].ground(large[1], large[2]))
    assert found is not None and len(found) == 12
    assert [str(a) for a in found][:4] == ["goTo(bin0)", "graspObject(food0)", "goTo(plate)", "placeObject(food0,plate)"]


def test_fast_downward_can_plan_for_the_session_when_installed() -> None:
    from planner import fd

    with pytest.raises(ValueError, match="unknown planner 'nope'"):
        Session("office", planner="nope")
    if not fd.available():
        pytest.skip("Fast Downward is not installed (pip install -e '.[fd]')")
    s = Session("office", planner="fd")
    assert s.say("Put the red block on the Beta desk.") == ["OK."]
    assert s.run_until_idle(120) and s.holds(("on", "red_block", "beta_desk"))


def test_each_instruction_is_planned_once_with_its_undo() -> None:
    """A correction is planned once when it is said (the undo, then the goal from what the undo leaves) and
    started from that plan: starting it asks the planner nothing again."""
    from planner.goal_manager import GoalManager

    asked: list[str] = []
    s = Session("kitchen")
    planned = s.goals.plan

    def counted(state, goal):  # type: ignore[no-untyped-def]
        asked.append(str(goal))
        return planned(state, goal)

    s.goals.plan = counted  # type: ignore[method-assign]
    assert s.say("Deliver meal number three.") == ["OK."]
    assert len(asked) == 1
    s.advance(12.0)
    asked.clear()
    assert s.say("Actually, deliver meal number one.")[0] == "OK."
    assert asked == ["(on soda soda_bin) and not (on soda plate)",
                     "(on cereal plate) and (on milk plate) and (on peaches plate)"]
    s.advance(0.5)
    assert len(asked) == 2  # started from the plan made when it was said
    assert isinstance(s.goals, GoalManager) and s.goals.current is not None and s.goals.current.undo == 4
