"""Navigation as remote commanders say it (issue 25), in the building: the robot's own "Which doorway ...?" and
"which way out?" answered by how the doorways lie; landmarks picked by the room they stand in; routes said as
"keep going until X", "go two doors down", "go past the first doorway and stop at the second"; "no, the next
one" after a doorway named; going back the way it came; a picture of a place it cannot see. Checked by the
replies and the world's facts (where the robot is, which room, which way it faces), in several personas."""
from __future__ import annotations

import pytest

from nlu.route_forms import plain_route
from tests.talking import said_meanwhile, talk


def _in(facts) -> str | None:
    return next((f[2] for f in facts if f[:2] == ("in", "robot")), None)


def _at(facts) -> str | None:
    return next((f[2] for f in facts if f[:2] == ("at", "robot")), None)


def _facing(facts) -> str | None:
    return next((f[2] for f in facts if f[:2] == ("facing", "robot")), None)


@pytest.mark.parametrize("lines,at,room", [
    (["Go through the doorway.", "The one on the right."], None, "lab"),  # commander
    (["go to the doorway", "um the one on the left pls"], "kitchen_doorway", "hallway"),  # teenager
    (["Go to the doorway, please.", "The nearer one, dear."], "kitchen_doorway", "hallway"),  # elderly
    (["Go to the doorway.", "The second one."], "lab_doorway", "hallway"),  # engineer: nearest first, so along
    (["Leave the room.", "The one on the left."], None, "kitchen"),  # the robot's "which way out?"
    (["Get out of here.", "the second"], None, "lab"),
    (["Exit the hallway, please.", "The lounge doorway."], None, "lounge"),  # by name, as before
])
def test_the_robots_own_question_about_doorways_is_answered_by_how_they_lie(lines, at, room) -> None:
    s, replies = talk("building", *lines)
    assert "OK." in replies[1:], replies
    assert _in(s.facts()) == room and (at is None or _at(s.facts()) == at), (replies, s.facts())


def test_the_doorways_offered_are_listed_nearest_first() -> None:
    _, replies = talk("building", "Go to the doorway.")
    assert replies[0] == ("Which doorway do you mean: the kitchen doorway, the lab doorway, the office doorway or "
                          "the lounge doorway?")


@pytest.mark.parametrize("line,at,room", [
    ("Go to the table in the kitchen, please.", "kitchen_table", "kitchen"),  # elderly
    ("Go to calendar in the office.", "calendar", "office"),  # non-native: no article
    ("Go to the chair in the office.", "office_chair", "office"),  # engineer
    ("Navigate to the plant past the kitchen doorway.", "plant", "kitchen"),
    ("Go over to the plant, the one past the doorway.", "plant", "kitchen"),  # chatty: said again as "the one"
    ("go check out the filing cabinet in the lab", "filing_cabinet", "lab"),  # teenager: its name said whole
])
def test_a_landmark_is_picked_by_the_room_it_stands_in(line: str, at: str, room: str) -> None:
    s, replies = talk("building", line)
    assert replies[0] == "OK." and _at(s.facts()) == at and _in(s.facts()) == room, (replies, s.facts())


@pytest.mark.parametrize("line,says", [
    ("Go to the calendar in the lab.", "I don't see a calendar in the lab. The calendar is in the office."),
    ("go to the chair in the kitchen", "I don't see a chair in the kitchen. The office chair is in the office."),
])
def test_a_landmark_not_in_the_room_said_is_said_so_and_nothing_is_done(line: str, says: str) -> None:
    s, replies = talk("building", line)
    assert replies == [says] and _in(s.facts()) == "hallway" and _facing(s.facts()) == "east"


