"""A lesson's steps as a script's calls: each step said as an instruction becomes the primitives it is carried
out by, with the going put in where the robot would be elsewhere (planner/teaching.py uses it)."""
from __future__ import annotations

from typing import Callable

from nlu import Instruction
from planner.library import PRIMITIVES
from planner.motion import own_steps
from planner.scripts import Call
from sim2d.catalog import MOTION_ACTIONS

Where = Callable[[str], "str | None"]  # the place a thing is on


def step_calls(st: Instruction) -> list[Call]:
    """A step as the script's calls: a motion as the primitives it is carried out by ("turn right 180" is
    turn(-180)), as its steps are run when said."""
    if st.action in MOTION_ACTIONS:
        return [Call(g.name, tuple(g.args)) for g in own_steps(st)]
    return [Call(st.action, tuple(a.symbol or "" for a in st.args))]


# Steps done where a thing is: the thing's argument, whose place the robot must be at (a tool use's workpiece).
_AT_THING = {"graspObject": 0, **{name: 0 for name, schema in PRIMITIVES.items() if schema.call == ("w", "t")}}


def with_moves(calls: list[Call], place: Where) -> list[Call]:
    """A step said as an instruction ("put it on the Alpha desk") is a goal the robot goes to reach; in a
    script each step is a primitive, so the going comes first where the robot would be elsewhere."""
    out: list[Call] = []
    at: str | None = None
    moved: dict[str, str] = {}
    held: set[str] = set()
    for call in calls:
        thing = call.args[0] if call.name == "placeObject" and call.args else None
        source = (moved.get(thing) or place(thing)) if thing and thing not in held else None
        if thing and source:  # "the cereal goes on the plate": put there, it is taken first from where it lies
            if source != at:
                out.append(Call("goTo", (source,)))
                at = source
            out.append(Call("graspObject", (thing,)))
        # what a step other than going or putting down names may be in hand after it (a script's grasp, a tool)
        held = held - {thing} if thing else held if call.name in ("goTo", "approach") else held | set(call.args)
        there = call.args[1] if call.name == "placeObject" and len(call.args) > 1 else \
            (moved.get(call.args[0]) or place(call.args[0])) if call.name in _AT_THING and call.args else None
        if call.name in ("goTo", "approach") and call.args:
            at = call.args[0]
        elif there and there != at:
            out.append(Call("goTo", (there,)))
            at = there
        if call.name == "placeObject" and len(call.args) == 1 and at:  # "put it down": where the robot is
            call = Call(call.name, (call.args[0], at))
        if call.name == "placeObject" and len(call.args) > 1:
            moved[call.args[0]] = call.args[1]
        out.append(call)
    return out
