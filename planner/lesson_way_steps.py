"""A lesson's step said by a room's relation ("go to its doorway", "leave through the way out", "go through the
kitchen's door"), said plainly before it is kept, so it is taken like any going (planner/lesson_ways.py reads it):
"its" is the room the lesson's name says, or the room a thing it names stands in. Kept as "go to the kitchen
doorway", the place is then tied to the lesson's room when the script is learnt (planner/script_ties.py: the
doorway of whatever room it is used on)."""
from __future__ import annotations

from typing import Callable, Mapping

from planner.lesson_ways import said_plainly, way_place, way_step


def plainly(text: str, named: tuple[str | None, ...], relations: Mapping[str, Mapping[str, str]],
            labels: Mapping[str, str], here: Callable[[], str | None] = lambda: None) -> str:
    """`text` said plainly when it goes by a room's relation it can name here; else `text` as said. `named`: the
    things the lesson's name says (None for one not known)."""
    step = way_step(text)
    if step is None:
        return text
    rooms = relations.get("room", {})
    doorways = relations.get("doorway", {})
    room = next((x for x in named if x and x in doorways), None) or \
        next((rooms[x] for x in named if x and x in rooms), None)
    # the way out, said in a lesson of a room, is that room's: where the robot is then, in the lesson's world
    door = way_place(step, room, relations, here() or room, labels)
    return said_plainly(step, door, labels) if door else text
