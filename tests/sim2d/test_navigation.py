"""Navigation as people command it (building world): motions in feet, metres and degrees, compass headings,
and a correction of a distance, angle, side or heading arriving at any instant ends where the normative answer
says: within 5 cm and 2 degrees."""
from __future__ import annotations

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from thorough import examples

from nlu import understand
from repl.session import Session

START = (-8.0, 0.0)  # facing east, bearing 90
TOLERANCE = (0.05, 2.0)

# (instruction, correction, x, y, bearing): the normative answer
CASES = [
    ("Turn right ninety degrees.", "I mean left.", -8.0, 0.0, 0.0),  # relative: undo the part turned
    ("Move forward seven feet.", "Eight feet.", -8.0 + 8 * 0.3048, 0.0, 90.0),  # from where the drive began
    ("Move forward two feet.", "Three.", -8.0 + 3 * 0.3048, 0.0, 90.0),  # a bare number keeps the unit
    ("Face north.", "No, north west.", -8.0, 0.0, 315.0),  # absolute: from where it is
    ("Go east two metres.", "No, three metres.", -5.0, 0.0, 90.0),
    ("Turn left forty five degrees.", "To your right.", -8.0, 0.0, 135.0),
    ("Turn right forty five degrees.", "No, ninety.", -8.0, 0.0, 180.0),
]


def _ends(s: Session, x: float, y: float, bearing: float) -> None:
    assert s.run_until_idle(120)
    px, py, _ = s.world.robot_pose
    turn = abs((s.world.heading_degrees() - bearing + 180) % 360 - 180)
    assert abs(px - x) <= TOLERANCE[0] and abs(py - y) <= TOLERANCE[0] and turn <= TOLERANCE[1], \
        (px, py, s.world.heading_degrees())


@settings(max_examples=examples(40, 200), deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(CASES), st.floats(0.0, 4.0))
def test_a_correction_at_any_instant_ends_at_the_normative_answer(case, instant):
    first, then, x, y, bearing = case
    s = Session("building")
    assert s.say(first) == ["OK."]
    s.advance(instant)
    assert s.say(then) == ["OK."]
    _ends(s, x, y, bearing)


@pytest.mark.parametrize("case", CASES)
def test_a_correction_at_each_step_boundary_ends_at_the_normative_answer(case):
    first, then, x, y, bearing = case
    s = Session("building")
    s.say(first)
    boundaries = 0
    while boundaries < 1 and not s.idle():  # just after the first primitive ends (the last, for one step)
        s.step()
        boundaries += any(e.kind == "finished" for e in s.log[-3:])
    s.say(then)
    _ends(s, x, y, bearing)


@pytest.mark.parametrize("text, action", [
    ("Move forward ten feet.", "drive(1,3.048)"), ("Drive ahead 3 metres.", "drive(1,3)"),
    ("Back up two feet.", "drive(-1,0.6096)"), ("Move backwards.", "drive(-1,1)"),
    ("Turn right forty five degrees.", "turn(right,45)"), ("Rotate left 90 degrees.", "turn(left,90)"),
    ("Turn around.", "turn(right,180)"), ("Turn to your left.", "turn(left,90)"),
    ("Face north east.", "face(45)"), ("Turn to the west.", "face(270)"), ("Head northwest.", "face(315)"),
    ("Go ten feet east.", "driveHeading(90,3.048)"), ("Go to the cone.", "goTo(cone)"),
    ("Go through the kitchen doorway.", "goThrough(kitchen_doorway)"), ("Take a picture.", "takePicture()"),
    ("Go to the end of the hallway.", "goTo(hallway_end)"), ("Turn the bolt with the socket.", None),
])
def test_motion_as_people_say_it(text, action):
    r = understand(text, Session("building").lexicon)
    if action is not None:
        assert r.problem is None and str(r.resolved) == action


def test_forward_ten_feet_is_three_metres_read_off_the_body():
    s = Session("building")
    s.say("Move forward ten feet.")
    _ends(s, START[0] + 3.048, 0.0, 90.0)


def test_a_wall_stops_the_robot_and_it_says_so():
    s = Session("building")
    s.say("Face north.")
    s.run_until_idle(30)
    s.say("Move forward five metres.")
    s.run_until_idle(60)
    said = [e.text for e in s.log if e.kind == "reply"]
    assert any("wall is in the way" in r for r in said), said


def test_a_refinement_adds_a_distance_and_the_and_stop_is_part_of_the_instruction():
    s = Session("building")
    s.say("Go east.")
    s.advance(0.5)
    assert s.say("Go east ten feet.") == ["OK."] and s.readings[-1].corrects is not None
    s.run_until_idle(60)
    assert s.world.robot_pose[0] == pytest.approx(START[0] + 3.048, abs=0.05)
    s = Session("building")
    assert s.say("Go to the cone and stop.") == ["OK."]
    s.run_until_idle(60)
    assert s.holds(("at", "robot", "cone"))


@pytest.mark.parametrize("cancel", ["Stop.", "Robot, stop.", "Stop stop.", "Okay, stop.", "Cancel.", "Cancel that.",
                                    "Never mind."])
def test_cancels_in_the_forms_people_use_halt_and_drop_the_goal(cancel):
    s = Session("building")
    s.say("Move forward three metres.")
    s.advance(1.0)
    s.say(cancel)
    assert s.idle()
    x = s.world.robot_pose[0]
    s.advance(3.0)
    assert s.world.robot_pose[0] == pytest.approx(x, abs=0.3)  # braking, then still
    assert s.world.robot_pose[0] < START[0] + 2.9


def test_a_picture_says_what_is_in_view_and_not_what_is_behind_a_wall():
    s = Session("building")
    s.say("Take a picture.")
    s.run_until_idle(10)
    said = [e.text for e in s.log if e.kind == "reply"]
    assert said[-1] == "I took a picture. I see the kitchen doorway, the lab doorway, the exit sign and the orange cone."
    s.say("Face north.")
    s.run_until_idle(10)
    s.say("Take a photo.")
    s.run_until_idle(10)
    last = [e.text for e in s.log if e.kind == "reply"][-1]
    assert "kitchen table" not in last and "plant" not in last  # behind the kitchen wall


@pytest.mark.parametrize("first, pose", [
    ("Move forward ten feet.", (START[0] + 3.048, 0.0, 90.0)),
    ("Turn right ninety degrees.", (START[0], 0.0, 180.0)),
])
def test_hold_on_then_go_on_finishes_the_motion_begun(first, pose):
    s = Session("building")
    s.say(first)
    s.advance(0.5)
    assert s.say("Hold on.") == ["What should I do instead?"]
    s.advance(1.0)
    s.say("Go on.")
    _ends(s, *pose)
