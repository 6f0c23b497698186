"""Numbers with a fraction (issue 25): "2.5 metres", "seven and a half metres", "twenty two point five degrees",
"half a metre", "a metre and a half", "2,5 metres" are one number each, so a move keeps its fraction; in several
personas, and a grid world's steps are still whole."""
from __future__ import annotations

import math

import pytest

from nlu.decimals import fold
from nlu.lexicon import Lexicon
from nlu.numbers import as_digits
from repl.session import Session
from talking import replies_each


def run(lines: list[str], world: str = "building") -> tuple[Session, list[list[str]]]:
    return replies_each(world, lines)


@pytest.mark.parametrize("said,metres", [
    ("Move forward 7.5 metres.", 7.5),  # engineer
    ("forward 6.0 m", 6.0),  # terse commander
    ("Could you go ahead seven and a half metres?", 7.5),  # elderly
    ("go forward 2,5 metres pls", 2.5),  # non-native, a comma for the point
    ("Go forward 19.5 feet please.", 19.5 * 0.3048),  # nurse
    ("uh go forward like two point five metres", 2.5),  # teenager
    ("Go forward half a metre.", 0.5),
    ("so could you go forward a metre and a half for me", 1.5),  # chatty
    ("Forward three and a quarter metres.", 3.25),
])
def test_a_length_with_a_fraction_is_driven_whole(said: str, metres: float) -> None:
    s, replies = run([said])
    assert replies[0] == ["OK."]
    assert s.pose()[0] == pytest.approx(-8.0 + metres, abs=0.12)


@pytest.mark.parametrize("said,degrees", [
    ("Turn left 22.5 degrees, please.", 22.5),
    ("rotate left twenty two point five degrees", 22.5),
    ("turn left 45.0 degrees", 45.0),
    ("Turn left ten and a half degrees.", 10.5),
])
def test_an_angle_with_a_fraction_is_turned_whole(said: str, degrees: float) -> None:
    s, replies = run([said])
    assert replies[0] == ["OK."]
    assert math.degrees(s.pose()[2]) == pytest.approx(degrees, abs=1.0)


def test_a_fraction_said_twice_adds_up_and_a_correction_keeps_its_fraction() -> None:
    s, _ = run(["Turn left 22.5 degrees.", "Again."])
    assert ("facing", "robot", "northeast") in s.facts()
    s, _ = run(["Go forward 2.5 metres.", "Again.", "Again."])
    assert ("at", "robot", "hallway") in s.facts()
    s = Session("building")
    assert s.say("Go forward 3 metres.") == ["OK."]
    s.advance(1.0)
    assert s.say("no, 1.5 metres") == ["OK."]
    s.run_until_idle(200)
    assert s.pose()[0] == pytest.approx(-8.0 + 1.5, abs=0.12)


def test_the_words_of_a_fraction_are_read_as_one_number_and_nothing_else_is() -> None:
    assert fold(*as_digits("go seven and a half metres".split()))[0] == ["go", "7.5", "metres"]
    assert as_digits("turn twenty two point five degrees".split())[0] == ["turn", "22.5", "degrees"]
    assert as_digits("point to the door".split())[0] == ["point", "to", "the", "door"]
    assert as_digits("pick up a block and a half".split())[0][-2:] == ["a", "half"]  # no unit: no number
    lexicon = Lexicon([])
    assert [t.text for t in lexicon.tag("go forward half a metre")] == ["go", "forward", "0.5", "metre"]
    assert [t.kind for t in lexicon.tag("2.5")] == ["NUM"]


def test_a_grid_world_step_with_a_fraction_does_not_crash() -> None:
    s = Session("map")
    reply = s.say("move left 2.5 steps")
    s.run_until_idle(100)
    assert reply and s.idle()
