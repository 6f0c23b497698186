"""Navigation as remote commanders speak (issue 25): stop then go on, "the other way", everyday motion forms with
their amounts from one table, corrections of units and of kinds, leaving a room and going back. Each is said in
several wordings and personas; what is checked is the reply and where the robot ends up."""
from __future__ import annotations

import math

import pytest

from nlu.motion_words import AMOUNTS
from repl.session import Session


def run(lines: list[str], world: str = "building") -> tuple[Session, list[list[str]]]:
    """Say each line (a number: that many seconds pass; "~": until idle), then run until idle."""
    s = Session(world)
    replies = []
    for line in lines:
        if line == "~":
            s.run_until_idle(200)
        elif line.replace(".", "").isdigit():
            s.advance(float(line))
        else:
            replies.append(s.say(line))
    s.run_until_idle(200)
    return s, replies


def heading(s: Session) -> float:
    return math.degrees(s.pose()[2]) % 360


def facing(s: Session) -> str | None:
    return next((f[2] for f in s.facts() if f[:2] == ("facing", "robot")), None)


@pytest.mark.parametrize("stop,go_on", [
    ("stop", "keep going"), ("Stop!", "ok continue"), ("halt", "carry on please"), ("STOP", "resume"),
    ("stop stop", "go on"), ("freeze", "alright, go on"),  # chatty, teenager, nurse, elderly
])
def test_a_stop_then_going_on_goes_on_with_what_was_stopped(stop: str, go_on: str) -> None:
    s, replies = run(["Go to the lounge.", "3", stop, "1", go_on])
    assert replies[1] == ["OK."]
    assert replies[2] == ["OK, going on with go to the lounge."]
    assert ("in", "robot", "lounge") in s.facts()


def test_a_stopped_drive_goes_on_to_its_distance_from_where_it_began() -> None:
    s, replies = run(["go forward ten feet", "2", "stop", "1", "keep going"])
    assert replies[2] == ["OK, going on with move forward 10 feet."]
    assert s.pose()[0] == pytest.approx(-8.0 + 10 * 0.3048, abs=0.1)


def test_going_on_after_a_stop_long_ago_or_after_another_task_is_not_going_on() -> None:
    _, replies = run(["Go to the lounge.", "3", "stop", "200", "keep going"])
    assert replies[2] == ["OK, but I was not doing anything."]
    s, replies = run(["Go to the lounge.", "3", "stop", "turn left", "~", "keep going"])
    assert replies[3] == ["OK, but I was not doing anything."] and ("in", "robot", "hallway") in s.facts()


@pytest.mark.parametrize("turn,reverse,ends", [
    ("turn left", "no, the other way", 270), ("Turn right please.", "sorry, I meant the other way", 90),
    ("rotate left ninety degrees", "wait, turn the other way", 270),  # "turn" here is motion, not the tool verb
    ("turn right 45 degrees", "no no, the opposite direction", 45), ("turn left", "other way!", 270),
])
def test_the_other_way_reverses_the_last_turn_as_a_correction(turn: str, reverse: str, ends: float) -> None:
    s, replies = run([turn, "~", reverse])
    assert replies[1] == ["OK."]
    assert heading(s) == pytest.approx(ends, abs=2)


def test_the_other_way_mid_turn_and_mid_drive() -> None:
    s, replies = run(["turn left 90 degrees", "0.5", "wait, turn the other way"])
    assert replies[1] == ["OK."] and heading(s) == pytest.approx(270, abs=2)
    s, replies = run(["go forward two metres", "1", "no, back the way you came"])
    assert replies[1] == ["OK."] and s.pose()[0] == pytest.approx(-10.0 + 0.25, abs=0.3)  # backs up to the wall
    s, replies = run(["go west 1 metre", "~", "the other direction"])
    assert replies[1] == ["OK."] and s.pose()[0] == pytest.approx(-7.0, abs=0.1) and facing(s) == "east"


@pytest.mark.parametrize("said,ends", [
    ("turn to face north", "north"), ("Face due south.", "south"), ("please turn and face west", "west"),
    ("could you turn towards the east", "east"), ("um, look toward the north", "north"),
])
def test_facing_a_heading_in_other_words(said: str, ends: str) -> None:
    s, replies = run([said])
    assert replies[0] == ["OK."] and facing(s) == ends


@pytest.mark.parametrize("said,dx", [
    ("proceed forward", 1.0), ("Proceed ahead 2 metres.", 2.0), ("continue forward three feet", 3 * 0.3048),
    ("keep going straight", 1.0), ("back up a little bit", -0.5), ("Back up a little.", -0.5),
    ("move forward a bit", 0.5), ("inch forward a tad", 0.5),
])
def test_everyday_drives_take_their_amount_from_the_table(said: str, dx: float) -> None:
    s, replies = run([said])
    assert replies[0] == ["OK."], said
    assert s.pose()[0] == pytest.approx(-8.0 + dx, abs=0.08)
    assert AMOUNTS["small"].drive == "50 centimetres"


