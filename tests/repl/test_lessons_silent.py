"""Lessons that answered "OK." to every line and learnt something else (tests/repl/lessons_silent.toml, in other
wordings than the development sets): each is taught, the world put back, the lesson used, and the facts only the
learned task makes are checked. Then what a person would notice of the rules behind them: the script learnt, the
reply to a use said in part."""
from __future__ import annotations

import pytest

from nlu import understand
from repl.session import Session
from planner.scripts import Call


def _taught(world: str, lines: list[str]) -> Session:
    s = Session(world)
    for line in lines:
        s.say(line)
        s.run_until_idle(400)
    return s


def test_a_bare_move_in_a_lesson_is_a_step_of_its_own_and_undoes_nothing():
    s = _taught("map", ["Let me show you how to make an L.", "Go north 2.", "East 1."])
    assert ("cell", "robot", "1", "2") in s.facts()  # the move north was not taken back
    s.say("That's it.")
    assert [c.name for c in s.scripts["makeAnL"].steps] == ["move", "move"]


def test_a_bare_move_flagged_as_a_correction_still_corrects():
    s = _taught("map", ["Let me show you how to make an L.", "Go north 2.", "No, north 3.", "That's it."])
    assert s.scripts["makeAnL"].steps == (Call("move", ("up", "3")),)


def test_a_fragment_with_no_word_ordering_it_still_corrects_the_step():
    s = _taught("kitchen", ["To fix a drink, first put the milk on the plate.", "No, the soda.", "That's it."])
    assert [c.args for c in s.scripts["fixADrink"].steps if c.name == "placeObject"] == [("soda", "plate")]


def test_a_correction_reaches_the_thing_said_by_it_in_the_same_line():
    s = _taught("tools", ["\"Knock it\" means you grab the hammer and you hit the bolt with it.",
                          "Sorry, not the hammer, the mallet.", "That's it."])
    steps = s.scripts["knockIt"].steps
    assert Call("graspObject", ("mallet",)) in steps and Call("hitWith", ("bolt", "mallet")) in steps
    assert all("hammer" not in c.args for c in steps)


@pytest.mark.parametrize("said", ["pick up the blue block, oops, not the blue block, I meant the red block",
                                  "grab the blue block no not that one I meant the red block"])
def test_not_a_i_meant_b_means_b(said):
    s = Session("office")
    reading = understand(said, s.lexicon, s.context)
    assert reading.resolved is not None and [a.symbol for a in reading.resolved.args] == ["red_block"]


def test_a_doorway_taught_follows_the_room_and_is_said_as_its_doorway():
    s = _taught("building", ["Here's how you air out the kitchen.", "Go to the kitchen doorway.",
                             "Then go into the kitchen.", "That's it."])
    assert s.scripts["airOut"].steps == (Call("goTo", ("?x_doorway",)), Call("goTo", ("?x",)))
    s.say("Air out the lounge.")
    s.run_until_idle(400)
    assert ("at", "robot", "lounge") in s.facts()


@pytest.mark.parametrize("use", ["Get the mallet ready.", "Could you get the pliers ready for me?"])
def test_a_use_with_a_word_of_a_taught_phrase_left_out_is_not_done_as_something_else(use):
    s = _taught("tools", ["I'll teach you to get the hammer ready.", "Pick up the hammer and raise your arm.",
                          "That's it."])
    s.say("Put the hammer on the workbench.")
    s.run_until_idle(400)
    replies = s.say(use)
    assert replies and replies[0] != "OK." and "get the hammer ready" in replies[0]
    s.run_until_idle(400)
    assert not any(f[:2] == ("holding", "robot") for f in s.facts())


def test_the_other_place_used_with_the_lessons_own_argument_does_the_lesson_again():
    s = _taught("office", ["Let me show you how to stock the Alpha desk.", "Take the blue block from the Beta desk.",
                           "Put it on the Alpha desk.", "Go back to the Beta desk.", "Done.",
                           "Put the blue block on the Beta desk."])
    s.say("Stock the Alpha desk.")
    s.run_until_idle(400)
    assert {("on", "blue_block", "alpha_desk"), ("on", "red_block", "alpha_desk"), ("at", "robot", "beta_desk")} \
        <= s.facts()


def test_go_back_in_a_lesson_is_a_step_and_go_back_a_step_still_takes_one_back():
    s = _taught("map", ["Let me show you how to do a there and back.", "Go to the lake.", "Go to the city."])
    assert s.say("Go back.") == ["OK."]
    s.run_until_idle(400)
    assert ("at", "robot", "lake") in s.facts()
    assert s.say("Go back a step.")[0].startswith("OK, I took back that step")


def test_go_back_with_nowhere_to_go_back_to_asks():
    s = _taught("map", ["Let me show you how to do a there and back.", "Go to the lake."])
    assert s.say("Then head back.") == ["Where should I go?"]
