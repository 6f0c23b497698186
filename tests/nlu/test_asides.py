"""Words no slot of the instruction needs are skipped (and listed by :why), not asked about: vocatives,
interjections, manner; an unknown word where a thing must be named is still asked about."""
from __future__ import annotations

import pytest

from nlu import understand
from repl.session import Session


@pytest.fixture(scope="module")
def kitchen():
    return Session("kitchen").lexicon


@pytest.mark.parametrize("text, skipped", [
    ("OK sweetie, pick up the milk.", "sweetie"),
    ("Be a dear and pick up the milk.", "be a dear and"),
    ("Harold, pick up the milk.", "harold"),        # a name between commas, not in any table
    ("Pick up the milk, Bartholomew.", "bartholomew"),
    ("Oops-a-daisy, pick up the milk.", "oops a daisy"),
    ("Wheeeeee, pick up the milk!", "whee"),           # drawn out, not taken for "where"
    ("Pick up the milk nice and easy.", "easy"),    # not taken for "east"
    ("Pick up the milk good and slow.", "slow"),
    ("Pick up the milk gingerly.", "gingerly"),     # English knows it only as an adverb
    ("Please, friend, you pick up the milk.", "you"),
])
def test_a_word_no_slot_needs_is_skipped(kitchen, text, skipped):
    r = understand(text, kitchen)
    assert r.problem is None, r.problem
    assert str(r.resolved) == "graspObject(milk)" or r.resolved.action == "graspObject"
    assert skipped in r.skipped


@pytest.mark.parametrize("text, reply", [
    ("Pick up the sprocket.", "I don't know a 'sprocket' here. What should I pick up?"),
    # left out, it leaves several bins (the one milk: tests/nlu/test_skipping.py)
    ("Put the milk in the shiny bin.", "I don't know the word 'shiny'."),
    ("Put the milk on the sprocket, dear.", "I don't know a 'sprocket' here. Where should I put it?"),
])
def test_an_unknown_word_where_a_thing_is_named_is_still_asked_about(kitchen, text, reply):
    r = understand(text, kitchen)
    assert r.problem is not None and r.problem.reply == reply


def test_a_name_alone_is_not_skipped_without_an_instruction(kitchen):
    r = understand("Harold.", kitchen)
    assert "harold" not in r.skipped


def test_a_place_named_for_its_food_and_in_into_inside_as_on(kitchen):
    for text in ("Put the cereal in the cereal bin.", "Drop the fries into the fries bin.",
                 "Go to the peanut butter bin."):
        r = understand(text, kitchen)
        assert r.problem is None, text
        assert r.resolved.args[-1].symbol.endswith("_bin"), text


@pytest.mark.parametrize("text", ["Pick up each block.", "Grab both blocks.", "pick up all of the blocks"])
def test_taking_hold_of_several_asks_which_one_rather_than_sink_the_line(text):
    r = understand(text, Session("office").lexicon)
    assert r.problem is not None and r.problem.reply.startswith("Which block do you mean"), r.problem


@pytest.mark.parametrize("text", ["Put every block on the Alpha desk.", "put both blocks on the alpha desk please",
                                  "Could you move all the blocks to the Alpha desk?", "put all of the bricks on the alpha desk",
                                  "Put everything on the Alpha desk.", "put the red and blue blocks on the alpha desk"])
def test_a_quantified_put_is_each_thing_in_turn(text):
    r = understand(text, Session("office").lexicon)
    assert r.problem is None, r.problem
    assert [(s.action, s.args[0].symbol, s.args[-1].symbol) for s in r.steps] == \
        [("placeObject", "red_block", "alpha_desk"), ("placeObject", "blue_block", "alpha_desk")]


@pytest.mark.parametrize(("text", "reply"), [("Put the three blocks on the Beta desk.", "I see 2 blocks, not 3"),
                                             ("Move all the blocks from the Beta desk to the Alpha desk.", "There are no blocks on the Beta desk.")])
def test_a_count_the_world_does_not_bear_out_is_said(text, reply):
    s = Session("office")
    s.say("Put the blue block on the Alpha desk.")
    s.run_until_idle(120)
    assert s.say(text)[0].startswith(reply)
