"""Commands of any length (issue 24): parts joined by commas, 'and', 'then' or sentence breaks; 'take X from P
to Q'; 'bring/hand/give/deliver it to me' -- each read as the parts it stands for, in several worlds."""
from __future__ import annotations

import pytest

from repl.session import Session


def _parts(world: str, *lines: str) -> list[str]:
    s = Session(world)
    for line in lines[:-1]:
        s.say(line)
        s.run_until_idle(120)
    assert s.say(lines[-1])[0] == "OK."
    return [t.description for t in s.goals.pending()]


@pytest.mark.parametrize("world,line,parts", [
    ("kitchen", "take the milk from the milk bin to the plate",
     ["retrieve the milk from the milk bin", "put the milk on the plate"]),
    ("kitchen", "carry the milk from the milk bin to the plate",  # a verb it does not know, in the errand's shape
     ["retrieve the milk from the milk bin", "put the milk on the plate"]),
    ("office", "move the blue block from the beta desk onto the alpha desk then go to the beta desk",
     ["retrieve the blue block from the Beta desk", "put the blue block on the Alpha desk", "go to the Beta desk"]),
    ("office", "could you take the red block from the Alpha desk to the Beta desk please",
     ["retrieve the red block from the Alpha desk", "put the red block on the Beta desk"]),
])
def test_take_from_to_is_two_parts(world: str, line: str, parts: list[str]) -> None:
    assert _parts(world, line) == parts


@pytest.mark.parametrize("line", ["pick up the milk, put it on the plate, pick up the cereal, put it on the plate",
                                  "pick up the milk. put it on the plate. then grab the cereal. put it on the plate",
                                  "pick up the milk and put it on the plate and then pick up the cereal, "
                                  "then put it on the plate"])
def test_four_parts_joined_any_way(line: str) -> None:
    assert _parts("kitchen", line) == ["pick up the milk", "put the milk on the plate", "pick up the cereal",
                                       "put the cereal on the plate"]


@pytest.mark.parametrize("line", ["give the cereal to me", "hand the cereal to me", "bring the cereal to me"])
def test_to_me_is_bring_me(line: str) -> None:
    s = Session("kitchen")
    assert s.say(line) == ["OK."]
    assert s.run_until_idle(120) and s.holds(("holding", "robot", "cereal"))


def test_from_a_place_to_me_is_fetched_from_there() -> None:
    assert _parts("kitchen", "get the cereal from the cereal bin to me") == ["retrieve the cereal from the cereal bin"]


def test_bring_it_to_me_after_a_part_that_named_it() -> None:
    s = Session("office")
    assert s.say("go to the alpha desk, pick up the red block and bring it to me")[0] == "OK."
    assert s.run_until_idle(120) and s.holds(("holding", "robot", "red_block"))


def test_a_correction_reaches_a_part_of_an_errand() -> None:
    s = Session("kitchen")
    s.say("take the milk from the milk bin to the plate, then go to the cereal bin")
    assert s.say("actually, the cereal")[0] == "OK."  # the latest part it fits: the put, and the parts after it
    assert s.readings[-1].corrects is not None
    assert [t.description for t in s.goals.pending()][-2:] == ["put the cereal on the plate", "go to the cereal bin"]
