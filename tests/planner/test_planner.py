"""The planner on tiny hand-built tasks: pyperplan finds plans, negative goals work, hopeless goals fail fast."""
from __future__ import annotations

from planner.actions import ActionSchema, ground_all
from planner.library import PRIMITIVES
from planner.strips import Goal, plan

PLACES = {"place": ["alpha_desk", "beta_desk"]}


def _office():
    return ground_all([PRIMITIVES["goTo"]], PLACES)


def test_go_to_a_desk_is_one_goto():
    found = plan(frozenset(), Goal(frozenset({("at", "robot", "beta_desk")})), _office())
    assert [str(a) for a in found] == ["goTo(beta_desk)"]


def test_a_goal_that_already_holds_needs_no_plan():
    state = frozenset({("at", "robot", "beta_desk")})
    assert plan(state, Goal(frozenset({("at", "robot", "beta_desk")})), _office()) == []


def test_negative_goals_are_compiled_for_pyperplan():
    state = frozenset({("at", "robot", "beta_desk")})
    found = plan(state, Goal(absent=frozenset({("at", "robot", "beta_desk")})), _office())
    assert [str(a) for a in found] == ["goTo(alpha_desk)"]


def test_an_unreachable_goal_has_no_plan():
    assert plan(frozenset(), Goal(frozenset({("at", "robot", "gamma_desk")})), _office()) is None


def test_preconditions_order_the_plan():
    pick = ActionSchema("pick", (("o", "object"), ("p", "place")), pre=("at robot ?p", "on ?o ?p", "handempty"),
                        add=("holding robot ?o",), delete=("on ?o ?p", "handempty"))
    acts = ground_all([PRIMITIVES["goTo"], pick], {**PLACES, "object": ["red_block"]})
    state = frozenset({("on", "red_block", "alpha_desk"), ("handempty",)})
    found = plan(state, Goal(frozenset({("holding", "robot", "red_block")})), acts)
    assert [str(a) for a in found] == ["goTo(alpha_desk)", "pick(red_block,alpha_desk)"]
