"""A lesson's steps read against what the lesson is about, and the lesson used again with other things (issue 23):
a step that says the lesson's own verb is an example, never a step (it made the script call itself "without
end"); a first step's "it" is the thing the lesson's name said (or, for "a brick", a thing of that kind, which the
parameter stands for); "do the same for X" / "now do that with X" after a lesson; a thing swapped at use is taken
from where it lies. Each lesson is checked by its use, in a state where only the learnt task makes the facts hold."""
from __future__ import annotations

import pytest

from tests.talking import talk


@pytest.mark.parametrize("example", [
    "Like hide the blue brick.",
    "For example, hide the blue brick.",
    "Example: hide the blue block.",
    "e.g. hide the blue brick",
])
def test_a_step_saying_the_lessons_own_verb_is_an_example_not_a_step_that_calls_itself(example):
    session, replies = talk("office", "I will teach you how to hide a brick.", example, "Pick up the blue brick.",
                            "Put it on the Alpha desk.", "That's how you hide a brick.",
                            "Put the red block on the Beta desk.", "Hide the red brick.")
    assert not any("without end" in r for r in replies), replies
    assert [s.render() for s in session.scripts.values() if s.name == "hide"]
    assert ("on", "red_block", "alpha_desk") in session.facts()


def test_an_example_said_in_the_line_of_a_lesson_said_at_once_is_no_step_either():
    session, replies = talk("office", "When I say hide a brick, I mean pick up the blue brick and put it on the "
                            "Alpha desk, like hide the blue brick.", "That's it.",
                            "Put the red block on the Beta desk.", "Hide the red brick.")
    assert not any("without end" in r for r in replies), replies
    assert ("on", "red_block", "alpha_desk") in session.facts()


@pytest.mark.parametrize("world, lines, use, fact, not_fact", [
    ("office", ["I will teach you how to relocate the red block.", "Pick it up.", "Put it on the Beta desk.",
                "That is how you relocate the red block."],
     ["Put the blue block on the Alpha desk.", "Relocate the blue block."],
     ("on", "blue_block", "beta_desk"), ("on", "blue_block", "alpha_desk")),
    ("office", ["ok ill teach u how to hide a brick", "grab it", "then put it on the beta desk", "thats it"],
     ["Put the blue block on the Alpha desk.", "hide the blue brick"],
     ("on", "blue_block", "beta_desk"), ("on", "blue_block", "alpha_desk")),
    ("blocks", ["Let me show you how to stash the red box.", "Grab it.", "Now put it on the blue table.",
                "That's how you stash the red box."],
     ["Stash the yellow arch block."],
     ("on", "yellow_arch_block", "blue_table"), ("on", "yellow_arch_block", "white_table")),
])
def test_a_first_steps_it_is_the_thing_the_lesson_is_about(world, lines, use, fact, not_fact):
    session, replies = talk(world, *lines, *use)
    assert not any("What do you mean by 'it'" in r for r in replies), replies
    assert fact in session.facts() and not_fact not in session.facts(), replies


@pytest.mark.parametrize("again", [
    "Great. Now do the same for the yellow arch block.",
    "Now do that with the yellow arch block.",
    "ok now the same thing with the yellow arch block please",
    "do the same with the yellow arch block",
    "Same for the yellow arch block, thanks.",
])
def test_the_lesson_just_taught_is_done_again_with_another_thing(again):
    session, replies = talk("blocks", "Okay so here's how you shelve a box, it's really easy.", "Pick up the red box.",
                            "And then you put it on the blue table.", "That's how you shelve a box!", again)
    assert ("on", "yellow_arch_block", "blue_table") in session.facts(), replies
    assert ("on", "yellow_arch_block", "white_table") not in session.facts()


def test_again_with_another_thing_after_a_route_lesson_in_the_office():
    session, replies = talk("office", "Let me show you how to park a block.", "Pick up the red block.",
                            "Put it on the Beta desk.", "That's how you park a block.",
                            "Now do the same for the blue block.")
    assert ("on", "blue_block", "beta_desk") in session.facts(), replies