@pytest.mark.parametrize("line,at", [
    ("Keep going until the lab doorway.", "lab_doorway"),  # commander
    ("Keep driving till you get to the office door.", "office_doorway"),  # elderly: "door" for the doorway
    ("Move forward until you reach the exit sign.", "exit_sign"),  # nurse
    ("ok robot, continue straight ahead till you reach the front door, please", "front_door"),  # chatty
    ("carry on down the hall until you hit the cone", "cone"),  # teenager
    ("Go two doors down.", "lab_doorway"),  # commander
    ("Go three doors down the hall.", "office_doorway"),  # non-native
    ("Go past the first doorway and stop at the second.", "lab_doorway"),
    ("Drive on past the first door, and then stop at the second one, okay?", "lab_doorway"),
    ("go past the first door and stop at the next one", "lab_doorway"),
    ("just keep goin till the cone", "cone"),  # teenager, a word cut short
    ("Proceed down the corridor until you reach the lounge doorway, then stop.", "lounge_doorway"),  # engineer
    ("Go down the hall two doors, dear.", "lab_doorway"),  # elderly
    ("Pass the first doorway on the left and stop at the second one.", "office_doorway"),  # nurse: on a side
    ("Go to the lab's doorway.", "lab_doorway"),  # a room's door said by its room
    ("Go to door of the office.", "office_doorway"),  # non-native
    ("Go to the far end of the hallway.", "hallway_end"),
])
def test_routes_said_by_where_to_stop_go_there(line: str, at: str) -> None:
    s, replies = talk("building", line)
    assert replies[0] == "OK." and _at(s.facts()) == at, (replies, s.facts())


def test_going_on_until_told_is_no_place() -> None:
    assert plain_route("keep going until I say stop", True) is None
    assert plain_route("go past the second door and stop at the first", True) is None  # passed it already


@pytest.mark.parametrize("line,facing", [
    ("head down to the end of the hall then hang a right", "south"),  # teenager
    ("Go to the end of the corridor and take a left.", "north"),  # commander
])
def test_the_end_of_the_hall_then_a_turn(line: str, facing: str) -> None:
    s, replies = talk("building", line)
    assert replies[0] == "OK." and _at(s.facts()) == "hallway_end" and _facing(s.facts()) == facing, replies


@pytest.mark.parametrize("first,second,at", [
    ("go to the kitchen doorway", "nah the next one", "lab_doorway"),  # teenager
    ("Go to the nearest doorway.", "No, the next one after that.", "lab_doorway"),  # nurse
    ("Go to the kitchen doorway.", "No, the other door.", "lab_doorway"),  # commander
    ("Go to the kitchen doorway.", "Oh sorry, I meant the one after it.", "lab_doorway"),  # chatty
])
def test_the_next_or_other_doorway_corrects_one_named(first: str, second: str, at: str) -> None:
    replies, facts = said_meanwhile("building", [first, second])
    assert replies[0] == "OK." and _at(facts) == at, (replies, facts)


@pytest.mark.parametrize("lines,at,facing", [
    (["Go to the exit sign.", "Go back the way you came."], None, "west"),  # commander
    (["Move forward three metres.", "Now turn around and go back to where you started."], None, "west"),  # elderly
    (["go to the kitchen table", "go to the lab", "retrace your steps"], "kitchen_table", None),  # teenager
    (["go to the cone", "ok head back the way u came"], None, "west"),  # teenager
])
def test_going_back_the_way_it_came_goes_to_where_the_last_task_began(lines, at, facing) -> None:
    s, replies = talk("building", *lines)
    assert replies[-1] == "OK.", replies  # nothing said skipped: the way back was the whole line
    facts = s.facts()
    assert at is None or _at(facts) == at, facts
    assert facing is None or (_facing(facts) == facing and _in(facts) == "hallway" and _at(facts) is None), facts
    if at is None:
        x, y, _ = s.world.robot_body.position.x, s.world.robot_body.position.y, 0
        assert abs(x + 8.0) < 0.6 and abs(y) < 0.6, (x, y)  # back at its start, x -8, y 0


