"""Corrections in the forms people use that the grammar does not have: a negative command in other words, a
mistake reported in the past tense, a thing named by where it lies."""
from __future__ import annotations

import pytest

from repl.session import Session


def _after(world: str, first: str, then: str) -> tuple[list[str], frozenset]:
    s = Session(world)
    assert s.say(first) == ["OK."]
    s.advance(1.0)
    replies = s.say(then)
    s.run_until_idle(120)
    return replies, s.facts()


@pytest.mark.parametrize("then", ["no need to go to the Beta desk", "you don't need to go to the beta desk",
                                  "there's no need to go to the Beta desk", "don't bother going to the Beta desk"])
def test_a_negative_command_in_other_words_cancels_that_part(then):
    replies, facts = _after("office", "Pick up the red block and go to the Beta desk.", then)
    assert replies == ["OK, I won't go to the Beta desk."]
    assert ("holding", "robot", "red_block") in facts and ("at", "robot", "beta_desk") not in facts


def test_skipping_a_part_said_as_a_gerund_cancels_it():
    replies, facts = _after("office", "Go to the Alpha desk, then pick up the red block.", "skip picking up the red block")
    assert replies == ["OK, I won't pick up the red block."]
    assert ("on", "red_block", "alpha_desk") in facts


@pytest.mark.parametrize("then", ["that should have been the Alpha desk", "I gave you the wrong desk, the Alpha desk",
                                  "sorry, it should be the Alpha desk", "wrong desk, the Alpha desk"])
def test_a_mistake_reported_in_the_past_tense_corrects_the_place(then):
    replies, facts = _after("office", "Put the blue block on the Beta desk.", then)
    assert replies[0] == "OK."
    assert ("on", "blue_block", "alpha_desk") in facts


def test_a_thing_named_by_where_it_lies_corrects_the_thing():
    replies, facts = _after("kitchen", "Pick up the soda.", "no, the milk from the milk bin")
    assert replies[0] == "OK."
    assert ("holding", "robot", "milk") in facts and ("on", "soda", "soda_bin") in facts
