"""Going by where the robot is or was: "leave the room" goes out through the doorway of the room it is in (or
of the room named, "get out of the kitchen"); "go back where you were" goes to where the last task began. Each
is said plainly as the going there, so it is taken, done and corrected like any."""
from __future__ import annotations

import re

from nlu.motion_words import BACK_WHERE, LEAVE_FRAMES, ROOM_WORDS
from dataclasses import replace

from nlu.lexicon import Lexicon
from nlu.understand import understand
from planner.rooms_after import room_after
from planner.way_back import way_back
from planner.dialogue import Ask, Command, Conversation, Reply, Scene

_OPEN = re.compile(r"^(?:(?:please|ok|okay|now|just|so|alright|robot|hey|can you|could you|would you|and|then|"
                   r"no|sorry|wait|actually|um|uh)\s+)*")
_CLOSE = re.compile(r"(?:\s+(?:please|now|then|thanks|thank you|for me|again))+$")


def _words(text: str) -> str:
    said = " ".join(re.findall(r"[a-z0-9']+", text.lower().replace("’", "'")))
    return _CLOSE.sub("", _OPEN.sub("", said))


def said_as_going(text: str, scene: Scene, talk: Conversation, motion: bool = True) -> str | None:
    """The going `text` asks for, said plainly ("go through the kitchen doorway."), or None when it asks none."""
    said = _words(text)
    ways = scene.at.relations.get("way_out", {})  # each room with one doorway, to it
    rooms = {scene.labels.get(symbol, symbol).removeprefix("the "): symbol for symbol in ways}
    for frame in sorted(LEAVE_FRAMES, key=len, reverse=True):
        if said == frame or said.startswith(frame + " "):
            rest = said[len(frame):].strip()
            rest = rest.removeprefix("the ") if rest not in ROOM_WORDS else rest
            if rest and rest not in ROOM_WORDS and rest not in rooms:
                return None
            here = room_after(scene, talk)
            room = rooms.get(rest, here)
            door = ways.get(room or "")
            if door is None or room != here:
                return None
            return f"go through {scene.labels.get(door, door)}."
    back = way_back(text, scene, talk, motion)  # "go back the way you came": where the last task began
    if back is not None:
        return back
    if said in BACK_WHERE and talk.parts:
        began = talk.parts[-1].task.start_facts or frozenset()
        place = next((f[2] for f in began if f[:2] == ("at", "robot")), None) or \
            next((f[2] for f in began if f[:2] == ("in", "robot")), None)
        return f"go to {scene.labels.get(place, place)}." if place else None
    return None


def which_way_out(text: str, scene: Scene, doorways: list[str], lexicon: Lexicon,
                  talk: Conversation | None = None) -> tuple[Command, ...] | None:
    """"Leave the room." where there are several ways out, asked as a question waiting for its answer, so that
    "the lab doorway", "the one on the left" or "the second" answer it (a going through the doorway picked)."""
    said = no_one_way_out(text, scene, doorways, talk)
    if said is None:
        return None
    ways = tuple(d for d in _WAYS.findall(said.text) if d)
    going = understand("go through the doorway", lexicon).problem
    names = {scene.labels.get(d, d): d for d in doorways}
    offered = tuple(names[w] for w in ways if w in names)
    if going is None or going.pending is None or len(offered) < 2:
        return (said,)
    return (Ask(replace(going, reply=said.text, candidates=offered)), said)


_WAYS = re.compile(r"(the [a-z ]+? doorway)")


def no_one_way_out(text: str, scene: Scene, doorways: list[str], talk: Conversation | None = None) -> Reply | None:
    """"Leave the room." said where there is no one way out (the hallway, with a doorway to each room): said so,
    with the ways there are, nearest first, never a word it does not know. `doorways`: the world's, by symbol."""
    said = _words(text)
    frame = next((f for f in sorted(LEAVE_FRAMES, key=len, reverse=True) if said == f or said.startswith(f + " ")), None)
    rest = said[len(frame):].strip() if frame is not None else None
    here = room_after(scene, talk)
    if rest is None or (rest and rest not in ROOM_WORDS and rest.removeprefix("the ") != scene.labels.get(
            here or "", "").removeprefix("the ")):
        return None
    if here is None:
        return Reply("I am not in a room, so there is none to leave.")
    if here in scene.at.relations.get("way_out", {}):
        return None  # one way out: said_as_going takes it
    spots = {s.name: (s.x, s.y) for s in scene.spots}
    ways = sorted((d for d in doorways if d in spots), key=lambda d: (spots[d][0] - scene.robot[0]) ** 2
                  + (spots[d][1] - scene.robot[1]) ** 2)
    if not ways:
        return Reply(f"I see no way out of {scene.labels.get(here, here)}.")
    names = [scene.labels.get(d, d) for d in ways]
    listed = ", ".join(names[:-1]) + " or " + names[-1] if len(names) > 1 else names[0]
    return Reply(f"There is more than one way out of {scene.labels.get(here, here)}: which should I go through, "
                 f"{listed}?")

