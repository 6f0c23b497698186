"""What a motion step of a lesson takes, as the simulator carries it out: a lesson's step written by an older
version in another form ("turn(right,180)", where this one keeps turn(-180)) is nothing it can do, and is named
so at start-up rather than failing when the lesson is used."""
from __future__ import annotations

from planner.scripts import Call
from sim2d.catalog import DIRECTIONS, GRID_MOVE, HEADING_WORDS

# Each motion primitive -> what each of its arguments must be, in order, as the simulator reads them.
SHAPES: dict[str, tuple[str, ...]] = {
    "turn": ("degrees",), "drive": ("metres",), "face": ("heading",), "goThrough": ("place",),
    "takePicture": (), GRID_MOVE: ("direction", "count"),
}
# How each kind of argument is said back when a step has another.
_SAID = {"degrees": "an angle in degrees", "metres": "a distance in metres", "heading": "a compass heading",
         "place": "a place", "direction": "a grid direction (up, down, left, right)", "count": "a number of squares"}


def wrong_motion_step(step: Call) -> str | None:
    """Why `step`, a motion primitive's, cannot be carried out (its number of arguments or one of them); None
    when it can, or it is no motion primitive. A parameter (?x) may be anything: its use says what it is."""
    shape = SHAPES.get(step.name)
    if shape is None:
        return None
    if len(step.args) != len(shape):
        return f"its step {step} takes {len(shape)} {'thing' if len(shape) == 1 else 'things'}, not {len(step.args)}"
    for arg, kind in zip(step.args, shape):
        if not arg.startswith("?") and not _fits(arg, kind):
            return f"its step {step} needs {_SAID[kind]} where it has '{arg}'"
    return None


def _fits(arg: str, kind: str) -> bool:
    match kind:
        case "degrees" | "metres" | "count":
            return _number(arg)
        case "heading":
            return _number(arg) or arg in HEADING_WORDS
        case "direction":
            return arg in DIRECTIONS
        case _:
            return not _number(arg)


def _number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True
