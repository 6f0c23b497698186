"""Facing a place ("turn to face the kitchen", "face the crate", "look at the shovel", "turn towards the front
door"): the face primitive at the place's compass bearing from where the robot stands, said again as that bearing
("face 237 degrees") so it is taken and corrected like any facing ("no, north"); the robot says the bearing."""
from __future__ import annotations

import math
import re

from nlu.lexicon import Lexicon
from nlu.motion_words import FACE_FRAMES
from planner.dialogue import Command, Rehear, Reply, Scene

_OPEN = re.compile(r"^(?:(?:please|ok|okay|now|just|so|alright|robot|hey|can you|could you|would you|and|then|"
                   r"no|sorry|wait|actually|um|uh|oh|i want you to|go ahead and)\s+)*")
_CLOSE = re.compile(r"(?:\s+(?:please|now|then|thanks|thank you|for me|instead))+$")
_EDITS = ("no", "sorry", "wait", "actually")


def _place(words: str, scene: Scene, lexicon: Lexicon) -> str | None:
    """The one place the words name ("the crate", "the kitchen", "the wooden box"), or None."""
    said = words.removeprefix("the ").removeprefix("that ").removeprefix("your ").split()
    spots = {s.name for s in scene.spots}
    found = [e.symbol for e in lexicon.entities if e.sem_type == "location" and e.symbol in spots and said and (
        said == scene.labels.get(e.symbol, e.label).lower().removeprefix("the ").split()
        or " ".join(said) in (e.kind, *e.synonyms))]
    return found[0] if len(found) == 1 else None


def said_as_facing(text: str, scene: Scene, lexicon: Lexicon) -> tuple[Command, ...] | None:
    """"Face the crate." said as facing its bearing, and the bearing said; None when no place is to be faced."""
    if not lexicon.motion:
        return None
    line = " ".join(re.findall(r"[a-z0-9']+", text.lower().replace("’", "'")))
    body = _CLOSE.sub("", _OPEN.sub("", line))
    frame = next((f for f in sorted(FACE_FRAMES, key=len, reverse=True) if body.startswith(f + " ")), None)
    if frame is None:
        return None
    place = _place(body[len(frame):].strip(), scene, lexicon)
    if place is None:
        return None
    spot = next(s for s in scene.spots if s.name == place)
    x, y = scene.at.pose[0], scene.at.pose[1]
    if math.hypot(spot.x - x, spot.y - y) < 0.3:
        return (Reply(f"I am at {scene.labels.get(place, place)}: there is no way to face it from here."),)
    bearing = round(math.degrees(math.atan2(spot.x - x, spot.y - y))) % 360  # compass: 0 north (+y), 90 east (+x)
    edits = [w for w in line.split()[:3] if w in _EDITS]
    said = f"{edits[0]}, face {bearing} degrees" if edits else f"face {bearing} degrees"
    return (Rehear(said), Reply(f"({scene.labels.get(place, place).capitalize()} is at a bearing of {bearing} degrees.)"))
