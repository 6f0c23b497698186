"""Several relations at once (issue 25): a doorway or a room by side, order and a landmark it lies past or before
along the robot's heading ("the first doorway on your right past the exit sign", "the door on your right just
before the exit sign", "the second doorway past the exit sign"), in either order and several personas; "by" a
landmark is still the one nearest it."""
from __future__ import annotations

import pytest

from nlu.relation_words import find, words_of
from repl.session import Session


def go(line: str) -> tuple[Session, list[str]]:
    s = Session("building")  # from the hallway's west end, facing east
    reply = s.say(line)
    s.run_until_idle(200)
    return s, reply


@pytest.mark.parametrize("said,place", [
    ("Go to the first doorway on your right past the exit sign.", "lounge_doorway"),  # engineer
    ("Doorway on your left after the cone.", "office_doorway"),  # terse commander, no verb
    ("take the first door on ur right after the cone", "lounge"),  # teenager: taking a door goes through it
    ("Go to the doorway on the left past the kitchen doorway, please.", "office_doorway"),  # nurse
    ("Could you go to the door on your right just before the exit sign?", "lab_doorway"),  # elderly
    ("Go to the second doorway past the exit sign.", "lounge_doorway"),
    ("go to the doorway past the cone on the right", "lounge_doorway"),  # the landmark first, then the side
    ("Go to the doorway on the right beyond the exit sign.", "lounge_doorway"),
    ("go to the doorway by the exit sign", "lab_doorway"),  # by: the nearest it, as before
])
def test_a_doorway_by_side_order_and_a_landmark_past_or_before(said: str, place: str) -> None:
    s, reply = go(said)
    assert reply[0] == "OK."
    facts = s.facts()
    assert ("at", "robot", place) in facts or ("in", "robot", place) in facts, (reply, sorted(facts))


def test_a_room_past_a_landmark_and_a_door_gone_through_past_another() -> None:
    s, reply = go("Go into the room on your right past the cone.")
    assert ("in", "robot", "lounge") in s.facts() and "past the cone" in reply[-1]
    s, _ = go("Go through the first door on the left past the lab doorway.")
    assert ("in", "robot", "office") in s.facts()


def test_none_past_a_landmark_on_that_side_is_said() -> None:
    s, reply = go("Go to the doorway on your left past the hallway end.")
    assert reply == ["I don't see a doorway on my left past the hallway end."]
    assert s.idle() and ("in", "robot", "hallway") in s.facts()


def test_the_words_of_several_relations_are_read_into_one() -> None:
    kinds = frozenset({"doorway", "sign", "cone"})
    r = find(words_of("the second door on your left past the exit sign"), kinds)
    assert r is not None and (r.relation.side, r.relation.order, r.relation.anchor, r.relation.way) == \
        ("left", 2, "exit sign", "past")
    r = find(words_of("the doorway just before the cone on the right"), kinds)
    assert r is not None and (r.relation.side, r.relation.anchor, r.relation.way) == ("right", "cone", "before")
