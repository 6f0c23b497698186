"""Short answers with words around them answer the robot's open question; a thing-typed fragment corrects a
thing, never a place that carries the same word; and small forms: "goto", "proceed to"."""
from __future__ import annotations

import pytest

from repl.session import Session


@pytest.mark.parametrize("world,first,answer,fact", [
    ("office", "Pick up the block, please.", "The first one, love.", ("holding", "robot", "red_block")),
    ("office", "Pick up the block, please.", "The second one, dear.", ("holding", "robot", "blue_block")),
    ("tools", "fetch the tool", "hmm, the last one I guess", ("holding", "robot", "mallet")),
    ("building", "Go to the doorway.", "number three please", ("at", "robot", "office_doorway")),  # listed nearest first
    ("kitchen", "go over to the bin", "soda", ("at", "robot", "soda_bin")),
    ("blocks", "Go to the table.", "Oh, the blue one, obviously, sorry", ("at", "robot", "blue_table")),
])
def test_a_short_answer_with_words_around_it_answers_the_question(world, first, answer, fact):
    s = Session(world)
    assert s.say(first)[0].startswith("Which")
    assert s.say(answer) == ["OK."]
    s.run_until_idle(120)
    assert fact in s.facts()


def test_an_order_with_words_around_it_and_no_question_picks_nothing():
    s = Session("office")
    assert s.say("the second one, dear") != ["OK."]


@pytest.mark.parametrize("fragment", ["actually, the juice", "no, the orange juice", "sorry, juice"])
def test_a_thing_fragment_corrects_the_thing_of_a_sequence(fragment):
    s = Session("kitchen")
    assert s.say("take the milk from the milk bin, then put it on the plate, then go to the cereal bin") == ["OK."]
    s.advance(3)
    assert s.say(fragment) == ["OK."]
    s.run_until_idle(120)
    facts = s.facts()
    assert ("on", "orange_juice", "plate") in facts and ("on", "milk", "orange_juice_bin") not in facts
    assert ("at", "robot", "cereal_bin") in facts


def test_a_place_fragment_still_corrects_the_place():
    s = Session("kitchen")
    assert s.say("put the milk on the plate") == ["OK."]
    s.advance(1)
    assert s.say("actually, the juice bin") == ["OK."]
    s.run_until_idle(120)
    assert ("at", "robot", "orange_juice_bin") in s.facts() and ("on", "milk", "plate") not in s.facts()


@pytest.mark.parametrize("world,line,fact", [
    ("office", "goto the beta desk", ("at", "robot", "beta_desk")),
    ("building", "You'll proceed to the lab now.", ("at", "robot", "lab")),
    ("map", "please proceed to the lake", ("at", "robot", "lake")),
])
def test_small_forms(world, line, fact):
    s = Session(world)
    assert s.say(line) == ["OK."]
    s.run_until_idle(120)
    assert fact in s.facts()
