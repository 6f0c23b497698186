"""A picture of a place ("take a picture of the shovel", "snap a pic of the exit sign"): the camera shows what is in
view, so the robot first says what it can see. A place in another room cannot be in view from here: said so, with
where it is, and nothing done (never "OK." for a picture that would not show it). A place in the room but off to
one side: the robot turns to face it, then takes the picture. One in view: the picture, as asked."""
from __future__ import annotations

import math
import re

from nlu.going_forms import plain_going
from nlu.lexicon import Lexicon
from nlu.motion_words import PICTURE_OF
from planner.dialogue import Command, Rehear, Reply, Scene
from planner.facing import _place

VIEW_HALF_ANGLE = 30.0  # degrees either side of the heading the camera sees (sim2d/camera.py VIEW_ANGLE / 2)
VIEW_RANGE = 10.0  # metres (sim2d/camera.py)
_OPEN = re.compile(r"^(?:(?:please|ok|okay|now|just|so|alright|robot|hey|can you|could you|would you|and|then|um|uh|"
                   r"oh|i want you to|go ahead and|yo)\s+)*")
_CLOSE = re.compile(r"(?:\s+(?:please|now|then|thanks|thank you|for me|for us))+$")


def said_as_picture(text: str, scene: Scene, lexicon: Lexicon) -> tuple[Command, ...] | None:
    """What a picture of a place asks for, or None when the line asks no picture of a place the world has."""
    if not lexicon.motion:
        return None
    line = " ".join(re.findall(r"[a-z0-9']+", (plain_going(text, True) or text).lower().replace("’", "'")))
    body = _CLOSE.sub("", _OPEN.sub("", line))
    frame = next((f for f in sorted(PICTURE_OF, key=len, reverse=True) if body.startswith(f + " ")), None)
    place = _place(body[len(frame):].strip(), scene, lexicon) if frame is not None else None
    spot = next((s for s in scene.spots if s.name == place), None)
    if place is None or spot is None:
        return None
    label = scene.labels.get(place, place)
    stands = scene.at.relations.get("room", {})
    here = next((f[2] for f in scene.at.facts if f[:2] == ("in", "robot")), None)
    if place in stands and here is not None and stands[place] != here:
        return (Reply(f"I can't see {label} from here: it is in {scene.labels.get(stands[place], stands[place])}, "
                      f"and I am in {scene.labels.get(here, here)}."),)
    x, y, heading = scene.at.pose
    distance = math.hypot(spot.x - x, spot.y - y)
    if distance > VIEW_RANGE:
        return (Reply(f"{label.capitalize()} is too far away to see from here ({distance:.0f} metres)."),)
    off = (math.degrees(math.atan2(spot.y - y, spot.x - x) - heading) + 180) % 360 - 180
    if abs(off) <= VIEW_HALF_ANGLE or distance < 0.3:
        return None  # in view: the picture, as asked
    bearing = round(math.degrees(math.atan2(spot.x - x, spot.y - y))) % 360  # compass: 0 north (+y), 90 east (+x)
    return (Rehear(f"face {bearing} degrees and then take a picture"),
            Reply(f"(I turn to face {label} first: it is at a bearing of {bearing} degrees.)"))
