"""A place the world has not, asked about ("I don't know a 'storage closet' here. Where should I put it?"), is
answered like any question the robot asks: the answer fills the slot and the instruction goes ahead."""
from __future__ import annotations

from talking import talk as _talk


def test_where_to_put_it_answered_by_a_desk():
    session, replies = _talk("office", "Put the red block in the storage closet.", "On the Beta desk.")
    assert replies[0].endswith("Where should I put it?")
    assert replies[-1] == "OK."
    assert ("on", "red_block", "beta_desk") in session.facts()


def test_where_to_go_answered_by_a_bare_place_in_another_world():
    session, replies = _talk("blocks", "pls go over to the big shelf", "the blue table")
    assert replies[0].endswith("Where should I go?")
    assert replies[-1] == "OK."
    assert ("at", "robot", "blue_table") in session.facts()


def test_an_answer_that_is_no_place_is_not_taken():
    session, replies = _talk("office", "Put the red block in the storage closet.", "The blue block.")
    assert "OK." not in replies[-1:]
    assert ("on", "red_block", "alpha_desk") in session.facts()
