"""Doorways and landmarks said by how they lie from the robot (issue 25): on your left or right, ahead or behind,
the first, second, next or last, the nearest, the one by X; read from the robot's pose when said, corrected like
any slot, and said back so the person knows which was taken. Checked by the reply and where the robot ends up."""
from __future__ import annotations

import pytest

from nlu.relation_words import Relation, find, words_of
from planner.by_relation import _Place, ordered
from tests.repl.test_motion_forms import run

# The building's hallway, seen from its west end facing east (x -8, y 0, heading 0): the kitchen and office
# doorways on the left (north), the lab and lounge doorways on the right (south).
_HALL = [_Place("kitchen_doorway", -6, 1), _Place("office_doorway", 4, 1), _Place("lab_doorway", -3, -1),
         _Place("lounge_doorway", 6, -1)]


def room(s) -> str | None:
    return next((f[2] for f in s.facts() if f[:2] == ("in", "robot")), None)


@pytest.mark.parametrize("relation,pose,first", [
    (Relation("doorway", side="left"), (-8, 0, 0), "kitchen_doorway"),
    (Relation("doorway", side="left", order=2), (-8, 0, 0), "office_doorway"),
    (Relation("doorway", side="right", order=-1), (-8, 0, 0), "lounge_doorway"),
    (Relation("doorway", side="left"), (8, 0, 180), "lounge_doorway"),  # facing west, the south side is the left
    (Relation("doorway", nearest=True), (5, 0, 90), "office_doorway"),
    (Relation("doorway", side="behind"), (0, 0, 0), "lab_doorway"),
    (Relation("doorway", side="ahead"), (0, 0, 0), "office_doorway"),
])
def test_the_order_counts_from_the_robot_along_its_heading(relation: Relation, pose, first: str) -> None:
    picked = ordered(relation, pose, _HALL)
    assert picked and picked[-1 if relation.order == -1 else (relation.order or 1) - 1] == first


@pytest.mark.parametrize("said,relation", [
    ("go through the doorway on your left", Relation("doorway", side="left")),
    ("take the 2nd door on the right hand side", Relation("door", side="right", order=2)),
    ("head for the closest entrance", Relation("entrance", nearest=True)),
    ("go to the left-hand doorway", Relation("doorway", side="left")),
    ("go to the doorway next to the exit sign", Relation("doorway", anchor="exit sign")),
    ("go thru the doorway straight ahead", Relation("doorway", side="ahead")),
])
def test_the_words_of_a_relation_are_read_whatever_the_wording(said: str, relation: Relation) -> None:
    found = find(words_of(said), frozenset({"doorway", "sign"}))
    assert found is not None and found.relation == relation


@pytest.mark.parametrize("said,where", [
    ("Go through the doorway on your left.", "kitchen"),  # commander
    ("could u go thru the door on ur right pls", "lab"),  # teenager
    ("Would you go through the second doorway on your left, dear?", "office"),  # elderly
    ("Please you take second door on right side.", "lounge"),  # non-native
    ("Enter the next doorway on the left.", "kitchen"),  # nurse
    ("Proceed through the last doorway on the right.", "lounge"),  # engineer
    ("Take the next left.", "kitchen"),  # commander: the noun left unsaid
    ("take the second right pls", "lounge"),
    ("Hang a left at the next doorway.", "kitchen"),  # teenager
    ("take a right into the second door please", "lounge"),
])
def test_a_doorway_said_by_side_and_order_is_gone_through(said: str, where: str) -> None:
    s, replies = run([said])
    assert replies[0][0] == "OK."
    assert replies[0][1].startswith("(I took that as the ")
    assert room(s) == where


def test_the_robot_says_which_doorway_it_took_and_where_it_lay() -> None:
    _, replies = run(["Take the second door on the right."])
    assert replies[0] == ["OK.", "(I took that as the lounge doorway, the second on my right.)"]


