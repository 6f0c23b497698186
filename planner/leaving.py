"""Going by where the robot is or was: "leave the room" goes out through the doorway of the room it is in (or
of the room named, "get out of the kitchen"); "go back where you were" goes to where the last task began. Each
is said plainly as the going there, so it is taken, done and corrected like any."""
from __future__ import annotations

import re

from nlu.motion_words import BACK_WHERE, LEAVE_FRAMES, ROOM_WORDS
from planner.dialogue import Conversation, Scene

_OPEN = re.compile(r"^(?:(?:please|ok|okay|now|just|so|alright|robot|hey|can you|could you|would you|and|then|"
                   r"no|sorry|wait|actually|um|uh)\s+)*")
_CLOSE = re.compile(r"(?:\s+(?:please|now|then|thanks|thank you|for me|again))+$")


def _words(text: str) -> str:
    said = " ".join(re.findall(r"[a-z0-9']+", text.lower().replace("’", "'")))
    return _CLOSE.sub("", _OPEN.sub("", said))


def said_as_going(text: str, scene: Scene, talk: Conversation) -> str | None:
    """The going `text` asks for, said plainly ("go through the kitchen doorway."), or None when it asks none."""
    said = _words(text)
    ways = scene.at.relations.get("room", {})  # each room with one doorway, to it
    rooms = {scene.labels.get(symbol, symbol).removeprefix("the "): symbol for symbol in ways}
    for frame in sorted(LEAVE_FRAMES, key=len, reverse=True):
        if said == frame or said.startswith(frame + " "):
            rest = said[len(frame):].strip()
            rest = rest.removeprefix("the ") if rest not in ROOM_WORDS else rest
            if rest and rest not in ROOM_WORDS and rest not in rooms:
                return None
            here = next((f[2] for f in scene.at.facts if f[:2] == ("in", "robot")), None)
            room = rooms.get(rest, here)
            door = ways.get(room or "")
            if door is None or room != here:
                return None
            return f"go through {scene.labels.get(door, door)}."
    if said in BACK_WHERE and talk.parts:
        began = talk.parts[-1].task.start_facts or frozenset()
        place = next((f[2] for f in began if f[:2] == ("at", "robot")), None) or \
            next((f[2] for f in began if f[:2] == ("in", "robot")), None)
        return f"go to {scene.labels.get(place, place)}." if place else None
    return None

