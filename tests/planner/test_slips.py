"""A thing that slips from the hand is always told: while only going somewhere, the robot says so and goes on; when
carrying it was the point, it picks it up again or says it could not; a grip that keeps failing is retried a
bounded number of times, then the robot asks for help.

Before: a block slipping on the way to the Beta desk ended in "done: go to the Beta desk" without a word of it."""
from __future__ import annotations

import pytest

from repl.session import Session

# (world, picked up first, then where it goes while carrying, the thing carried, where it goes)
GOING = [
    ("office", "Pick up the red block.", "Go to the Beta desk.", "red_block", "beta_desk"),
    ("office", "Retrieve the blue block.", "now head over to the alpha desk pls", "blue_block", "alpha_desk"),
    ("blocks", "Pick up the red square block.", "Could you go to the blue table, please?", None, "blue_table"),
]


def _holding(s: Session) -> str | None:
    return next((f[2] for f in s.facts() if f[:2] == ("holding", "robot")), None)


def _replies(s: Session, start: int) -> list[str]:
    return [e.text for e in s.log[start:] if e.kind == "reply"]


@pytest.mark.parametrize("world,pick,go,thing,place", GOING)
def test_a_thing_slipping_on_the_way_is_told_and_the_robot_goes_on(world, pick, go, thing, place):
    s = Session(world)
    s.say(pick)
    assert s.run_until_idle(120)
    held = _holding(s)
    assert held is not None and (thing is None or held == thing)
    assert s.say(go)[0].startswith("OK")
    s.advance(1.5)
    start = len(s.log)
    assert s.inject("slip").startswith("Fault")
    assert s.run_until_idle(120)
    said = " ".join(_replies(s, start))
    name = s.name_of(held)
    assert f"{name[0].upper()}{name[1:]} slipped out of my hand" in said, said
    assert "without it" in said, said
    assert ("at", "robot", place) in s.facts() and _holding(s) is None
    assert [e.text for e in s.log[start:] if e.kind == "achieved"], "the going itself still done"


def test_nothing_is_said_when_nothing_slips():
    s = Session("office")
    s.say("Pick up the red block.")
    assert s.run_until_idle(120)
    start = len(s.log)
    s.say("Go to the Beta desk.")
    assert s.run_until_idle(120)
    assert _replies(s, start) == ["OK."]


def test_putting_it_down_as_asked_is_no_slip():
    s = Session("office")
    s.say("Pick up the red block.")
    assert s.run_until_idle(120)
    start = len(s.log)
    s.say("Put the red block on the Beta desk.")
    assert s.run_until_idle(120)
    assert _replies(s, start) == ["OK."] and ("on", "red_block", "beta_desk") in s.facts()


@pytest.mark.parametrize("world,say,thing,fact", [
    ("office", "Put the red block on the Beta desk.", "red_block", ("on", "red_block", "beta_desk")),
    ("office", "Bring the blue block to the Alpha desk.", "blue_block", ("on", "blue_block", "alpha_desk")),
])
def test_when_carrying_is_the_point_a_slip_is_picked_up_again(world, say, thing, fact):
    s = Session(world)
    s.say(say)
    end = s.time + 120
    while ("holding", "robot", thing) not in s.facts() and s.time < end:
        s.step()
    s.advance(1.0)
    start = len(s.log)
    s.inject("slip")
    assert s.run_until_idle(120)
    assert "slipped out of my hand" in " ".join(_replies(s, start))
    assert fact in s.facts()


# (world, what asks for a grasp, the thing grasped)
GRASPS = [
    ("tools", "Turn the bolt with the socket.", "socket"),
    ("tools", "could u tighten the bolt w/ the wrench", "wrench"),
    ("office", "Retrieve the blue block.", "blue_block"),
    ("office", "Pick up the red block, please.", "red_block"),
    ("kitchen", "Pick up the milk.", "milk"),
]


@pytest.mark.parametrize("world,say,thing", GRASPS)
def test_a_grip_that_keeps_failing_is_retried_a_few_times_then_the_robot_asks_for_help(world, say, thing):
    s = Session(world)
    assert s.inject("grip").startswith("Fault"), s.inject("grip")
    s.say(say)
    start_time, start = s.time, len(s.log)
    assert s.run_until_idle(120), "still grasping after 120 s"
    tries = [e for e in s.log[start:] if e.kind == "started" and e.text.startswith(f"graspObject({thing}")]
    assert 1 <= len(tries) <= 3, [e.text for e in tries]
    said = _replies(s, start)
    assert said[-1].endswith("Can you help me?"), said
    assert s.time - start_time < 60
    assert not [e for e in s.log[start:] if e.kind == "achieved"]
    assert s.inject("grip").startswith("Fault")  # mended: the same asked again is done
    s.say(say)
    assert s.run_until_idle(120) and [e for e in s.log if e.kind == "achieved"]
