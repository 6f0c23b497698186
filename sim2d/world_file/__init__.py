"""Load world descriptions (TOML files) into frozen dataclasses, with FILE:LINE errors."""

from __future__ import annotations

import os
import re
import tomllib
from importlib import resources
from importlib.resources.abc import Traversable
from pathlib import Path
from typing import Any

from ..files import loads_toml, read_text, shown, why_unread
from .bodies import Bodies
from .checks import BOUNDS_MARGIN, check_possible
from .names import check_object_labels, check_place_labels, read_meals, read_synonyms
from .sections import (
    DOOR_CLEAR, DOOR_ON_LINE, OBJECT_TYPES, SIZE_WORDS, TOOL_USES, read_bounds, read_conveyor, read_objects,
    TOP_KEYS, read_places, read_robot, read_walls,
)
from .shapes import ROBOT_RADIUS
from .spec import (
    DOORWAY, ConveyorSpec, MealSpec, ObjectSpec, PlaceSpec, RobotSpec, WallSpec, WorldSpec, ZoneSpec,
)
from .table import LIMIT, Lines, Table, WorldError, at_most

__all__ = [
    "BOUNDS_MARGIN", "DOORWAY", "DOOR_CLEAR", "DOOR_ON_LINE", "LIMIT", "OBJECT_TYPES", "ROBOT_RADIUS", "SIZE_WORDS",
    "TOOL_USES", "ConveyorSpec", "MealSpec", "ObjectSpec", "PlaceSpec", "RobotSpec", "WallSpec", "WorldError",
    "WorldSpec", "ZoneSpec", "list_worlds", "load_world_spec", "parse_world",
]

_WORLDS_DIR = "worlds"
MAX_WORLD_BYTES = 1 << 20  # the shipped worlds are under 20 KB; a world file is at most a megabyte


def _shipped() -> Traversable:
    return resources.files("sim2d").joinpath(_WORLDS_DIR)


def list_worlds() -> list[str]:
    """Names of the worlds shipped in sim2d/worlds/."""
    return sorted(p.name[: -len(".toml")] for p in _shipped().iterdir() if p.name.endswith(".toml"))


def load_world_spec(name_or_path: str | os.PathLike[str]) -> WorldSpec:
    """Load a shipped world by bare name ("office") or any world file by path."""
    s = os.fspath(name_or_path)
    if isinstance(name_or_path, os.PathLike) or os.sep in s or "/" in s or s.endswith(".toml"):
        try:  # bounded and non-blocking: a named pipe, a device or a directory is refused at once, with a word
            text = read_text(s, MAX_WORLD_BYTES)
        except FileNotFoundError:
            raise WorldError("no such file", file=shown(s)) from None
        except (OSError, UnicodeDecodeError) as e:  # unreadable, or not text: said, not a traceback
            raise WorldError(why_unread(s, e), file=shown(s)) from None
        return parse_world(text, s)
    if s.lower() not in list_worlds():  # looked up among the names, never as a path: 5,000 characters is no name
        raise WorldError(f"no world named {shown(s)!r} (known: {', '.join(list_worlds())})")
    res = _shipped().joinpath(f"{s.lower()}.toml")  # "Office" is the office: a shipped name ignores case
    return parse_world(res.read_text(encoding="utf-8"), str(res))




def _toml(text: str, file: str) -> dict[str, Any]:
    try:
        return loads_toml(text)  # nesting bounded: tomllib recurses a level at a time
    except tomllib.TOMLDecodeError as e:
        msg = str(e)
        m = re.search(r"line (\d+)", msg)
        raise WorldError(f"syntax error: {msg}", file=file, line=int(m.group(1)) if m else None) from None


def parse_world(text: str, file: str = "<world>") -> WorldSpec:
    """Parse and validate world TOML text; `file` is used in error messages. Besides each key, it checks
    that the world is possible: bodies apart, objects resting on places, the robot free to start and to
    reach every zone, everything inside the bounds (see the schema comment of a shipped world file)."""
    data = _toml(text, file)
    lines = Lines(text)
    top = Table(data, "world", file, lines, None)
    top.only(TOP_KEYS)
    name = top.get("name", str)
    description = top.get("description", str, default="")
    grid = top.positive("grid", default=None)
    compass = top.get("compass", bool, default=False, desc="true or false")
    robot, rt = read_robot(top, file, lines)
    conveyor, ct = read_conveyor(top.get("conveyor", dict, default=None), file, lines)
    walls, wall_tables = read_walls(at_most(top, "wall", top.get("wall", list, default=[], desc="an array of [[wall]] tables")), file, lines)
    bounds, bt = read_bounds(top.get("bounds", dict, default=None), file, lines)
    seen: dict[str, str] = {}  # one namespace for places, objects and meals
    place_rows = read_places(at_most(top, "place", top.get("place", list, default=[], desc="an array of [[place]] tables")), seen,
                             conveyor, walls, file, lines)
    places = [p for p, _, _ in place_rows]
    object_rows = read_objects(at_most(top, "object", top.get("object", list, default=[], desc="an array of [[object]] tables")), seen,
                               places, file, lines)
    objects = [o for o, _ in object_rows]
    check_place_labels(places, [t for _, t, _ in place_rows])
    check_object_labels(places, objects, [t for _, t in object_rows])
    meals = read_meals(at_most(top, "meal", top.get("meal", list, default=[], desc="an array of [[meal]] tables")), seen, file, lines)
    synonyms = read_synonyms(top.get("synonyms", dict, default=None), places, objects, file, lines)
    bodies = Bodies(robot, rt, place_rows, object_rows, list(zip(walls, wall_tables)),
                    (conveyor, ct) if conveyor is not None and ct is not None else None)
    return WorldSpec(
        name, description, robot, tuple(places), tuple(objects), file, grid, conveyor=conveyor, meals=meals,
        synonyms=synonyms, walls=walls, compass=compass, bounds=check_possible(bodies, bounds, bt),
    )
