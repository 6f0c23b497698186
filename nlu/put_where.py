"""Where a thing put down goes, said after it: "Put it down." ... "On the Beta desk, please." A putting down said
without a place is put where the robot is; the place said next is where it was meant to go, so it becomes the
step's place (in a lesson too: "Put it down." "On the Beta desk." is one step, put on the Beta desk)."""
from __future__ import annotations

from dataclasses import replace

from nlu.semantics import Arg, Instruction

_PUT = "placeObject"


def with_place(old: Instruction, part: Arg) -> Instruction | None:
    """`old` (a putting down with no place) with `part` (a place) as its place; None when it is no such pair."""
    if old.action != _PUT or len(old.args) != 1 or part.sem_type != "location":
        return None
    return replace(old, args=(*old.args, replace(part, role=part.role or "on")))
