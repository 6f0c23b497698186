"""The navigation side of lesson steps said by a room's relations (issue 25): "go to its doorway", "leave through
the way out", "go through the lab's door" read into a WayStep, and the doorway each names in the building once
the room is known, said plainly. (The teaching code calls these; here they are checked on the world's own
relations, for every room.)"""
from __future__ import annotations

import pytest

from planner.lesson_ways import WayStep, said_plainly, way_place, way_step
from repl.world_language import relations
from sim2d import World

_BUILDING = World.from_name("building").spec
_RELATIONS = relations(_BUILDING)
_LABELS = {p.name: f"the {p.label}" for p in _BUILDING.places}


@pytest.mark.parametrize("step,read", [
    ("go to its doorway", WayStep("doorway", None, False)),
    ("Then go through its door.", WayStep("doorway", None, True)),
    ("and exit by its doorway", WayStep("doorway", None, True)),
    ("go to the room's entrance", WayStep("doorway", None, False)),
    ("leave through the way out", WayStep("way_out", None, True)),
    ("then leave the room", WayStep("way_out", None, True)),
    ("go out the way out", WayStep("way_out", None, True)),
    ("go through the lab's door", WayStep("doorway", "lab", True)),
    ("go to the doorway of the kitchen", WayStep("doorway", "kitchen", False)),
    ("go to the kitchen table", None),
    ("turn left", None),
])
def test_a_step_said_by_a_rooms_doorway_is_read_whatever_the_wording(step: str, read: WayStep | None) -> None:
    assert way_step(step) == read


@pytest.mark.parametrize("room,door", [("kitchen", "kitchen_doorway"), ("office", "office_doorway"),
                                       ("lab", "lab_doorway"), ("lounge", "lounge_doorway"),
                                       ("kitchen_table", "kitchen_doorway"), ("sofa", "lounge_doorway"),
                                       ("calendar", "office_doorway"), ("hallway", None)])
def test_its_doorway_is_the_doorway_of_the_room_or_of_the_room_a_thing_stands_in(room: str, door: str | None) -> None:
    step = way_step("go through its doorway")
    assert step is not None and way_place(step, room, _RELATIONS, None) == door
    if door is not None:
        assert said_plainly(step, door, _LABELS) == f"go through {_LABELS[door]}."


def test_the_way_out_is_the_doorway_of_the_room_the_robot_is_in() -> None:
    step = way_step("leave through the way out")
    assert step is not None
    assert way_place(step, None, _RELATIONS, "lab") == "lab_doorway"
    assert way_place(step, None, _RELATIONS, "hallway") is None  # four ways out: none is *the* way out


def test_a_room_named_in_the_step_is_found_by_its_name() -> None:
    step = way_step("go to the lounge's doorway")
    assert step is not None and way_place(step, "kitchen", _RELATIONS, None, _LABELS) == "lounge_doorway"
