"""One reader per section of a world file: [robot], [conveyor], [[wall]], [bounds], [[place]], [[object]]."""

from __future__ import annotations

from typing import Any

from ..catalog import TOOL_USES as CATALOG_TOOL_USES
from .spec import DOORWAY, ConveyorSpec, ObjectSpec, PlaceSpec, RobotSpec, WallSpec, ZoneSpec
from .table import NUM, Lines, Table, as_written

TOP_KEYS = {"name", "description", "grid", "compass", "bounds", "robot", "conveyor", "wall", "place", "object", "meal",
        "synonyms"}
_BOUNDS = {"x0", "y0", "x1", "y1"}
_ROBOT = {"x", "y", "heading", "overhead"}
_CONVEYOR = {"y", "x0", "x1", "start", "station", "speed", "width", "plates", "exit", "holds"}
_PLACE = {"name", "label", "kind", "x", "y", "width", "depth", "zone", "solid", "carried", "area"}
_AREA = ("x0", "y0", "x1", "y1")
_ZONE = {"x", "y", "radius"}
_OBJECT = {"name", "kind", "type", "colour", "shape", "size", "size_word", "on", "x", "y", "affords", "label", "supply"}
TOOL_USES = tuple(use.verb for use in CATALOG_TOOL_USES)  # what a tool `affords`: the tool primitives' verbs
_WALL = {"x0", "y0", "x1", "y1", "thickness"}
# A doorway's centre lies on a wall's line, within DOOR_ON_LINE of it, and at least DOOR_CLEAR from
# every wall's centre line: a robot 0.5 m across fits through (the gap is then at least 0.6 m wide).
DOOR_ON_LINE = 0.5
DOOR_CLEAR = 0.3
OBJECT_TYPES = ("object", "tool", "food", "workpiece")
SIZE_WORDS = ("small", "large")


def read_walls(raws: list[Any], file: str, lines: Lines) -> tuple[tuple[WallSpec, ...], list[Table]]:
    """[[wall]] tables: segments from (x0, y0) to (x1, y1) the physics makes solid; and their tables."""
    walls: list[WallSpec] = []
    tables: list[Table] = []
    for i, raw in enumerate(raws):
        t = Table(raw, f"wall #{i + 1}", file, lines, lines.header("wall", i))
        t.only(_WALL)
        x0, y0, x1, y1 = (t.get(k, NUM) for k in ("x0", "y0", "x1", "y1"))
        if (x0, y0) == (x1, y1):
            t.fail(f"{t.what}: it has no length (x1, y1 = x0, y0 = {x0!r}, {y0!r})", "x1")
        walls.append(WallSpec(x0, y0, x1, y1, t.positive("thickness", 0.1)))
        tables.append(t)
    return tuple(walls), tables


def check_doorway(t: Table, solid: bool, zone: ZoneSpec, walls: tuple[WallSpec, ...]) -> None:
    """A doorway is a gap in a wall: not solid, its zone centre on some wall's line and clear of all walls."""
    if solid:
        t.fail(f"{t.what}: a doorway is a gap in a wall, so it must have solid = false", "solid")
    if not any(w.line_distance(zone.x, zone.y) <= DOOR_ON_LINE for w in walls):
        t.fail(f"{t.what}: its zone centre ({zone.x!r}, {zone.y!r}) is not on the line of any [[wall]] "
               f"(a doorway is a gap in a wall)", "zone")
    for w in walls:
        if w.distance(zone.x, zone.y) < DOOR_CLEAR:
            t.fail(f"{t.what}: its zone centre ({zone.x!r}, {zone.y!r}) is inside the wall from "
                   f"({w.x0!r}, {w.y0!r}) to ({w.x1!r}, {w.y1!r}); leave a gap at least "
                   f"{2 * DOOR_CLEAR:.1f} m wide", "zone")


