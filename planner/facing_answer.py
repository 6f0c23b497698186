"""The answer to "Which way are you facing?": the compass heading the world's facts say (the building), else the
one nearest the robot's pose, with its bearing when it lies between two of the eight headings."""
from __future__ import annotations

import math

from planner.dialogue import Scene
from sim2d.catalog import HEADINGS


def facing_answer(scene: Scene) -> str:
    said = next((f[2] for f in scene.at.facts if f[:2] == ("facing", "robot")), None)
    if said is not None:
        return f"I am facing {said}."
    bearing = round(90 - math.degrees(scene.at.pose[2])) % 360  # the pose's heading: 0 east, anticlockwise
    nearest = min(HEADINGS, key=lambda h: min(abs(h.bearing - bearing), 360 - abs(h.bearing - bearing)))
    if min(abs(nearest.bearing - bearing), 360 - abs(nearest.bearing - bearing)) <= 2:
        return f"I am facing {nearest.word}."
    return f"I am facing about {nearest.word}, at a bearing of {bearing} degrees."
