"""The navigation side of a lesson's steps said by a room's relations ("go to its doorway", "leave through the way
out", "go through the kitchen's door", "exit by the doorway of the lab"): what such a step says, read into a
WayStep, and which doorway it names once the room is known, said plainly so it is taken like any going. The
teaching code (planner/teaching*.py) calls these when a lesson is said over a room ("To air a room, go to its
doorway, ..."): `way_step` when the step is heard, `way_place` and `said_plainly` when the lesson is used on a
room, or on a thing in one ("air the kitchen" -> "go to the kitchen doorway.")."""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Mapping

_OPEN = r"^(?:(?:then|and|now|first|next|after that|finally|last|lastly|please|just|so)\s+)*"
_TO = r"(?P<verb>go to|go over to|head to|walk to|drive to|move to|go up to|stand at|stop at|wait at|go through|" \
      r"pass through|walk through|drive through|head through|exit through|exit by|exit via|leave through|leave by|" \
      r"leave via|go out through|go out by|go out via|go out|head out through|head out by|get out through|" \
      r"get out by|come out through|take)\s+"
_DOOR = r"(?:doorway|door|entrance|entry|way in|exit)"
_ITS = re.compile(_OPEN + _TO + rf"(?:its|the room's|that room's|this room's)\s+{_DOOR}(?:\s+again)?$")
_NAMED = re.compile(_OPEN + _TO + rf"(?:the\s+(?P<a>[a-z]+)'s\s+{_DOOR}|the\s+{_DOOR}\s+(?:of|to|into|for)\s+"
                    r"(?:the\s+)?(?P<b>[a-z]+))$")
_OUT = re.compile(_OPEN + r"(?:(?:go|head|leave|exit|get|come|walk|drive|move)\s+)?(?:out\s+)?(?:through|by|via)?\s*"
                  r"the way out$|" + _OPEN + r"(?:leave|exit|get out of|go out of|head out of)\s+the room$")
_THROUGH = ("through", "exit", "leave", "out", "pass", "take")


@dataclass(frozen=True)
class WayStep:
    """A step going by a room's relation: `relation` "doorway" (the doorway of the room said, `of`; None: the
    lesson's own room or thing, "its") or "way_out" (the doorway of the room the robot is in when it runs);
    `through`: going through it, not only to it."""

    relation: str
    of: str | None
    through: bool


def way_step(text: str) -> WayStep | None:
    """What a lesson's step says of a room's doorway or way out, or None when it says neither."""
    said = " ".join(re.findall(r"[a-z']+", text.lower().replace("’", "'")))
    m = _ITS.match(said)
    if m:
        return WayStep("doorway", None, any(w in m["verb"] for w in _THROUGH))
    m = _NAMED.match(said)
    if m:
        return WayStep("doorway", m["a"] or m["b"], any(w in m["verb"] for w in _THROUGH))
    if _OUT.match(said):
        return WayStep("way_out", None, True)
    return None


def way_place(step: WayStep, room: str | None, relations: Mapping[str, Mapping[str, str]], here: str | None,
              labels: Mapping[str, str] | None = None) -> str | None:
    """The doorway the step names: of `room` (the lesson's room, or a thing standing in one: the room it is in),
    or of the room the step names (by symbol or by its name in `labels`); for the way out, of the room the robot
    is in (`here`). None when that room has no one doorway."""
    doorways = relations.get("doorway", {})
    if step.relation == "way_out":
        return relations.get("way_out", {}).get(here or "")
    if step.of is None:
        return doorways.get(room or "")
    named = [s for s, label in (labels or {}).items() if label.lower().removeprefix("the ") == step.of]
    return doorways.get(step.of) or next((doorways[s] for s in named if s in doorways), None)


def said_plainly(step: WayStep, doorway: str, labels: Mapping[str, str]) -> str:
    """The step said in the grammar's words with the doorway it names: "go through the kitchen doorway."."""
    return f"go {'through' if step.through else 'to'} {labels.get(doorway, doorway)}."