def read_conveyor(raw: Any, file: str, lines: Lines) -> tuple[ConveyorSpec | None, Table | None]:
    if raw is None:
        return None, None
    t = Table(raw, "[conveyor]", file, lines, lines.header("conveyor", array=False))
    t.only(_CONVEYOR)
    x0, x1 = t.get("x0", NUM), t.get("x1", NUM)
    if x1 <= x0:
        t.fail(f"[conveyor]: 'x1' must be greater than 'x0' ({x0!r}), not {x1!r}", "x1")
    start, station = t.get("start", NUM), t.get("station", NUM)
    for key, value in (("start", start), ("station", station)):
        if not x0 <= value <= x1:
            t.fail(f"[conveyor]: {key!r} must lie on the belt ({x0!r} to {x1!r}), not {value!r}", key)
    exit_x = t.get("exit", NUM, default=x1)
    if not station < exit_x <= x1:
        t.fail(f"[conveyor]: 'exit' must lie on the belt past the station ({station!r} to {x1!r}), not {exit_x!r}", "exit")
    plates, holds = _count(t, "plates", 1, 1), _count(t, "holds", 0, 0)
    return ConveyorSpec(t.get("y", NUM), x0, x1, start, station, t.positive("speed"), t.positive("width", 0.8),
                        plates, exit_x, holds), t


def _count(t: Table, key: str, default: int, least: int) -> int:
    """A whole number of at least `least` (true and false are not numbers here)."""
    value = t.get(key, int, default=default)
    if isinstance(value, bool) or value < least or value > 1000:
        t.fail(f"{t.what}: {key!r} must be a whole number from {least} to 1000, not {value!r}", key)
    return value


def read_bounds(raw: Any, file: str, lines: Lines) -> tuple[tuple[float, float, float, float] | None, Table | None]:
    """[bounds]: the box everything lies in, {x0, y0} its lower left corner and {x1, y1} its upper right."""
    if raw is None:
        return None, None
    t = Table(raw, "[bounds]", file, lines, lines.header("bounds", array=False))
    t.only(_BOUNDS)
    x0, y0, x1, y1 = (t.get(k, NUM) for k in ("x0", "y0", "x1", "y1"))
    for low, high, value, lowest in (("x0", "x1", x1, x0), ("y0", "y1", y1, y0)):
        if value <= lowest:
            t.fail(f"[bounds]: {high!r} must be greater than {low!r} ({lowest!r}), not {value!r}", high)
    return (x0, y0, x1, y1), t


def read_robot(top: Table, file: str, lines: Lines) -> tuple[RobotSpec, Table]:
    """[robot]: where the robot starts, its heading, and whether it is an overhead arm."""
    rt = Table(top.get("robot", dict), "[robot]", file, lines, lines.header("robot", array=False))
    rt.only(_ROBOT)
    robot = RobotSpec(
        rt.get("x", NUM), rt.get("y", NUM), rt.get("heading", NUM, default=90.0, bounded=False),
        overhead=rt.get("overhead", bool, default=False, desc="true or false"),
    )
    return robot, rt


def read_places(raws: list[Any], seen: dict[str, str], conveyor: ConveyorSpec | None, walls: tuple[WallSpec, ...],
                file: str, lines: Lines) -> list[tuple[PlaceSpec, Table, Table]]:
    """[[place]] tables, each with its table and its zone's table."""
    places: list[tuple[PlaceSpec, Table, Table]] = []
    for i, raw in enumerate(raws):
        t = Table(raw, f"place #{i + 1}", file, lines, lines.header("place", i))
        t.only(_PLACE)
        pname = t.named("place", seen)
        zt = Table(t.get("zone", dict), f"place {pname!r} zone", file, lines, lines.key("zone", t.line))
        zt.only(_ZONE)
        zone = ZoneSpec(zt.get("x", NUM), zt.get("y", NUM), zt.positive("radius"))
        carried = t.get("carried", bool, default=False, desc="true or false")
        solid = t.get("solid", bool, default=not carried, desc="true or false")
        kind = t.get("kind", str)
        if kind == DOORWAY:
            check_doorway(t, solid, zone, walls)
        if carried:
            _check_carried(t, solid, conveyor, [p for p, _, _ in places])
        # a solid place is a box the robot bumps into, so it needs a size; a spot on a map need not;
        # a carried place needs one too, to tell what is on it
        if solid or carried:
            width, depth = t.positive("width"), t.positive("depth")
        else:
            width, depth = t.non_negative("width", 0.0), t.non_negative("depth", 0.0)
        x, y = _place_position(t, conveyor if carried else None)
        place = PlaceSpec(name=pname, label=t.get("label", str), kind=kind, x=x, y=y,
                          width=width, depth=depth, zone=zone, solid=solid, carried=carried, area=_area(t, pname, zone, file, lines))
        places.append((place, t, zt))
    return places


