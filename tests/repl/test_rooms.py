"""Rooms are places (issue 25): the robot goes into a room by its name and the facts say which room it is in."""
from __future__ import annotations

from repl.session import Session


def test_rooms_are_places_the_robot_goes_into_and_is_in() -> None:
    s = Session("building")
    for said, room in (("Go to the kitchen.", "kitchen"), ("Go back to the hallway.", "hallway"),
                       ("Go into the lab.", "lab"), ("Go to the office.", "office")):
        assert s.say(said) == ["OK."], said
        s.run_until_idle(120)
        rooms = {f[2] for f in s.facts() if f[:2] == ("in", "robot")}
        assert rooms == {room} and ("at", "robot", room) in s.facts()
    assert s.say("Where are you?") == ["I am at the office."]
    s.say("Go to the office chair.")
    s.run_until_idle(120)
    assert s.say("Where are you?") == ["I am at the office chair, in the office."]
