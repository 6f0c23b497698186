"""A noun of the world taught as a verb (issue 23, item 1): "plate the soda" is a verb "plate" of one thing,
used afterwards of another ("plate the grapes"), while "the plate" stays the plate. Several worlds and personas."""
from __future__ import annotations

from talking import talk as _talk


def test_plate_taught_with_the_soda_plates_the_grapes():
    session, replies = _talk("kitchen", "I'll teach you to plate the soda.", "Pick up the soda.",
                             "Put it on the plate.", "That's it.", "Put the soda in the soda bin.",
                             "Now plate the grapes, please.")
    assert replies[-1] == "OK."
    assert ("on", "grapes", "plate") in session.facts()
    assert "plate(?x)" in session.known.scripts["plate"].render()


def test_a_teenager_desks_a_block_in_the_office():
    session, replies = _talk("office", "ok so lemme show u how to desk the red block", "grab the red block",
                             "put it on the beta desk", "done", "Put the blue block on the Alpha desk.",
                             "desk the blue block")
    assert replies[-1] == "OK."
    assert ("on", "blue_block", "beta_desk") in session.facts()


def test_the_noun_after_a_word_of_a_thing_stays_the_thing():
    session, replies = _talk("kitchen", "Let me show you how to plate the milk.", "Pick up the milk.",
                             "Put it on the plate.", "Done.", "Put the fries on the plate.")
    assert replies[-1] == "OK."
    assert ("on", "fries", "plate") in session.facts()