@pytest.mark.parametrize("said,at", [
    ("Go to the nearest doorway.", "kitchen_doorway"),
    ("head over to the closest door please", "kitchen_doorway"),
    ("Go to the doorway by the exit sign.", "lab_doorway"),
    ("go to the door near the orange cone", "office_doorway"),
])
def test_the_nearest_and_the_one_by_a_landmark(said: str, at: str) -> None:
    s, replies = run([said])
    assert replies[0][0] == "OK."
    assert ("at", "robot", at) in s.facts()


def test_left_and_right_follow_the_robots_heading_when_said() -> None:
    s, replies = run(["Go to the hallway.", "~", "Turn around.", "~", "Go through the doorway on your left."])
    assert room(s) == "lab"  # facing west, the first doorway on the left is the lab's


@pytest.mark.parametrize("first,then,where", [
    ("Go through the doorway on your left.", "No, on your right.", "lab"),
    ("Go through the doorway on your left.", "Negative, the second one.", "office"),
    ("go through the door on your right", "no wait, the other door", "lounge"),
    ("Go through the first doorway on the left.", "Sorry, I meant the next one on the right.", "lab"),
    ("Go through the doorway on your left.", "No, the other side.", "lab"),
    ("go through the second doorway on your right", "sorry, the one across the hallway", "office"),
    ("Go through the doorway on your left.", "no, the next one", "office"),
])
def test_a_doorway_picked_by_relation_is_corrected_like_any_slot(first: str, then: str, where: str) -> None:
    s, replies = run([first, "1.5", then])
    assert replies[1][0] == "OK."
    assert room(s) == where


def test_a_correction_counts_from_where_the_robot_was_when_the_first_was_said() -> None:
    # half way to the kitchen doorway the robot has turned north; "on your right" still means the hallway's south side
    s, _ = run(["Go through the doorway on your left.", "3", "No, the one on your right."])
    assert room(s) == "lab"


def test_a_chain_goes_on_from_the_doorway_taken() -> None:
    s, replies = run(["go through the second door on your left, then turn right"])
    assert replies[0][0] == "OK."
    assert room(s) == "office"
    assert ("facing", "robot", "east") in s.facts()


def test_no_doorway_there_is_said_never_ok() -> None:
    s, replies = run(["Go to the hallway end.", "~", "Go through the third doorway on your left."])
    assert replies[1] == ["I see only 2 doorways on my left."]
    assert room(s) == "hallway"


def test_in_a_room_with_one_way_out_what_lies_beyond_its_walls_is_not_counted() -> None:
    s, replies = run(["Go into the kitchen.", "~", "go to the doorway ahead of you"])
    assert replies[1] == ["I don't see a doorway ahead of me."]
    assert room(s) == "kitchen"
    s, replies = run(["Go into the kitchen.", "~", "Go back out through the doorway behind you."])
    assert replies[1][0] == "OK."
    assert room(s) == "hallway"


def test_a_world_not_steered_by_pose_reads_such_words_as_before() -> None:
    _, replies = run(["Go to the desk on your left."], world="office")
    assert not any("I took that as" in r for r in replies[0])


@pytest.mark.parametrize("said,where", [
    ("turn around, then go through the doorway on your left", "lab"),  # facing west, the south side is the left
    ("Spin round and then take the first door on your right.", "kitchen"),
    ("Go to the hallway, then go through the doorway behind you.", "lab"),
])
def test_a_reference_after_steps_in_the_same_line_counts_from_where_they_leave_the_robot(said: str, where: str) -> None:
    s, replies = run([said])
    assert replies[0][0] == "OK."
    assert room(s) == where


def test_a_line_not_understood_for_its_other_words_names_no_doorway_taken() -> None:
    s, replies = run(["Go through the doorway on your left and frobnicate."])
    # not taken: named as not understood (the second reader may offer what it did read, and asks)
    assert "frobnicate" in replies[0][0] and "OK." not in replies[0]
    assert room(s) == "hallway"