def test_a_picture_of_a_place_out_of_sight_is_said_so_never_ok() -> None:
    s, replies = talk("building", "Take a picture of the shovel.")
    assert replies == ["I can't see the shovel from here: it is in the lounge, and I am in the hallway."]
    assert _facing(s.facts()) == "east"


def test_a_picture_of_a_place_off_to_one_side_turns_to_it_first() -> None:
    s, replies = talk("building", "Turn right.", "take a picture of the exit sign please")
    assert replies[1] == "OK.", replies
    assert any(e.kind == "reply" and e.text.startswith("I took a picture. I see ") and "exit sign" in e.text
               for e in s.log), [e.text for e in s.log]


def test_through_the_second_door_down_and_back_out_into_the_hallway() -> None:
    s, replies = talk("building", "Go through the second door down.")
    assert replies[0] == "OK." and _in(s.facts()) == "lab", replies
    s, replies = talk("building", "Pop into the lab for me.", "Lovely, now pop back out into the hallway.")
    assert replies == ["OK.", "OK."] and _in(s.facts()) == "hallway", replies


@pytest.mark.parametrize("line,facing,room", [
    ("make a U-turn", "west", "hallway"),  # commander
    ("pull a u turn pls", "west", "hallway"),  # teenager
    ("Look over to your right, please.", "south", "hallway"),  # elderly
    ("look behind you", "west", "hallway"),
    ("Step in the lab.", None, "lab"),  # non-native
    ("Please enter into the kitchen.", None, "kitchen"),
    ("Go to the lounge, find the sofa and then turn to face south.", "south", "lounge"),  # nurse
    ("Drive forward two metres. Turn left. Forward two metres.", "north", "kitchen"),  # engineer: "forward 2 m"
])
def test_everyday_commander_words_are_read_as_the_motion_they_mean(line: str, facing: str | None, room: str) -> None:
    s, replies = talk("building", line)
    assert replies[0] == "OK." and _in(s.facts()) == room, (replies, s.facts())
    assert facing is None or _facing(s.facts()) == facing, s.facts()


@pytest.mark.parametrize("first,second,facing", [
    ("Turn right.", "No, other way, other way!", "north"),  # said twice for urgency: once
    ("turn left", "wait wait, the other way", "south"),
])
def test_a_correction_said_twice_is_one_correction(first: str, second: str, facing: str) -> None:
    replies, facts = said_meanwhile("building", [first, second], wait=0.3)
    assert replies[0] == "OK." and _facing(facts) == facing, (replies, facts)


@pytest.mark.parametrize("lines", [
    ["Go to the lounge doorway.", "Stop.", "nvm, carry on"],  # teenager
    ["Go to the lounge doorway.", "Stop there a moment.", "Okay, go ahead then."],  # chatty
])
def test_going_on_after_a_stop_however_it_is_said(lines: list[str]) -> None:
    replies, facts = said_meanwhile("building", lines, wait=1.5)
    assert replies[0].startswith("OK, going on with") and _at(facts) == "lounge_doorway", (replies, facts)


def test_an_amount_said_again_in_another_unit_replaces_the_one_said() -> None:
    s = said_meanwhile("building", ["Drive forward three feet.", "3 metres, not feet."], wait=0.5)
    replies, facts = s
    assert replies == ["OK."], replies


def test_said_while_a_drive_is_under_way_a_relation_counts_from_where_it_ends() -> None:
    s, replies = talk("building", "Go forward six metres.")  # from x -8 to x -2: past the kitchen doorway
    replies = s.say("Take the next doorway on your left.")
    s.run_until_idle(200)
    assert replies[0] == "OK." and _in(s.facts()) == "office", (replies, s.facts())


def test_leave_the_room_said_on_the_way_is_the_room_it_is_going_to() -> None:
    s = talk("building")[0]
    s.say("Head into the lab.")
    replies = s.say("Then leave the room.")
    s.run_until_idle(200)
    assert replies[0].startswith("OK") and _in(s.facts()) == "hallway", (replies, s.facts())
