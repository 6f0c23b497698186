"""Where to go said the everyday way (issue 25): "go down to", "pop over to", "pop into", "stand by", "have a look
at"; wrapped in "I wonder if you could ..." or "..., there's a good robot"; "stop there a moment" then "sorry, my
mistake, go on then"; "make a photo"; "leave the room" where there is no one way out; facing a place by its
bearing; "the other way" after a picture. Checked by the reply and where the robot ends up."""
from __future__ import annotations

import math

import pytest

from tests.repl.test_motion_forms import run


def facts(s) -> set:
    return set(s.facts())


@pytest.mark.parametrize("said,fact", [
    ("Go down to the end of the hallway.", ("at", "robot", "hallway_end")),  # elderly
    ("yo pop over to the lounge", ("in", "robot", "lounge")),  # teenager
    ("Please you pop into the kitchen.", ("in", "robot", "kitchen")),  # non-native
    ("Could you go and stand by the blue sofa?", ("at", "robot", "sofa")),  # nurse
    ("Stand under the exit sign.", ("at", "robot", "exit_sign")),  # commander
    ("Oh, I wonder if you could nip over to the office chair, there's a good robot.", ("at", "robot", "office_chair")),
    ("Head on over to the front door, would you?", ("at", "robot", "front_door")),  # chatty
    ("Enter the lab.", ("in", "robot", "lab")),  # engineer
    ("First pop into the kitchen, and then go and have a look at the potted plant.", ("at", "robot", "plant")),
])
def test_everyday_ways_of_saying_where_to_go(said: str, fact: tuple) -> None:
    s, replies = run([said])
    assert replies[0][0] == "OK."
    assert fact in facts(s)


@pytest.mark.parametrize("stop,go_on", [
    ("Stop there a moment.", "All right, carry on."),
    ("hold up a sec", "my bad, keep going"),
    ("Ooh, stop, stop!", "Sorry, my mistake, go on then."),
    ("pause there for a minute please", "false alarm, continue"),
])
def test_a_stop_for_a_moment_then_going_on(stop: str, go_on: str) -> None:
    s, replies = run(["Go down to the end of the hallway.", "2", stop, "1", go_on])
    assert replies[1] == ["OK."]
    assert replies[2] == ["OK, going on with go to the hallway end."]
    assert ("at", "robot", "hallway_end") in facts(s)


@pytest.mark.parametrize("said", ["No rush, take your time.", "take your time", "there's no hurry"])
def test_not_hurrying_the_robot_is_talk(said: str) -> None:
    s, replies = run(["Go to the front door.", "2", said])
    assert replies[1] == ["Mm-hm."]
    assert ("at", "robot", "front_door") in facts(s)


@pytest.mark.parametrize("said", ["Please make a photo of the exit sign.", "make a picture", "snap a pic"])
def test_a_photo_made_is_a_picture_taken(said: str) -> None:
    s, replies = run([said])
    assert replies[0] == ["OK."]
    assert any(e.kind == "reply" and e.text.startswith("I took a picture. I see ") for e in s.log)


@pytest.mark.parametrize("leave", ["Leave the room.", "exit the room please", "get out of the hallway"])
def test_leaving_where_there_are_several_ways_out_says_so(leave: str) -> None:
    s, replies = run([leave])
    assert replies[0][0].startswith("There is more than one way out of the hallway: which should I go through, "
                                    "the kitchen doorway")
    assert ("in", "robot", "hallway") in facts(s)


def test_leaving_a_room_entered_goes_out_through_its_doorway() -> None:
    s, replies = run(["Enter the office.", "~", "Exit the room."])
    assert replies[1] == ["OK."]
    assert ("in", "robot", "hallway") in facts(s)


@pytest.mark.parametrize("said,bearing", [
    ("Turn to face the kitchen.", 41), ("face the crate", 133), ("look at the shovel", 111),
    ("Could you turn towards the wooden box, please?", 133),
])
def test_facing_a_place_faces_its_bearing(said: str, bearing: int) -> None:
    s, replies = run([said])
    assert replies[0] == ["OK.", f"({_label(said)} is at a bearing of {bearing} degrees.)"]
    h = s.pose()[2]
    assert abs(((90 - math.degrees(h)) % 360) - bearing) < 3


def _label(said: str) -> str:
    return {"kitchen": "The kitchen", "crate": "The wooden crate", "shovel": "The shovel",
            "wooden box": "The wooden crate"}[next(k for k in ("kitchen", "crate", "shovel", "wooden box") if k in said)]


def test_facing_a_place_is_corrected_like_any_facing() -> None:
    s, replies = run(["face the crate", "1", "no, north"])
    assert replies[1] == ["OK."]
    assert ("facing", "robot", "north") in facts(s)


@pytest.mark.parametrize("motion,other,fact", [
    ("turn left", "now the other way", ("facing", "robot", "south")),
    ("Turn right ninety degrees.", "Opposite direction, please.", ("facing", "robot", "north")),
    ("face north", "the other way", ("facing", "robot", "south")),
])
def test_the_other_way_after_a_picture_reverses_the_last_motion(motion: str, other: str, fact: tuple) -> None:
    s, replies = run([motion, "~", "take a picture", "~", other])
    assert replies[2] == ["OK."]
    assert fact in facts(s)


def test_a_place_picked_by_relation_can_be_faced() -> None:
    s, replies = run(["turn to face the door on your right"])
    assert replies[0] == ["OK.", "(The lab doorway is at a bearing of 101 degrees.)",
                          "(I took that as the lab doorway, on my right.)"]
    assert abs(((90 - math.degrees(s.pose()[2])) % 360) - 101) < 3