@pytest.mark.parametrize("use", [
    "Serve a drink, but use the milk this time.",
    "Now serve a drink, but with the milk instead of the orange juice.",
])
def test_a_thing_swapped_at_use_is_taken_from_where_it_lies(use):
    session, replies = talk("kitchen", "Watch carefully now, I'm going to show you how to serve a drink.",
                            "First I pick up the orange juice from the orange juice bin.",
                            "Now I set it down on the plate.", "That's a drink served.", use)
    assert ("on", "milk", "plate") in session.facts(), replies
    assert ("on", "milk", "milk_bin") not in session.facts()


@pytest.mark.parametrize("world, lines, use, fact, not_fact", [
    ("blocks", ["i will teach you how to put a block to sleep", "pick up the orange star block",
                "and put it on the white table", "ok done"],
     ["put the green crate to sleep"], ("on", "green_box", "white_table"), ("on", "green_box", "blue_table")),
    ("office", ["Let me show you how to tuck a block away.", "Grab the red block.", "Put it on the Beta desk.",
                "That's how you tuck a block away."],
     ["Put the blue block on the Alpha desk.", "Could you tuck the blue brick away, please?"],
     ("on", "blue_block", "beta_desk"), ("on", "blue_block", "alpha_desk")),
    ("blocks", ["ok so im gonna teach you how to send a box to bed", "pick up the red box", "put it on the blue table",
                "thats how you send a box to bed"],
     ["now send the green triangle block to bed"],
     ("on", "green_triangle_block", "blue_table"), ("on", "green_triangle_block", "white_table")),
])
def test_a_thing_said_inside_the_lessons_name_is_its_parameter(world, lines, use, fact, not_fact):
    session, replies = talk(world, *lines, *use)
    assert fact in session.facts() and not_fact not in session.facts(), replies


@pytest.mark.parametrize("use", ["do 2 bunny hops", "bunny hop twice", "do a bunny hop twice please",
                                 "Do the bunny hop two times.", "two bunny hops please"])
def test_a_count_with_a_task_taught_with_no_things_does_it_that_many_times(use):
    session, replies = talk("map", "watch!! this is a bunny hop", "go 2 squares up", "and then 1 square to the right",
                            "thats a bunny hop!!", "Go to the bridge.", use)
    assert ("cell", "robot", "6", "3") in session.facts(), replies


def test_a_count_repeats_a_route_lesson_in_the_building_and_is_said_back_once():
    session, replies = talk("building", "Let me show you how to do the rounds.", "Go to the kitchen doorway.",
                            "Then go to the lounge doorway.", "That's how you do the rounds.", "Go to the front door.",
                            "Do the rounds twice, please.")
    assert ("at", "robot", "lounge_doorway") in session.facts(), replies
    assert "I don't" not in replies[-1]


@pytest.mark.parametrize("where", ["On the Beta desk, please.", "on the beta table", "No, on the Beta desk."])
def test_a_place_said_after_put_it_down_is_where_it_goes_in_a_lesson(where):
    session, replies = talk("office", "I will teach you how to stow a block.", "Pick up the red block.", "Put it down.",
                            where, "That's how you stow a block.", "Put the blue block on the Alpha desk.",
                            "Please stow the blue block.")
    assert ("on", "blue_block", "beta_desk") in session.facts(), replies
    assert not any("fits what you asked" in r for r in replies)


def test_a_place_said_after_put_it_down_is_where_it_goes_outside_a_lesson_too():
    session, replies = talk("blocks", "Pick up the red box.", "Set it down.", "On the blue table.")
    assert ("on", "red_box", "blue_table") in session.facts(), replies


@pytest.mark.parametrize("use", [
    "Go on and service the bolt, but use the hammer for the whack this time.",
    "Service the bolt, but use the hammer for the whack just this time.",
    "service the bolt but use the hammer for the whack for once",
])
def test_when_a_change_holds_said_after_it_is_no_thing_of_the_change(use):
    session, replies = talk("tools", "I'll teach you how to service the bolt.", "You give it a good whack with the mallet,",
                            "then you loosen it with the wrench,", "and then you give it a turn with the screwdriver.",
                            "That's how you service the bolt.", use)
    assert ("hit", "bolt", "hammer") in session.facts(), replies