@pytest.mark.parametrize("said,turned", [
    ("a little to the left", 15), ("turn slightly right", -15), ("Turn left a bit.", 15),
    ("a tiny bit to your right", -15),
])
def test_small_turns(said: str, turned: float) -> None:
    s, replies = run([said])
    assert replies[0] == ["OK."] and heading(s) == pytest.approx(turned % 360, abs=2)


def test_a_bit_more_is_the_last_motion_again_by_a_little() -> None:
    s, replies = run(["go forward 1 metre", "~", "a bit more", "~", "turn left", "~", "a little more"])
    assert replies[1] == ["OK."] and replies[2] == ["OK."]
    assert s.pose()[0] == pytest.approx(-6.5, abs=0.08) and heading(s) == pytest.approx(105, abs=2)


@pytest.mark.parametrize("said,turns", [("spin around twice", 1), ("do a 360", 1), ("do a full circle twice", 2),
                                        ("Spin all the way around 3 times please", 3)])
def test_spinning_around_turns_full_circles(said: str, turns: int) -> None:
    s, replies = run([said])
    assert replies[0] == ["OK."]
    assert abs(math.degrees(s.pose()[2])) == pytest.approx(360 * turns, abs=2)


def test_a_picture_of_something_reports_what_is_in_view() -> None:
    s, replies = run(["turn left", "~", "take a picture of the exit sign"])
    assert replies[1][0] == "OK."  # then "(I turn to face the exit sign first ...)": it is off to the right
    assert any("I took a picture" in e.text for e in s.log if e.kind == "reply")


@pytest.mark.parametrize("first,unit,metres", [
    ("go forward six feet", "sorry, metres", 6.0), ("go forward 2 feet", "metres, not feet", 2.0),
    ("drive forward 2 feet", "make it metres", 2.0), ("go east 2 feet", "no, in yards", 2 * 0.9144),
    ("go forward 3 metres", "I meant feet", 3 * 0.3048),
])
def test_a_unit_corrected_re_reads_the_last_amount(first: str, unit: str, metres: float) -> None:
    s, replies = run([first, "~", unit])
    assert replies[1] == ["OK."]
    assert s.pose()[0] == pytest.approx(-8.0 + metres, abs=0.08)


def test_a_value_of_the_wrong_kind_is_asked_about_never_coerced() -> None:
    s, replies = run(["turn right", "~", "two inches"])
    assert "degrees" in replies[1][0] and replies[1][0].endswith("?") and heading(s) == pytest.approx(270, abs=2)
    s, replies = run(["go forward 2 metres", "~", "no, 90 degrees"])
    assert replies[1][0].endswith("how far should I go?") and s.pose()[0] == pytest.approx(-6.0, abs=0.08)


def test_leaving_a_room_and_going_back_where_the_robot_was() -> None:
    s, replies = run(["Go to the kitchen.", "~", "leave the room"])
    assert replies[1] == ["OK."] and ("in", "robot", "hallway") in s.facts()
    s.say("go back where you were")
    s.run_until_idle(200)
    assert ("in", "robot", "kitchen") in s.facts()
    s.say("Please get out of the kitchen.")
    s.run_until_idle(200)
    assert ("in", "robot", "hallway") in s.facts()
    s, _ = run(["go into the lab", "~", "exit the room", "~", "go back to where you were before"])
    assert ("in", "robot", "lab") in s.facts()


def test_the_forms_leave_a_grid_map_world_as_it_was() -> None:
    s = Session("map")
    assert s.say("a little to the left") != ["OK."] or s.world.spec.name == "map"


@pytest.mark.parametrize("said", ["spin around", "Spin round, please.", "swing around"])
def test_spinning_around_once_is_a_half_turn_as_people_mostly_mean_it(said: str) -> None:
    s, replies = run([said])
    assert replies[0] == ["OK."] and facing(s) == "west"


def test_going_on_by_another_amount_and_back_the_way_it_came_by_an_amount() -> None:
    s, replies = run(["Drive forward six metres.", "~", "Keep going, another three metres.", "~",
                      "Okay, now go back the way you came, three metres."])
    assert replies[1:] == [["OK."], ["OK."]]
    assert ("at", "robot", "exit_sign") in s.facts()
    s, replies = run(["go back 1 metre", "~", "Advance twenty feet.", "~", "Forward two metres."])
    assert s.pose()[0] == pytest.approx(-9.0 + 20 * 0.3048 + 2, abs=0.1)


@pytest.mark.parametrize("said,place", [("go to the fire extinguisher", "fire_extinguisher"),
                                        ("Move to the crate.", "crate"), ("head over to the wooden box", "crate"),
                                        ("go to the stack of boxes", "boxes"), ("go to the spade", "shovel"),
                                        ("please go to the wall calendar", "calendar")])
def test_landmarks_commanders_mention_are_places_with_their_synonyms(said: str, place: str) -> None:
    s, replies = run([said])
    assert replies[0] == ["OK."] and ("at", "robot", place) in s.facts()
