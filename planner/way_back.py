"""Going back the way the robot came ("go back the way you came", "retrace your steps", "turn around and go back
to where you started"): to where the last task began. A task begun at a place goes back to that place; one begun
at no place (the middle of the hallway) goes back to that very spot, by turning to face it and driving there, when
it is in the room the robot is in now (else to that room: a straight line would cross its walls). Said plainly,
so it is taken, done and corrected like any going."""
from __future__ import annotations

import math
import re

from planner.dialogue import Conversation, Scene
from planner.rooms_after import room_after
from sim2d.catalog import COMPASS_WORDS

_NORTH, _EAST, _SOUTH, _WEST = COMPASS_WORDS[0::2]  # the catalog's headings, clockwise from north

# "turn around and", "now", "ok" may open it; what says the going back itself, as words run together. One opened
# by "no," or "wait" is a correction of the motion under way ("no, back the way you came"): the other way, not this.
_OPEN = r"^(?:(?:ok|okay|now|so|right|alright|please|pls|plz|kindly|robot|and|then|um|uh|just|can you|could you|" \
        r"would you|will you|" \
        r"turn around|turn round|spin around|about face|u turn|do a u turn)\s+(?:and\s+)?(?:then\s+)?)*"
_BACK = re.compile(_OPEN + r"(?:(?:go|head|come|drive|move|get|make your way|travel|walk|roll)\s+)?"
                   r"(?:(?:back|right back|straight back|all the way back)\s+)?(?:"
                   r"the way (?:you|we|u|ya) came(?: in)?(?: from)?|(?:to\s+)?where (?:you|we|u) (?:started|began|started from|"
                   r"came from|set off from|set out from|were at first|first were|started out)|"
                   r"to (?:the|your) (?:start|beginning|starting point|starting spot|starting position|start point|"
                   r"start position|original position|original spot)|retrace your steps|"
                   r"return (?:the way you came|to where you (?:started|began|came from)|to (?:the|your) (?:start|"
                   r"beginning|starting point|starting position|original position)))"
                   r"(?:\s+(?:please|pls|plz|now|then|again|thanks|thank you|for me))*$")
_TURNED = re.compile(r"^(?:\w+\s+)*?(?:turn around|turn round|spin around|about face|u turn)\b")


def asks_way_back(text: str) -> bool:
    """Whether `text` asks to go back the way the robot came, however it is done or not."""
    return bool(_BACK.match(" ".join(re.findall(r"[a-z0-9']+", text.lower().replace("’", "'").replace("-", " ")))))


def way_back(text: str, scene: Scene, talk: Conversation, motion: bool = True) -> str | None:
    """The going back `text` asks for, said plainly, or None when it asks none or no task began before.
    motion: the world is steered by compass and distance (else a start at no place has no going back)."""
    if not asks_way_back(text) or not talk.parts:
        return None
    began = talk.parts[0].task
    facts, pose = began.start_facts or frozenset(), began.start_pose
    if pose is None:  # said before the task began: back to where the robot is now, once it is done
        facts, pose = scene.at.facts, scene.at.pose
    place = next((f[2] for f in facts if f[:2] == ("at", "robot")), None)
    if place is not None:
        return f"go to {scene.labels.get(place, place)}."
    room = next((f[2] for f in facts if f[:2] == ("in", "robot")), None)
    here = room_after(scene, talk)
    if room is not None and room != here:
        return f"go to {scene.labels.get(room, room)}."
    cell = next((f for f in facts if f[:2] == ("cell", "robot")), None)
    if cell is not None:  # a map: back square by square, across then up or down
        return _by_squares(cell, scene)
    if not motion:
        return None
    x, y = scene.at.pose[0], scene.at.pose[1]
    distance = math.hypot(pose[0] - x, pose[1] - y)
    if distance < 0.2:
        return None  # already there: nothing to go back by
    bearing = round(math.degrees(math.atan2(pose[0] - x, pose[1] - y))) % 360  # compass: 0 north, 90 east
    # whole metres when near enough, else centimetres: the grammar reads whole numbers only ("2.5" is not read)
    amount = f"{round(distance)} metres" if abs(distance - round(distance)) < 0.15 else f"{round(distance * 100)} centimetres"
    return f"face {bearing} degrees and then go forward {amount}."


def _by_squares(cell: tuple[str, ...], scene: Scene) -> str | None:
    """On a map, the moves from the robot's square now back to `cell`, east or west first; None when there."""
    now = next((f for f in scene.at.facts if f[:2] == ("cell", "robot")), None)
    if now is None:
        return None
    dx, dy = int(cell[2]) - int(now[2]), int(cell[3]) - int(now[3])
    moves = [f"move {abs(d)} {'square' if abs(d) == 1 else 'squares'} {way}"
             for d, way in ((dx, _EAST if dx > 0 else _WEST), (dy, _NORTH if dy > 0 else _SOUTH)) if d]
    return " and then ".join(moves) + "." if moves else None


def no_way_back(text: str, scene: Scene, talk: Conversation, motion: bool = True) -> str | None:
    """What to say when `text` asks to go back the way the robot came and there is no going back to take: no task
    began yet, the robot is where it began, or it began at no place it can go to. None when it asks none."""
    if not asks_way_back(text):
        return None
    if not talk.parts:
        return "I have not gone anywhere yet, so there is no way back to take. Where should I go?"
    if motion or any(f[:2] == ("cell", "robot") for f in scene.at.facts):
        return "I am back where I began already."
    named = [scene.labels.get(s.name, s.name) for s in scene.spots if s.name in scene.labels][:4]
    listed = (", ".join(named[:-1]) + " or " + named[-1]) if len(named) > 1 else "".join(named)
    return f"I began at no place I can go back to. {'I can go to ' + listed + '.' if listed else ''}".strip()