def _area(t: Table, pname: str, zone: ZoneSpec, file: str, lines: Lines) -> tuple[float, float, float, float] | None:
    """A room's area, { x0, y0, x1, y1 } from its lower left corner to its upper right; None when not given."""
    if "area" not in t.data:
        return None
    at = Table(t.get("area", dict), f"place {pname!r} area", file, lines, lines.key("area", t.line))
    at.only(set(_AREA))
    x0, y0, x1, y1 = (at.get(k, NUM) for k in _AREA)
    if not (x0 < x1 and y0 < y1):
        at.fail(f"{at.what}: (x0, y0) must be the lower left corner and (x1, y1) the upper right", "x1")
    if not (x0 <= zone.x <= x1 and y0 <= zone.y <= y1):
        t.fail(f"{t.what}: its zone centre lies outside its area (going to the room must get the robot into it)", "zone")
    return (x0, y0, x1, y1)


def _check_carried(t: Table, solid: bool, conveyor: ConveyorSpec | None, places: list[PlaceSpec]) -> None:
    """A carried place needs a belt, is the only one on it, and is not solid (a static box cannot ride a belt)."""
    if conveyor is None:
        t.fail(f"{t.what}: 'carried' needs a [conveyor] table", "carried")
    rider = next((q.name for q in places if q.carried), None)
    if rider is not None:
        t.fail(f"{t.what}: the conveyor already carries {rider!r}", "carried")
    if solid:
        t.fail(f"{t.what}: a carried place cannot be solid", "solid")


def _place_position(t: Table, belt: ConveyorSpec | None) -> tuple[float, float]:
    """A place's x and y; a carried place (on `belt`) starts where the belt starts, and x and y may repeat that."""
    if belt is None:
        return t.get("x", NUM), t.get("y", NUM)
    x, y = t.get("x", NUM, default=belt.start), t.get("y", NUM, default=belt.y)
    for key, value, want in (("x", x, belt.start), ("y", y, belt.y)):
        if value != want:
            t.fail(f"{t.what}: a carried place starts on the belt at {key} = {want!r}, not {value!r}", key)
    return x, y


def read_objects(raws: list[Any], seen: dict[str, str], places: list[PlaceSpec], file: str,
                 lines: Lines) -> list[tuple[ObjectSpec, Table]]:
    """[[object]] tables, each with its table."""
    by_name = {p.name: p for p in places}
    objects: list[tuple[ObjectSpec, Table]] = []
    for i, raw in enumerate(raws):
        t = Table(raw, f"object #{i + 1}", file, lines, lines.header("object", i))
        t.only(_OBJECT)
        oname = t.named("object", seen)
        on = t.get("on", str, default=None)
        if on is not None:
            if on not in by_name:
                t.fail(f"object {oname!r} is on unknown place {on!r} (known: {', '.join(by_name) or 'none'})", "on")
            # an object `on` a place starts at its centre unless x/y say otherwise
            x = t.get("x", NUM, default=by_name[on].x)
            y = t.get("y", NUM, default=by_name[on].y)
        else:
            x, y = t.get("x", NUM), t.get("y", NUM)
        otype = t.choice("type", OBJECT_TYPES, "object")
        affords = _affords(t, otype)
        objects.append((ObjectSpec(
            name=oname, kind=t.get("kind", str), colour=t.get("colour", str, default=""),
            shape=t.get("shape", str, default="cube"), size=t.positive("size"), on=on, x=x, y=y,
            type=otype, size_word=t.choice("size_word", SIZE_WORDS, None), affords=affords,
            label=t.get("label", str, default=""), supply=_count(t, "supply", 1, 1),
        ), t))
    return objects


def _affords(t: Table, otype: str) -> tuple[str, ...]:
    """A tool's uses (`affords`): each one of TOOL_USES, and only a tool has any."""
    affords = t.get("affords", list, default=[], desc="an array of tool uses")
    for use in affords:
        if use not in TOOL_USES:
            t.fail(f"{t.what}: 'affords' holds {as_written(use)}, not one of {', '.join(TOOL_USES)}", "affords")
    if affords and otype != "tool":
        t.fail(f"{t.what}: only a tool affords uses (type = \"tool\")", "affords")
    return tuple(affords)
