"""The room the robot will be in once what is under way is done: what "leave the room" and "go back the way you
came" mean when said before it gets there."""
from __future__ import annotations

from planner.dialogue import Conversation, Scene


def room_after(scene: Scene, talk: Conversation | None) -> str | None:
    """The room the robot will be in once what is under way is done ("Go to the office." "Now leave the room."
    said before it gets there: the office), else the room it is in."""
    here = next((f[2] for f in scene.at.facts if f[:2] == ("in", "robot")), None)
    if not scene.pending or talk is None or not talk.parts:
        return here
    ways, stands = scene.at.relations.get("way_out", {}), scene.at.relations.get("room", {})
    going = [a.symbol for a in talk.parts[-1].said.args if a.symbol in ways or a.symbol in stands]
    return (going[-1] if going[-1] in ways else stands[going[-1]]) if going else here
