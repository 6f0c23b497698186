"""A taught script's thing bound by how it lay at teaching (issue 23, item 4): the one thing that lay on a place
the lesson's name said is, at use, the thing lying on the place said then ("tidy the Alpha desk" took the red
block; "tidy the Beta desk" takes the block on the Beta desk). Other wordings and worlds than the sets."""
from __future__ import annotations

from talking import talk as _talk


def test_the_block_on_the_desk_said_at_use_is_the_one_moved():
    session, replies = _talk("office", "I will teach you how to tidy the Alpha desk.", "Pick up the red block.",
                             "Go to the Beta desk.", "Put it down.", "That's how you tidy the Alpha desk.",
                             "Put the blue block on the Alpha desk.", "Put the red block on the Beta desk.",
                             "Tidy the Alpha desk.")
    assert replies[-1] == "OK."
    assert ("on", "blue_block", "beta_desk") in session.facts()


def test_a_chatty_lesson_in_the_kitchen_takes_the_food_of_the_bin_said():
    session, replies = _talk("kitchen", "Oh, let me show you how to empty the soda bin, dear.",
                             "You just pick up the soda.", "And that's it!", "Put the soda in the soda bin.",
                             "Now could you empty the milk bin?")
    assert replies[-1] == "OK."
    assert ("holding", "robot", "milk") in session.facts()


def test_said_back_as_what_lies_on_it():
    _, replies = _talk("office", "Let me show you how to clear off the Beta desk.", "Grab the blue block.",
                       "Put it on the Alpha desk.", "Done.", "What have I taught you?")
    assert "pick up what lies on it" in replies[-1]


def test_nothing_on_the_place_at_use_is_said_before_ok():
    session, replies = _talk("office", "I'll teach you to tidy the Alpha desk.", "Pick up the red block.",
                             "Put it on the Beta desk.", "That's it.", "Put the red block on the Beta desk.",
                             "Tidy the Alpha desk.")
    assert "nothing lies on the alpha desk" in replies[-1].lower()
    assert "OK." not in replies[-1:]
    assert ("on", "red_block", "beta_desk") in session.facts()


def test_where_several_things_lay_the_lessons_thing_stays_the_one_taken():
    session, replies = _talk("blocks", "I'll teach you how to clear the white table.", "Pick up the red box.",
                             "Put it on the blue table.", "That's how you clear the white table.",
                             "Put the red box on the white table.", "Clear the blue table.")
    assert replies[-1] == "OK."
    assert ("on", "red_box", "blue_table") in session.facts()


def test_a_place_in_the_room_named_is_that_room_s_place_of_its_kind_else_the_room():
    session, replies = _talk("building", "Let me show you how to check on the kitchen.", "Go to the kitchen doorway.",
                             "Then go over to the kitchen table.", "That's it.", "Go to the lounge.",
                             "Check on the kitchen.")
    assert replies[-1] == "OK."
    assert ("at", "robot", "kitchen_table") in session.facts()
    session, replies = _talk("building", "i teach u to air out the lounge", "go to the sofa", "done",
                             "Go to the kitchen.", "Air out the office.")
    assert replies[-1] == "OK."
    assert ("at", "robot", "office") in session.facts()


def test_a_thing_the_steps_bring_to_the_place_named_is_no_thing_lying_on_it():
    session, replies = _talk("office", "Here's how you stack up the Beta desk: put the red block on the Beta desk, "
                             "then put the blue block on the Beta desk.", "Done.",
                             "Put the red block on the Beta desk.", "Stack up the Alpha desk.")
    assert replies[-1] == "OK."
    assert ("on", "blue_block", "alpha_desk") in session.facts()
