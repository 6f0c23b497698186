"""Where the robot will stand, and which way it will face, once the motions under way and waiting are done: what
"the next doorway on your left" is read from when it is said while a drive is still under way ("Go forward six
metres." "Go to the next doorway on your left.": the doorway on the left of where the six metres end)."""
from __future__ import annotations

import math
from typing import Mapping

from nlu.semantics import Instruction
from planner.dialogue import Conversation, Scene


def pose_when_done(scene: Scene, talk: Conversation) -> tuple[float, float, float]:
    """x, y and the heading in degrees (0 = +x) once every part under way or waiting is done; the pose now when
    nothing is. A part is followed from where it began (its start pose), so a drive half done counts whole."""
    x, y, a = scene.at.pose
    pose = (x, y, math.degrees(a) % 360)
    live = talk.live(scene.pending)
    if not live:
        return pose
    began = live[0].task.start_pose
    if began is not None and len(began) >= 3:
        pose = (began[0], began[1], math.degrees(began[2]) % 360)
    spots = {s.name: (s.x, s.y) for s in scene.spots}
    for part in live:
        pose = _after(part.said, pose, spots)
    return pose


def _after(said: Instruction, pose: tuple[float, float, float], spots: Mapping[str, tuple[float, float]]
           ) -> tuple[float, float, float]:
    x, y, heading = pose
    args = {a.sem_type: a.symbol for a in said.args}
    number = _number
    if said.action == "drive":
        d = number(args.get("distance")) * (number(args.get("sense"), 1.0) or 1.0)
        return x + d * math.cos(math.radians(heading)), y + d * math.sin(math.radians(heading)), heading
    if said.action == "turn":
        sign = -1.0 if args.get("direction") == "right" else 1.0
        return x, y, (heading + sign * number(args.get("angle"), 90.0)) % 360
    if said.action == "face":
        return x, y, (90.0 - number(args.get("heading"))) % 360  # a compass bearing: 0 north is +y
    if said.action == "driveHeading":
        h = (90.0 - number(args.get("heading"))) % 360
        d = number(args.get("distance"))
        return x + d * math.cos(math.radians(h)), y + d * math.sin(math.radians(h)), h
    place = next((spots[s] for s in args.values() if s in spots), None)
    if said.action == "goTo" and place is not None and math.hypot(place[0] - x, place[1] - y) > 0.1:
        return place[0], place[1], math.degrees(math.atan2(place[1] - y, place[0] - x)) % 360
    return pose


def _number(text: str | None, default: float = 0.0) -> float:
    try:
        return float(text) if text is not None else default
    except ValueError:
        return default
