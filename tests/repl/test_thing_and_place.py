"""A thing and its place corrected together after an editing term: the place singles out the thing lying there,
and a place to take it to makes it a put. Without an editing term, or when the place singles out nothing, it is
no such correction."""
from __future__ import annotations

import pytest

from repl.session import Session


def _after(world: str, first: str, then: str, wait: float = 1.0) -> tuple[list[str], frozenset]:
    s = Session(world)
    assert s.say(first) == ["OK."]
    s.advance(wait)
    replies = s.say(then)
    s.run_until_idle(120)
    return replies, s.facts()


@pytest.mark.parametrize("world,first,then,fact,kept", [
    ("office", "Pick up the blue block from the Beta desk.", "No, the red one from the Alpha desk.",
     ("holding", "robot", "red_block"), ("on", "blue_block", "beta_desk")),
    ("office", "grab the blue block off the beta desk", "nah the red one off alpha", ("holding", "robot", "red_block"),
     ("on", "blue_block", "beta_desk")),
    ("blocks", "Can you grab the green box for me?", "Oh no wait, the green one from the white table.",
     ("holding", "robot", "green_triangle_block"), ("on", "green_box", "blue_table")),
    ("blocks", "get the blue box", "sorry, the blue thing from the white table", ("holding", "robot", "blue_round_block"),
     ("on", "blue_box", "blue_table")),
    ("kitchen", "put the milk on the plate", "Hmm actually no, the soda, from the soda bin, not the milk",
     ("on", "soda", "plate"), ("on", "milk", "milk_bin")),
    ("kitchen", "Would you put the chicken on the plate?", "No, dear, the one from the soda bin.",
     ("on", "soda", "plate"), ("on", "chicken", "chicken_bin")),
    ("office", "Move the red block to the Beta desk.", "Correction: the blue block, from the Beta desk to the Alpha desk.",
     ("on", "blue_block", "alpha_desk"), ("on", "red_block", "alpha_desk")),
])
def test_the_place_picks_the_thing(world, first, then, fact, kept):
    replies, facts = _after(world, first, then, 2.0 if world == "office" else 1.0)
    assert replies == ["OK."]
    assert fact in facts and kept in facts


@pytest.mark.parametrize("world,first,then,fact", [
    # no editing term: a new instruction's words, not a correction of the thing
    ("office", "Go to the Beta desk.", "the red block from the alpha desk", ("at", "robot", "beta_desk")),
    # the place has no such thing: not read this way
    ("office", "Pick up the blue block.", "no, the red one from the Beta desk", ("holding", "robot", "blue_block")),
])
def test_not_a_thing_and_its_place(world, first, then, fact):
    replies, facts = _after(world, first, then, 2.0)
    assert fact in facts or not any(r == "OK." for r in replies)
