"""Going back to the first choice: the last correction is undone, and what it replaced is done ("no, the first
one was right", "go back to what I said before", "revert that", "disregard the amendment"). What must not be read
so: going back in space, or a line said when nothing was corrected."""
from __future__ import annotations

import pytest

from talking import said_meanwhile as _after


BACK = ["no, sorry, the first one was correct after all", "hmm revert that", "Let's go back to what I asked for at first.",
        "scrap the correction", "Disregard my last change.", "ok my first choice was right", "do what I said before",
        "stick with the original", "I was right the first time", "back to the original one please"]


@pytest.mark.parametrize("then", BACK)
def test_a_place_goes_back_to_the_first(then):
    replies, facts = _after("office", ["Go to the Alpha desk.", "wait, the Beta desk", then], 1.5)
    assert replies[0] == "OK."
    assert ("at", "robot", "alpha_desk") in facts


@pytest.mark.parametrize("world,lines,fact,gone", [
    ("map", ["Go to the farm.", "no, the lake", "revert"], ("at", "robot", "farm"), ("at", "robot", "lake")),
    ("tools", ["grab the wrench", "i meant the hammer", "the wrench was right the first time"],
     ("holding", "robot", "wrench"), ("holding", "robot", "hammer")),
    ("kitchen", ["put the grapes on the plate", "no, the fries", "nope, what I said first"],
     ("on", "grapes", "plate"), ("on", "fries", "plate")),
    ("building", ["Go to the lab.", "Amend: go to the lounge.", "ignore the amendment"], ("at", "robot", "lab"),
     ("at", "robot", "lounge")),
])
def test_in_every_world(world, lines, fact, gone):
    replies, facts = _after(world, lines)
    assert replies[0] == "OK."
    assert fact in facts and gone not in facts


def test_the_part_of_a_sequence_goes_back_and_the_rest_stays():
    _, facts = _after("office", ["Go to the Alpha desk and pick up the red block.", "no, the Beta desk",
                                 "sorry, the first one was right"], 0.5)
    assert ("holding", "robot", "red_block") in facts


@pytest.mark.parametrize("world,lines,fact", [
    # nothing corrected: nothing to go back to
    ("office", ["Go to the Alpha desk.", "the first one was right"], ("at", "robot", "alpha_desk")),
    # back in space, not in what was said
    ("office", ["Go to the Alpha desk.", "no, the Beta desk", "then go back to where you were before"],
     ("at", "robot", "beta_desk")),
])
def test_not_going_back_to_the_first(world, lines, fact):
    _, facts = _after(world, lines, 1.5)
    assert fact in facts
