"""A taught verb used with other or more things than its lesson named (issue 23, item 4): a thing said at use that
the name did not have stands for the constant of its kind in the steps; the parts of a taught phrase joined by
"and", "for", "to", "at" become its parameters; a taught verb under a built-in's word ("swap", "serve") is the
taught one when used of things. Other wordings and worlds than the development sets."""
from __future__ import annotations

from talking import talk as _talk


def test_a_thing_said_at_use_stands_for_the_thing_the_steps_pick_up():
    session, replies = _talk("office", "I'll teach you how to do a pickup.", "Pick up the blue block.",
                             "Go to the Alpha desk.", "That's it.", "Put the blue block on the Beta desk.",
                             "Do a pickup with the red block.")
    assert replies[-1] == "OK."
    assert ("holding", "robot", "red_block") in session.facts()
    assert ("on", "blue_block", "beta_desk") in session.facts()


def test_a_tool_said_at_use_stands_for_the_tool_the_steps_use():
    session, replies = _talk("tools", "Let me show you how to test the bolt.", "Pick up the wrench.",
                             "Tighten the bolt with it.", "Put the wrench on the workbench.", "Done.",
                             "Test the bolt with the pliers.")
    assert replies[-1] == "OK."
    assert ("tightened", "bolt", "pliers") in session.facts()


def test_a_thing_of_no_kind_the_steps_use_is_refused_before_ok():
    session, replies = _talk("map", "I'll teach you how to do a hop.", "Go north one square.", "That's it.",
                             "Do a hop with the lake.")
    assert replies[-1].startswith("I cannot do a hop with the lake: none of its steps uses a place")
    assert "OK." not in replies[-1:]


def test_two_things_joined_by_and_are_two_parameters():
    session, replies = _talk("blocks", "I will teach you how to trade the red box and the blue box.",
                             "Pick up the red box.", "Put it on the blue table.", "Pick up the blue box.",
                             "Put it on the white table.", "That's how you trade the red box and the blue box.",
                             "Trade the green box and the yellow arch block.")
    assert replies[-1] == "OK."
    facts = session.facts()
    assert ("on", "green_box", "white_table") in facts and ("on", "yellow_arch_block", "blue_table") in facts


def test_a_thing_and_a_place_after_to_are_two_parameters():
    session, replies = _talk("office", "Here's how you shuttle the blue block to the Alpha desk.",
                             "Pick up the blue block.", "Go to the Alpha desk.", "Put it down.", "That's it.",
                             "Put the red block on the Alpha desk.", "Shuttle the red block to the Beta desk.")
    assert replies[-1] == "OK."
    assert ("on", "red_block", "beta_desk") in session.facts()


def test_a_verb_taught_under_a_built_in_word_wins_when_used_of_things():
    session, replies = _talk("kitchen", "Put the grapes on the plate.",
                             "I'll teach you how to switch the grapes for the peaches.",
                             "Put the grapes back in the grapes bin.", "Then put the peaches on the plate.",
                             "That's it.", "Put the cereal on the plate.", "Switch the cereal for the chicken.")
    assert replies[-1] == "OK."
    facts = session.facts()
    assert ("on", "chicken", "plate") in facts and ("on", "cereal", "cereal_bin") in facts


def test_a_meal_is_still_served_and_swapped_by_the_built_in_words():
    session, replies = _talk("kitchen", "I'll teach you how to serve the milk.", "Pick up the milk.",
                             "Put it on the plate.", "That's it.", "Serve the soda.")
    assert replies[-1] == "OK."
    assert ("on", "soda", "plate") in session.facts()
    said = session.say("Serve meal one.")  # a meal named: the built-in reading
    assert said[0] == "OK." and session.readings[-1].resolved.action == "deliver"
