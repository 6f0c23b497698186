"""Load world descriptions (TOML files) into frozen dataclasses, with FILE:LINE errors."""

from __future__ import annotations

import math
import os
import re
import tomllib
from dataclasses import dataclass, replace
from functools import partial
from collections.abc import Callable
from importlib import resources
from importlib.resources.abc import Traversable
from pathlib import Path
from typing import Any, NoReturn


class WorldError(Exception):
    """A world file could not be loaded; str() is `FILE:LINE: message` when both are known."""

    def __init__(self, message: str, file: str | None = None, line: int | None = None) -> None:
        self.message = message
        self.file = file
        self.line = line
        super().__init__(str(self))

    def __str__(self) -> str:
        if self.file and self.line:
            return f"{self.file}:{self.line}: {self.message}"
        if self.file:
            return f"{self.file}: {self.message}"
        return self.message


@dataclass(frozen=True)
class RobotSpec:
    x: float
    y: float
    heading: float  # degrees, 0 = +x, 90 = +y
    overhead: bool = False  # an arm's gripper moving above the work area: it bumps into nothing


@dataclass(frozen=True)
class ZoneSpec:
    x: float
    y: float
    radius: float


@dataclass(frozen=True)
class PlaceSpec:
    name: str
    label: str
    kind: str
    x: float
    y: float
    width: float  # along x
    depth: float  # along y
    zone: ZoneSpec
    solid: bool = True  # False: a spot on a map with no physical box; the robot drives over it
    carried: bool = False  # carried by the conveyor: x, y and zone are where it starts

    def contains(self, x: float, y: float) -> bool:
        """True if (x, y) lies inside the footprint box."""
        return abs(x - self.x) <= self.width / 2 and abs(y - self.y) <= self.depth / 2


@dataclass(frozen=True)
class ObjectSpec:
    name: str
    kind: str
    colour: str
    shape: str
    size: float
    on: str | None  # place it starts on, or None when given by x/y
    x: float
    y: float
    type: str = "object"  # semantic type for language: one of OBJECT_TYPES
    size_word: str | None = None  # "small" / "large", when language should be able to say so
    affords: tuple[str, ...] = ()  # a tool's uses, its usual one first: ("hit",) for a hammer
    label: str = ""  # a name people call it by, said whole: "seven up", "energy drink"; "" for none


@dataclass(frozen=True)
class ConveyorSpec:
    """A belt along y from x0 to x1; it carries the carried place from `start` to `station`, then stops."""

    y: float
    x0: float
    x1: float
    start: float
    station: float
    speed: float  # m/s
    width: float = 0.8  # across the belt (along y), for drawing


@dataclass(frozen=True)
class WallSpec:
    """A straight wall from (x0, y0) to (x1, y1), `thickness` across; the robot cannot pass it."""

    x0: float
    y0: float
    x1: float
    y1: float
    thickness: float = 0.1

    def distance(self, x: float, y: float) -> float:
        """From (x, y) to the wall's centre line segment."""
        dx, dy = self.x1 - self.x0, self.y1 - self.y0
        t = max(0.0, min(1.0, ((x - self.x0) * dx + (y - self.y0) * dy) / (dx * dx + dy * dy)))
        return math.hypot(x - (self.x0 + t * dx), y - (self.y0 + t * dy))

    def line_distance(self, x: float, y: float) -> float:
        """From (x, y) to the wall's line, extended past its ends (a gap in it lies on this line)."""
        dx, dy = self.x1 - self.x0, self.y1 - self.y0
        return abs((x - self.x0) * dy - (y - self.y0) * dx) / math.hypot(dx, dy)


@dataclass(frozen=True)
class MealSpec:
    name: str
    number: int  # "meal one" -> 1
    foods: tuple[str, ...]  # object names


@dataclass(frozen=True)
class WorldSpec:
    name: str
    description: str
    robot: RobotSpec
    places: tuple[PlaceSpec, ...]
    objects: tuple[ObjectSpec, ...]
    source: str  # file the spec was read from (used in messages)
    grid: float | None = None  # metres per map unit (map worlds), or None
    conveyor: ConveyorSpec | None = None
    meals: tuple[MealSpec, ...] = ()
    # kind -> other nouns people use for it, from [synonyms]: (("desk", ("table",)),); pairs, so the spec stays hashable
    synonyms: tuple[tuple[str, tuple[str, ...]], ...] = ()
    walls: tuple[WallSpec, ...] = ()
    compass: bool = False  # north is +y and people steer by it: facts say which way the robot faces
    # (xmin, ymin, xmax, ymax): everything lies inside; from [bounds], or everything's box grown by BOUNDS_MARGIN
    bounds: tuple[float, float, float, float] | None = None

    def synonyms_of(self, kind: str) -> tuple[str, ...]:
        """Other nouns for things of `kind` ("desk" -> ("table",)); () when the file gives none."""
        return dict(self.synonyms).get(kind, ())

    def place(self, name: str) -> PlaceSpec:
        for p in self.places:
            if p.name == name:
                return p
        raise KeyError(name)

    def meal(self, name: str) -> MealSpec:
        for m in self.meals:
            if m.name == name:
                return m
        raise KeyError(name)


_WORLDS_DIR = "worlds"


def _shipped() -> Traversable:
    return resources.files("sim2d").joinpath(_WORLDS_DIR)


def list_worlds() -> list[str]:
    """Names of the worlds shipped in sim2d/worlds/."""
    return sorted(p.name[: -len(".toml")] for p in _shipped().iterdir() if p.name.endswith(".toml"))


def load_world_spec(name_or_path: str | os.PathLike[str]) -> WorldSpec:
    """Load a shipped world by bare name ("office") or any world file by path."""
    s = os.fspath(name_or_path)
    if isinstance(name_or_path, os.PathLike) or os.sep in s or "/" in s or s.endswith(".toml"):
        path = Path(s)
        if not path.is_file():
            raise WorldError("no such file", file=s)
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError) as e:  # unreadable, or not text: said, not a traceback
            raise WorldError(f"cannot read: {e}", file=s) from None
        return parse_world(text, s)
    res = _shipped().joinpath(f"{s.lower()}.toml")  # "Office" is the office: a shipped name ignores case
    if not res.is_file():
        raise WorldError(f"no world named {s!r} (known: {', '.join(list_worlds())})")
    return parse_world(res.read_text(encoding="utf-8"), str(res))


class _Lines:
    """Finds source lines for tables and keys, since tomllib gives no positions for valid TOML."""

    def __init__(self, text: str) -> None:
        self.lines = text.splitlines()

    def header(self, table: str, index: int = 0, array: bool = True) -> int | None:
        """1-based line of the index-th `[[table]]` (or `[table]`) header."""
        pat = re.compile(r"^\s*\[\[\s*%s\s*\]\]" % re.escape(table) if array else r"^\s*\[\s*%s\s*\]" % re.escape(table))
        seen = 0
        for i, line in enumerate(self.lines):
            if pat.match(line):
                if seen == index:
                    return i + 1
                seen += 1
        return None

    def key(self, key: str, start: int | None) -> int | None:
        """1-based line of `key =` inside the table starting at `start` (top level if None);
        the key may be quoted (`"peanut butter" =`)."""
        pat = re.compile(r"""^\s*(?:%s|"%s"|'%s')\s*=""" % ((re.escape(key),) * 3))
        if start is not None and 0 < start <= len(self.lines):
            # an inline table (`zone = { x = 1.0, ... }`) holds its keys on its own line
            inline = re.compile(r"""=\s*\{(?:.*,)?\s*(?:%s|"%s"|'%s')\s*=""" % ((re.escape(key),) * 3))
            if inline.search(self.lines[start - 1]):
                return start
        begin = start if start is not None else 0  # `start` is 1-based, so this skips the header
        for i in range(begin, len(self.lines)):
            line = self.lines[i]
            if line.lstrip().startswith("[") and i + 1 != start:
                break  # next table: the key is not in this one
            if pat.match(line):
                return i + 1
        return start

    def value(self, value: str, start: int | None, nth: int = 0) -> int | None:
        """1-based line of the nth quoted string `value` at or after line `start`, within its table
        (for one element of an array written over several lines); `start` if not found."""
        pat = re.compile(r"""(["'])%s\1""" % re.escape(value))
        begin = (start or 1) - 1
        seen = 0
        for i in range(begin, len(self.lines)):
            line = self.lines[i]
            if line.lstrip().startswith("[") and i != begin:
                break
            seen += len(pat.findall(line))
            if seen > nth:
                return i + 1
        return start


_NUM = (int, float)


class _Table:
    """Typed access to one TOML table, raising WorldError with the table's line."""

    def __init__(self, data: Any, what: str, file: str, lines: _Lines, line: int | None) -> None:
        self.what, self.file, self.lines, self.line = what, file, lines, line
        if not isinstance(data, dict):
            self.fail(f"{what} must be a table")
        self.data: dict[str, Any] = data

    def fail(self, message: str, key: str | None = None) -> NoReturn:
        raise WorldError(message, file=self.file, line=self.line_of(key))

    def line_of(self, key: str | None) -> int | None:
        """The line of `key =` in this table; its header line when the key is not written."""
        return self.lines.key(key, self.line) if key else self.line

    def get(
        self, key: str, kind: type | tuple[type, ...], default: Any = ..., desc: str = "", bounded: bool = True,
    ) -> Any:
        """The value of `key`, of type `kind`; a number (kind _NUM) must be finite and, when `bounded`,
        within LIMIT of 0."""
        if key not in self.data:
            if default is not ...:
                return default
            self.fail(f"{self.what}: missing key {key!r}")
        value = self.data[key]
        # bool is an int subclass in Python; a true/false where a number belongs is a mistake
        if isinstance(value, bool) and kind in (_NUM, int) or not isinstance(value, kind):
            self.fail(f"{self.what}: {key!r} must be {desc or _kind_name(kind)}, not {_toml(value)}", key)
        if kind is _NUM:
            number: float | int = self.data[key]
            # TOML allows inf and nan, and integers too large for a float; none describes a place
            if isinstance(number, float) and not math.isfinite(number):
                self.fail(f"{self.what}: {key!r} must be a finite number, not {_toml(number)}", key)
            if bounded and abs(number) > LIMIT:
                self.fail(f"{self.what}: {key!r} must be between {-LIMIT:g} and {LIMIT:g}, not {_toml(number)}", key)
            return float(number)
        return value

    def positive(self, key: str, default: Any = ...) -> float:
        value = self.get(key, _NUM, default=default, bounded=False)
        if value is not None and value <= 0:
            self.fail(f"{self.what}: {key!r} must be positive, not {value!r}", key)
        return self._at_most_limit(key, value)

    def non_negative(self, key: str, default: float) -> float:
        value = self.get(key, _NUM, default=default, bounded=False)
        if value < 0:
            self.fail(f"{self.what}: {key!r} must not be negative, not {value!r}", key)
        return self._at_most_limit(key, value)

    def _at_most_limit(self, key: str, value: Any) -> Any:
        if value is not None and value > LIMIT:
            self.fail(f"{self.what}: {key!r} must be at most {LIMIT:g}, not {value!r}", key)
        return value

    def choice(self, key: str, options: tuple[str, ...], default: Any) -> Any:
        value = self.get(key, str, default=default)
        if value is not None and value not in options:
            self.fail(f"{self.what}: {key!r} must be one of {', '.join(options)}, not {value!r}", key)
        return value

    def named(self, table: str, seen: dict[str, str]) -> str:
        """The table's name, unique among places, objects and meals (one namespace); `seen` records it."""
        name = self.get("name", str)
        self.what = f"{table} {name!r}"  # name it in later messages; it is easier to find than #N
        if name in seen:
            self.fail(f"duplicate name {name!r} (already used by {seen[name]})", "name")
        seen[name] = ("an " if table[0] in "aeiou" else "a ") + table
        return name

    def only(self, allowed: set[str]) -> None:
        """Reject unknown keys, which are usually typos (`color` for `colour`)."""
        for key in self.data:
            if key in allowed:
                continue
            expected = ", ".join(sorted(allowed))
            # an unknown table ([[meal]]) has no `key =` line, so point at its header instead
            header = self.lines.header(key) or self.lines.header(key, array=False)
            if isinstance(self.data[key], (dict, list)) and header is not None:
                raise WorldError(f"{self.what}: unknown table {key!r} (expected one of: {expected})", self.file, header)
            self.fail(f"{self.what}: unknown key {key!r} (expected one of: {expected})", key)


def _toml(value: Any) -> str:
    """A value as it was written in TOML, for messages."""
    return str(value).lower() if isinstance(value, bool) else repr(value)


def _kind_name(kind: type | tuple[type, ...]) -> str:
    if kind is _NUM:
        return "a number"
    return {str: "a string", dict: "a table", list: "an array", bool: "true or false"}.get(kind, str(kind))  # type: ignore[arg-type]


_TOP = {"name", "description", "grid", "compass", "bounds", "robot", "conveyor", "wall", "place", "object", "meal",
        "synonyms"}
_BOUNDS = {"x0", "y0", "x1", "y1"}
_ROBOT = {"x", "y", "heading", "overhead"}
_CONVEYOR = {"y", "x0", "x1", "start", "station", "speed", "width"}
_PLACE = {"name", "label", "kind", "x", "y", "width", "depth", "zone", "solid", "carried"}
_ZONE = {"x", "y", "radius"}
_OBJECT = {"name", "kind", "type", "colour", "shape", "size", "size_word", "on", "x", "y", "affords", "label"}
TOOL_USES = ("turn", "hit", "tighten", "loosen")  # the tool primitives, turnWith ... loosenWith
_MEAL = {"name", "number", "foods"}
_WALL = {"x0", "y0", "x1", "y1", "thickness"}
DOORWAY = "doorway"  # the kind of a place that is a gap in a wall (goTo routes through them)
# A doorway's centre lies on a wall's line, within DOOR_ON_LINE of it, and at least DOOR_CLEAR from
# every wall's centre line: a robot 0.5 m across fits through (the gap is then at least 0.6 m wide).
DOOR_ON_LINE = 0.5
DOOR_CLEAR = 0.3

# Every number in a file is finite, and all but a heading lie within LIMIT of 0 (metres, for lengths).
LIMIT = 1e4
ROBOT_RADIUS = 0.25  # as in sim2d.world (which imports this module): the robot is a circle this big
BOUNDS_MARGIN = 1.0  # computed bounds: the box around everything, grown by this much on each side
OBJECT_TYPES = ("object", "tool", "food", "workpiece")
SIZE_WORDS = ("small", "large")


def parse_world(text: str, file: str = "<world>") -> WorldSpec:
    """Parse and validate world TOML text; `file` is used in error messages. Besides each key, it checks
    that the world is possible: bodies apart, objects resting on places, the robot free to start and to
    reach every zone, everything inside the bounds (see the schema comment of a shipped world file)."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        msg = str(e)
        m = re.search(r"line (\d+)", msg)
        raise WorldError(f"syntax error: {msg}", file=file, line=int(m.group(1)) if m else None) from None
    lines = _Lines(text)
    top = _Table(data, "world", file, lines, None)
    top.only(_TOP)
    name = top.get("name", str)
    description = top.get("description", str, default="")
    grid = top.positive("grid", default=None)
    compass = top.get("compass", bool, default=False, desc="true or false")

    rt = _Table(top.get("robot", dict), "[robot]", file, lines, lines.header("robot", array=False))
    rt.only(_ROBOT)
    robot = RobotSpec(
        rt.get("x", _NUM), rt.get("y", _NUM), rt.get("heading", _NUM, default=90.0, bounded=False),
        overhead=rt.get("overhead", bool, default=False, desc="true or false"),
    )
    conveyor, ct = _conveyor(top.get("conveyor", dict, default=None), file, lines)
    walls, wall_tables = _walls(top.get("wall", list, default=[], desc="an array of [[wall]] tables"), file, lines)
    bounds, bt = _bounds(top.get("bounds", dict, default=None), file, lines)

    places: list[PlaceSpec] = []
    place_tables: list[_Table] = []
    zone_tables: list[_Table] = []
    seen: dict[str, str] = {}
    for i, raw in enumerate(top.get("place", list, default=[], desc="an array of [[place]] tables")):
        t = _Table(raw, f"place #{i + 1}", file, lines, lines.header("place", i))
        t.only(_PLACE)
        pname = t.named("place", seen)
        zt = _Table(t.get("zone", dict), f"place {pname!r} zone", file, lines, lines.key("zone", t.line))
        zt.only(_ZONE)
        zone = ZoneSpec(zt.get("x", _NUM), zt.get("y", _NUM), zt.positive("radius"))
        carried = t.get("carried", bool, default=False, desc="true or false")
        solid = t.get("solid", bool, default=not carried, desc="true or false")
        kind = t.get("kind", str)
        if kind == DOORWAY:
            _check_doorway(t, solid, zone, walls)
        if carried:
            if conveyor is None:
                t.fail(f"{t.what}: 'carried' needs a [conveyor] table", "carried")
            rider = next((q.name for q in places if q.carried), None)
            if rider is not None:
                t.fail(f"{t.what}: the conveyor already carries {rider!r}", "carried")
            if solid:  # a static box cannot ride a belt
                t.fail(f"{t.what}: a carried place cannot be solid", "solid")
        # a solid place is a box the robot bumps into, so it needs a size; a spot on a map need not;
        # a carried place needs one too, to tell what is on it
        if solid or carried:
            width, depth = t.positive("width"), t.positive("depth")
        else:
            width, depth = t.non_negative("width", 0.0), t.non_negative("depth", 0.0)
        if carried:
            assert conveyor is not None
            # it starts where the belt starts; x and y may repeat that, for readability
            x, y = t.get("x", _NUM, default=conveyor.start), t.get("y", _NUM, default=conveyor.y)
            for key, value, want in (("x", x, conveyor.start), ("y", y, conveyor.y)):
                if value != want:
                    t.fail(f"{t.what}: a carried place starts on the belt at {key} = {want!r}, not {value!r}", key)
        else:
            x, y = t.get("x", _NUM), t.get("y", _NUM)
        places.append(PlaceSpec(
            name=pname, label=t.get("label", str), kind=kind, x=x, y=y,
            width=width, depth=depth, zone=zone, solid=solid, carried=carried,
        ))
        place_tables.append(t)
        zone_tables.append(zt)
    by_name = {p.name: p for p in places}

    objects: list[ObjectSpec] = []
    object_tables: list[_Table] = []
    for i, raw in enumerate(top.get("object", list, default=[], desc="an array of [[object]] tables")):
        t = _Table(raw, f"object #{i + 1}", file, lines, lines.header("object", i))
        t.only(_OBJECT)
        oname = t.named("object", seen)
        on = t.get("on", str, default=None)
        if on is not None:
            if on not in by_name:
                t.fail(f"object {oname!r} is on unknown place {on!r} (known: {', '.join(by_name) or 'none'})", "on")
            # an object `on` a place starts at its centre unless x/y say otherwise
            x = t.get("x", _NUM, default=by_name[on].x)
            y = t.get("y", _NUM, default=by_name[on].y)
        else:
            x, y = t.get("x", _NUM), t.get("y", _NUM)
        otype = t.choice("type", OBJECT_TYPES, "object")
        affords = t.get("affords", list, default=[], desc="an array of tool uses")
        for use in affords:
            if use not in TOOL_USES:
                t.fail(f"{t.what}: 'affords' holds {_toml(use)}, not one of {', '.join(TOOL_USES)}", "affords")
        if affords and otype != "tool":
            t.fail(f"{t.what}: only a tool affords uses (type = \"tool\")", "affords")
        objects.append(ObjectSpec(
            name=oname, kind=t.get("kind", str), colour=t.get("colour", str, default=""),
            shape=t.get("shape", str, default="cube"), size=t.positive("size"), on=on, x=x, y=y,
            type=otype, size_word=t.choice("size_word", SIZE_WORDS, None), affords=tuple(affords),
            label=t.get("label", str, default=""),
        ))
        object_tables.append(t)
    _check_object_labels(places, objects, object_tables)

    meals = _meals(top.get("meal", list, default=[], desc="an array of [[meal]] tables"), seen, file, lines)
    synonyms = _synonyms(top.get("synonyms", dict, default=None), places, objects, file, lines)
    bodies = _Bodies(
        robot, rt, list(zip(places, place_tables, zone_tables)), list(zip(objects, object_tables)),
        list(zip(walls, wall_tables)), (conveyor, ct) if conveyor is not None and ct is not None else None,
    )
    _check_bodies(bodies)
    if bounds is None:
        bounds = _grow(bodies.extent(), BOUNDS_MARGIN)
    else:
        assert bt is not None
        _check_inside(bodies, bounds, bt)
    _check_zones(bodies, bounds)
    return WorldSpec(
        name, description, robot, tuple(places), tuple(objects), file, grid, conveyor=conveyor, meals=meals,
        synonyms=synonyms, walls=walls, compass=compass, bounds=bounds,
    )


def _walls(raws: list[Any], file: str, lines: _Lines) -> tuple[tuple[WallSpec, ...], list[_Table]]:
    """[[wall]] tables: segments from (x0, y0) to (x1, y1) the physics makes solid; and their tables."""
    walls: list[WallSpec] = []
    tables: list[_Table] = []
    for i, raw in enumerate(raws):
        t = _Table(raw, f"wall #{i + 1}", file, lines, lines.header("wall", i))
        t.only(_WALL)
        x0, y0, x1, y1 = (t.get(k, _NUM) for k in ("x0", "y0", "x1", "y1"))
        if (x0, y0) == (x1, y1):
            t.fail(f"{t.what}: it has no length (x1, y1 = x0, y0 = {x0!r}, {y0!r})", "x1")
        walls.append(WallSpec(x0, y0, x1, y1, t.positive("thickness", 0.1)))
        tables.append(t)
    return tuple(walls), tables


def _check_doorway(t: _Table, solid: bool, zone: ZoneSpec, walls: tuple[WallSpec, ...]) -> None:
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


def _conveyor(raw: Any, file: str, lines: _Lines) -> tuple[ConveyorSpec | None, _Table | None]:
    if raw is None:
        return None, None
    t = _Table(raw, "[conveyor]", file, lines, lines.header("conveyor", array=False))
    t.only(_CONVEYOR)
    x0, x1 = t.get("x0", _NUM), t.get("x1", _NUM)
    if x1 <= x0:
        t.fail(f"[conveyor]: 'x1' must be greater than 'x0' ({x0!r}), not {x1!r}", "x1")
    start, station = t.get("start", _NUM), t.get("station", _NUM)
    for key, value in (("start", start), ("station", station)):
        if not x0 <= value <= x1:
            t.fail(f"[conveyor]: {key!r} must lie on the belt ({x0!r} to {x1!r}), not {value!r}", key)
    return ConveyorSpec(t.get("y", _NUM), x0, x1, start, station, t.positive("speed"), t.positive("width", 0.8)), t


def _bounds(raw: Any, file: str, lines: _Lines) -> tuple[tuple[float, float, float, float] | None, _Table | None]:
    """[bounds]: the box everything lies in, {x0, y0} its lower left corner and {x1, y1} its upper right."""
    if raw is None:
        return None, None
    t = _Table(raw, "[bounds]", file, lines, lines.header("bounds", array=False))
    t.only(_BOUNDS)
    x0, y0, x1, y1 = (t.get(k, _NUM) for k in ("x0", "y0", "x1", "y1"))
    for low, high, value, lowest in (("x0", "x1", x1, x0), ("y0", "y1", y1, y0)):
        if value <= lowest:
            t.fail(f"[bounds]: {high!r} must be greater than {low!r} ({lowest!r}), not {value!r}", high)
    return (x0, y0, x1, y1), t


def _meals(raws: list[Any], seen: dict[str, str], file: str, lines: _Lines) -> tuple[MealSpec, ...]:
    """[[meal]] tables: a named, numbered set of foods (object names) to put on the plate."""
    objects = [n for n, what in seen.items() if what == "an object"]
    meals: list[MealSpec] = []
    for i, raw in enumerate(raws):
        t = _Table(raw, f"meal #{i + 1}", file, lines, lines.header("meal", i))
        t.only(_MEAL)
        mname = t.named("meal", seen)
        number = t.get("number", int, desc="a whole number")
        if number <= 0:
            t.fail(f"{t.what}: 'number' must be positive, not {number!r}", "number")
        for m in meals:
            if m.number == number:
                t.fail(f"{t.what}: number {number} is already meal {m.name!r}", "number")
        foods = t.get("foods", list, desc="an array of object names")
        if not foods:
            t.fail(f"{t.what}: 'foods' must name at least one object", "foods")
        at = lines.key("foods", t.line)
        for food in foods:
            if not isinstance(food, str):
                t.fail(f"{t.what}: 'foods' must be an array of object names, not {_toml(foods)}", "foods")
            line = lines.value(food, at)  # the element's own line when the array spans several
            if food not in objects:
                known = ", ".join(objects) or "none"
                raise WorldError(f"{t.what} names unknown object {food!r} (known: {known})", file, line)
            if foods.count(food) > 1:
                raise WorldError(f"{t.what} names {food!r} twice", file, line)
        meals.append(MealSpec(mname, number, tuple(foods)))
    return tuple(meals)


_NOUN = re.compile(r"[a-z]+(?: [a-z]+)*")  # lowercase words, one space apart: "table", "work table"


_LABEL = re.compile(r"[A-Za-z]+(?: [A-Za-z]+)*")  # words of letters, one space apart: "seven up", "Energy Drink"


def _check_object_labels(places: list[PlaceSpec], objects: list[ObjectSpec], tables: list[_Table]) -> None:
    """An object's label is a name said whole; it must be words, and tell that object apart: no other
    object's label, nor a word the world already uses for something else (a kind, colour, shape ...)."""
    words = _world_words(places, [replace(o, label="") for o in objects])
    given: dict[str, str] = {}
    for o, t in zip(objects, tables):
        if not o.label:
            continue
        if not _LABEL.fullmatch(o.label):
            t.fail(f"{t.what}: label {o.label!r} must be words of letters, one space apart, e.g. \"seven up\"",
                   "label")
        said = o.label.lower()
        if said in given:
            t.fail(f"{t.what}: label {o.label!r} is already the label of {given[said]!r}", "label")
        if said in words:
            t.fail(f"{t.what}: label {o.label!r} is already {words[said]} in this world", "label")
        given[said] = o.name


def _world_words(places: list[PlaceSpec], objects: list[ObjectSpec]) -> dict[str, str]:
    """Every word language already reads off this world's things -> what it is, for messages.
    Kinds first, so a word both a kind and a descriptor is reported as the kind."""
    words: dict[str, str] = {}
    for p in places:
        words.setdefault(p.kind, f"the kind of {p.name!r}")
    for o in objects:
        words.setdefault(o.kind, f"the kind of {o.name!r}")
    for p in places:
        for w in p.label.lower().split():
            if w != p.kind:
                words.setdefault(w, f"a word of the label of {p.name!r}")
    for o in objects:
        # the shape counts even when left at its default ("cube"): language reads it as a descriptor
        for what, word in (("colour", o.colour), ("shape", o.shape), ("size word", o.size_word)):
            if word:
                words.setdefault(word.lower(), f"the {what} of {o.name!r}")
        if o.label:
            words.setdefault(o.label.lower(), f"the label of {o.name!r}")
    return words


def _synonyms(
    raw: Any, places: list[PlaceSpec], objects: list[ObjectSpec], file: str, lines: _Lines,
) -> tuple[tuple[str, tuple[str, ...]], ...]:
    """[synonyms]: a kind noun -> other nouns people use for it, e.g. desk = ["table"]."""
    if raw is None:
        return ()
    t = _Table(raw, "[synonyms]", file, lines, lines.header("synonyms", array=False))
    kinds = list(dict.fromkeys([p.kind for p in places] + [o.kind for o in objects]))
    words = _world_words(places, objects)
    given: dict[str, str] = {}  # synonym -> the kind it was given for
    out: list[tuple[str, tuple[str, ...]]] = []
    for kind, nouns in t.data.items():
        if kind not in kinds:
            t.fail(f"[synonyms]: {kind!r} is not the kind of any place or object "
                   f"(kinds: {', '.join(kinds) or 'none'})", kind)
        if not isinstance(nouns, list) or not nouns:
            t.fail(f"[synonyms]: {kind!r} must be an array of other nouns for it, e.g. [\"table\"], "
                   f"not {_toml(nouns)}", kind)
        at = lines.key(kind, t.line)
        for j, noun in enumerate(nouns):
            if not isinstance(noun, str) or not _NOUN.fullmatch(noun):
                t.fail(f"[synonyms]: {kind!r} holds {_toml(noun)}, not a noun in lowercase words "
                       f"(e.g. \"table\")", kind)
            # the element's own line when the array spans several (a repeat's, not the first's)
            line = lines.value(noun, at, nouns[:j].count(noun))
            if noun == kind:
                raise WorldError(f"[synonyms]: {kind!r} lists itself", file, line)
            if noun in given:
                again = "twice" if given[noun] == kind else f"already as a synonym of {given[noun]!r}"
                raise WorldError(f"[synonyms]: {kind!r} lists {noun!r} {again}", file, line)
            if noun in words:
                raise WorldError(f"[synonyms]: {kind!r} lists {noun!r}, which is already {words[noun]} "
                                 f"in this world", file, line)
            given[noun] = kind
        out.append((kind, tuple(nouns)))
    return tuple(out)


# -- a possible world: bodies apart, objects resting on something, the robot free, zones reachable --------

Box = tuple[float, float, float, float]  # xmin, ymin, xmax, ymax
EPS = 1e-9  # bodies that just touch do not overlap


@dataclass
class _Bodies:
    """The parsed bodies with the tables they came from, so a check can point at the line of a key."""

    robot: RobotSpec
    rt: _Table
    places: list[tuple[PlaceSpec, _Table, _Table]]  # the place, its table and its zone's table
    objects: list[tuple[ObjectSpec, _Table]]
    walls: list[tuple[WallSpec, _Table]]
    conveyor: tuple[ConveyorSpec, _Table] | None

    def solid(self) -> list[tuple[PlaceSpec, _Table]]:
        return [(p, t) for p, t, _ in self.places if p.solid]

    def extents(self) -> list[tuple[_Table, str, tuple[str, str, str, str], Box]]:
        """Each body's box, with the table and keys (for its left, bottom, right, top side) to blame when it
        lies outside [bounds]."""
        r = self.robot
        out = [(self.rt, "the robot", ("x", "y", "x", "y"), _circle_box(r.x, r.y, ROBOT_RADIUS))]
        for p, t, zt in self.places:
            out.append((t, "its footprint", ("x", "y", "x", "y"), _place_box(p)))
            out.append((zt, "it", ("x", "y", "x", "y"), _circle_box(p.zone.x, p.zone.y, p.zone.radius)))
            if p.carried and self.conveyor is not None:  # also where the belt takes it
                c, ct = self.conveyor
                d = c.station - c.start
                keys = ("station", "y", "station", "y")
                out.append((ct, f"place {p.name!r} at the station", keys, _shift(_place_box(p), d)))
                zone = _circle_box(p.zone.x, p.zone.y, p.zone.radius)
                out.append((ct, f"the zone of place {p.name!r} at the station", keys, _shift(zone, d)))
        for o, t in self.objects:
            kx, ky = _object_key(t, "x"), _object_key(t, "y")
            out.append((t, "it", (kx, ky, kx, ky), _circle_box(o.x, o.y, o.size / 2)))
        for w, t in self.walls:
            half = w.thickness / 2
            out.append((t, "it", ("x0", "y0", "x0", "y0"), _circle_box(w.x0, w.y0, half)))
            out.append((t, "it", ("x1", "y1", "x1", "y1"), _circle_box(w.x1, w.y1, half)))
        if self.conveyor is not None:
            c, ct = self.conveyor
            out.append((ct, "the belt", ("x0", "y", "x1", "y"), (c.x0, c.y - c.width / 2, c.x1, c.y + c.width / 2)))
        return out

    def extent(self) -> Box:
        """The box around everything: footprints, zones, objects, walls, the belt and the robot."""
        boxes = [box for *_, box in self.extents()]
        return (min(b[0] for b in boxes), min(b[1] for b in boxes), max(b[2] for b in boxes), max(b[3] for b in boxes))


def _r(v: float) -> str:
    """A computed coordinate for a message: rounded, so 3.7 does not read 3.7000000000000002."""
    return repr(round(v, 6) + 0.0)  # + 0.0 turns -0.0 into 0.0


def _span(box: Box) -> str:
    return f"x {_r(box[0])} to {_r(box[2])}, y {_r(box[1])} to {_r(box[3])}"


def _at(x: float, y: float) -> str:
    return f"({_r(x)}, {_r(y)})"


def _defined(t: _Table, more: str = "") -> str:
    """"(defined at line 12)", with `more` after it: "(defined at line 12; at (0.0, 0.0))"."""
    parts = ([f"defined at line {t.line}"] if t.line else []) + ([more] if more else [])
    return f"({'; '.join(parts)})" if parts else ""


def _wall_name(w: WallSpec, t: _Table) -> str:
    line = f"defined at line {t.line}, " if t.line else ""
    return f"{t.what} ({line}from {_at(w.x0, w.y0)} to {_at(w.x1, w.y1)}, {_r(w.thickness)} m thick)"


def _object_key(t: _Table, axis: str) -> str:
    """The key that puts an object where it is along `axis`: x or y when written, else its `on`."""
    return axis if axis in t.data or "on" not in t.data else "on"


def _where(t: _Table, x: float, y: float) -> str:
    """Where a body is, naming the keys that put it there ("'x', 'y' = (1.0, 2.0)")."""
    if "x" in t.data or "y" in t.data or "on" not in t.data:
        return f"'x', 'y' = {_at(x, y)}"
    return f"{_at(x, y)} (the centre of its 'on' place)"


def _place_box(p: PlaceSpec) -> Box:
    return (p.x - p.width / 2, p.y - p.depth / 2, p.x + p.width / 2, p.y + p.depth / 2)


def _circle_box(x: float, y: float, r: float) -> Box:
    return (x - r, y - r, x + r, y + r)


def _shift(box: Box, dx: float) -> Box:
    return (box[0] + dx, box[1], box[2] + dx, box[3])


def _grow(box: Box, margin: float) -> Box:
    return (box[0] - margin, box[1] - margin, box[2] + margin, box[3] + margin)


def _boxes_overlap(a: Box, b: Box) -> bool:
    return a[0] < b[2] - EPS and b[0] < a[2] - EPS and a[1] < b[3] - EPS and b[1] < a[3] - EPS


def _point_box_distance(x: float, y: float, box: Box) -> float:
    dx = max(box[0] - x, 0.0, x - box[2])
    dy = max(box[1] - y, 0.0, y - box[3])
    return math.hypot(dx, dy)


def _segment_meets_box(w: WallSpec, box: Box) -> bool:
    """True if the wall's centre line passes through the box (Liang-Barsky clipping)."""
    t0, t1 = 0.0, 1.0
    dx, dy = w.x1 - w.x0, w.y1 - w.y0
    for p, q in ((-dx, w.x0 - box[0]), (dx, box[2] - w.x0), (-dy, w.y0 - box[1]), (dy, box[3] - w.y0)):
        if p == 0:
            if q < 0:
                return False
        elif p < 0:
            t0 = max(t0, q / p)
        else:
            t1 = min(t1, q / p)
        if t0 > t1:
            return False
    return True


def _box_wall_distance(box: Box, w: WallSpec) -> float:
    """From the box to the wall's centre line segment (0 when it crosses the box)."""
    if _segment_meets_box(w, box):
        return 0.0
    corners = ((box[0], box[1]), (box[2], box[1]), (box[0], box[3]), (box[2], box[3]))
    return min(min(w.distance(x, y) for x, y in corners),
               _point_box_distance(w.x0, w.y0, box), _point_box_distance(w.x1, w.y1, box))


def _crosses(box: Box, w: WallSpec) -> bool:
    return _box_wall_distance(box, w) < w.thickness / 2 - EPS


def _check_bodies(b: _Bodies) -> None:
    """Solid places, objects and walls do not overlap; every object rests on a place; the robot starts free."""
    solid = b.solid()
    for i, (p, t) in enumerate(solid):
        box = _place_box(p)
        for q, u in solid[:i]:
            if _boxes_overlap(box, _place_box(q)):
                t.fail(f"{t.what} overlaps {u.what} {_defined(u)}: 'x', 'y', 'width', 'depth' give it "
                       f"{_span(box)}, and that one {_span(_place_box(q))}", "x")
        for w, wt in b.walls:
            if _crosses(box, w):
                t.fail(f"{t.what} crosses {_wall_name(w, wt)}: 'x', 'y', 'width', 'depth' give it {_span(box)}", "x")
    for i, (o, t) in enumerate(b.objects):
        box = _circle_box(o.x, o.y, o.size / 2)
        key = _object_key(t, "x")
        for o2, t2 in b.objects[:i]:
            if _boxes_overlap(box, _circle_box(o2.x, o2.y, o2.size / 2)):
                t.fail(f"{t.what} overlaps {t2.what} {_defined(t2)}: squares {_r(o.size)} m and {_r(o2.size)} m "
                       f"across at {_where(t, o.x, o.y)} and {_at(o2.x, o2.y)}", key)
        for w, wt in b.walls:
            if _crosses(box, w):
                t.fail(f"{t.what} crosses {_wall_name(w, wt)}: it is a square {_r(o.size)} m across at "
                       f"{_where(t, o.x, o.y)}", key)
    _check_resting(b)
    _check_robot(b)


def _check_resting(b: _Bodies) -> None:
    """Every object's centre lies on a place's footprint (solid or not: a bin, a plate), on its `on` place
    when it names one; nothing floats on the floor."""
    tables = {p.name: t for p, t, _ in b.places}
    for o, t in b.objects:
        key = _object_key(t, "x")
        if o.on is not None:
            p = next(p for p, _, _ in b.places if p.name == o.on)
            if not p.contains(o.x, o.y):
                t.fail(f"{t.what} is not on {tables[p.name].what} {_defined(tables[p.name])} that 'on' names: its "
                       f"centre {_where(t, o.x, o.y)} lies off that footprint ({_span(_place_box(p))})", key)
        elif not any(p.contains(o.x, o.y) for p, _, _ in b.places):
            if b.places:
                near, nt, _ = min(b.places, key=lambda e: _point_box_distance(o.x, o.y, _place_box(e[0])))
                other = f"the nearest is {nt.what} {_defined(nt)}, {_span(_place_box(near))}"
            else:
                other = "the world has no places"
            t.fail(f"{t.what} rests on nothing: its centre {_where(t, o.x, o.y)} is on no place's footprint "
                   f"({other})", key)


def _blocker(b: _Bodies, x: float, y: float, objects: bool) -> str | None:
    """What a robot at (x, y) would overlap: a solid place, a wall or (if `objects`) an object; None if free."""
    for p, t in b.solid():
        if _point_box_distance(x, y, _place_box(p)) < ROBOT_RADIUS - EPS:
            return f"{t.what} {_defined(t)}"
    for w, t in b.walls:
        if w.distance(x, y) < ROBOT_RADIUS + w.thickness / 2 - EPS:
            return _wall_name(w, t)
    if objects:
        for o, t in b.objects:
            if _point_box_distance(x, y, _circle_box(o.x, o.y, o.size / 2)) < ROBOT_RADIUS - EPS:
                return f"{t.what} {_defined(t)}"
    return None


def _check_robot(b: _Bodies) -> None:
    """The robot starts clear of solid places, walls and objects (an overhead gripper collides with nothing)."""
    r = b.robot
    if r.overhead:
        return
    other = _blocker(b, r.x, r.y, objects=True)
    if other is not None:
        b.rt.fail(f"[robot]: the robot overlaps {other}: it is a circle {_r(ROBOT_RADIUS)} m in radius at "
                  f"'x', 'y' = {_at(r.x, r.y)} (only an overhead arm, overhead = true, may start over things)", "x")


def _check_inside(b: _Bodies, bounds: Box, bt: _Table) -> None:
    """Everything lies inside the file's [bounds]."""
    x0, y0, x1, y1 = bounds
    for t, desc, keys, box in b.extents():
        outside = (box[0] < x0 - EPS, box[1] < y0 - EPS, box[2] > x1 + EPS, box[3] > y1 + EPS)
        for key, out in zip(keys, outside):
            if out:
                t.fail(f"{t.what}: {key!r} puts {desc} ({_span(box)}) outside [bounds] "
                       f"{_defined(bt, _span(bounds))}", key)


def _check_zones(b: _Bodies, bounds: Box) -> None:
    """Each zone (but a carried place's, which moves) has room for the robot at its centre and is reachable from
    its start. An overhead gripper collides with nothing, so for it every zone is."""
    if b.robot.overhead:
        return
    x0, y0, x1, y1 = bounds
    zones = [(p, zt) for p, _, zt in b.places if not p.carried]
    for p, zt in zones:
        z = p.zone
        other = _blocker(b, z.x, z.y, objects=False)
        if other is None and not (x0 + ROBOT_RADIUS <= z.x <= x1 - ROBOT_RADIUS
                                  and y0 + ROBOT_RADIUS <= z.y <= y1 - ROBOT_RADIUS):
            other = "the edge of [bounds]"
        if other is not None:
            zt.fail(f"{zt.what}: no room for the robot at its centre 'x', 'y' = {_at(z.x, z.y)}: a circle "
                    f"{_r(ROBOT_RADIUS)} m in radius there overlaps {other}", "x")
    if not zones or (not b.walls and not b.solid()):
        return  # nothing in the way inside the (convex) bounds
    grid = _FreeGrid(b, bounds)
    if grid.cell is None:
        return  # too big to check this way
    reached = grid.reach(b.robot.x, b.robot.y)
    for p, zt in zones:
        z = p.zone
        if not grid.reaches(reached, z.x, z.y, z.radius):
            zt.fail(f"{zt.what}: the robot cannot reach it from its start: its centre 'x', 'y' = {_at(z.x, z.y)} "
                    f"is closed off from [robot] {_defined(b.rt, 'at ' + _at(b.robot.x, b.robot.y))} "
                    f"by walls and solid places", "x")


CELL = 0.1  # metres: the reachability check's grid cells, ...
MAX_SIDE_CELLS = 2000  # ... coarser in worlds over 200 m across ...
MAX_CELL = 0.3  # ... and not used over 600 m: a robot-wide gap may then fall between cell centres


class _FreeGrid:
    """Where the robot's centre may go, on a grid of square cells over the bounds, kept as runs of free cells
    per row. A cell is blocked when its centre is within `clear` of a solid place, a wall or the bounds'
    edge; `clear` is the robot's radius less 3/4 of a cell, so a gap the robot fits through always leaves a
    line of free cells (the check errs towards passing), and a cell whose centre is within a cell's half
    diagonal of a spot with room for the robot is free."""

    def __init__(self, b: _Bodies, bounds: Box) -> None:
        self.x0, self.y0, x1, y1 = bounds
        cell = max(CELL, (x1 - self.x0) / MAX_SIDE_CELLS, (y1 - self.y0) / MAX_SIDE_CELLS)
        self.cell: float | None = cell if cell <= MAX_CELL else None
        if self.cell is None:
            return
        self.nx = max(1, math.ceil((x1 - self.x0) / cell))
        self.ny = max(1, math.ceil((y1 - self.y0) / cell))
        clear = ROBOT_RADIUS - 0.75 * cell
        blocked: list[list[tuple[int, int]]] = [[] for _ in range(self.ny)]
        # the bounds' edges
        blocked_x = [(-1, self._col_above(self.x0 + clear)), (self._col_below(x1 - clear), self.nx + 1)]
        for j in range(self.ny):
            y = self.y0 + (j + 0.5) * cell
            if y <= self.y0 + clear or y >= y1 - clear:
                blocked[j].append((0, self.nx))
            else:
                blocked[j].extend(blocked_x)
        for p, _ in b.solid():
            self._block(blocked, _place_box(p), clear, partial(_box_row, _place_box(p), clear))
        for w, _ in b.walls:
            rho = clear + w.thickness / 2
            box = _grow((min(w.x0, w.x1), min(w.y0, w.y1), max(w.x0, w.x1), max(w.y0, w.y1)), rho)
            self._block(blocked, box, 0.0, partial(_capsule_row, w, rho))
        self.runs = [self._free(row) for row in blocked]  # per row: (first, last + 1) of each free run

    def _col_above(self, x: float) -> int:
        """The first column whose centre is beyond x (cells up to it are blocked)."""
        return math.floor((x - self.x0) / self.cell - 0.5) + 1  # type: ignore[operator]

    def _col_below(self, x: float) -> int:
        return math.ceil((x - self.x0) / self.cell - 0.5)  # type: ignore[operator]

    def _block(self, blocked: list[list[tuple[int, int]]], box: Box, grow: float,
               row: Callable[[float], tuple[float, float] | None]) -> None:
        """Block, in each row the box (grown by `grow`) spans, the cells whose centres lie in `row(y)`."""
        cell = self.cell
        assert cell is not None
        j0 = max(0, math.floor((box[1] - grow - self.y0) / cell - 0.5))
        j1 = min(self.ny - 1, math.ceil((box[3] + grow - self.y0) / cell - 0.5))
        for j in range(j0, j1 + 1):
            span = row(self.y0 + (j + 0.5) * cell)
            if span is not None:
                a, b = self._col_above(span[0]), self._col_below(span[1])
                if a < b:
                    blocked[j].append((a, b))

    def _free(self, spans: list[tuple[int, int]]) -> list[tuple[int, int]]:
        free, at = [], 0
        for a, b in sorted(spans):
            if a > at:
                free.append((at, min(a, self.nx)))
            at = max(at, b)
            if at >= self.nx:
                break
        if at < self.nx:
            free.append((at, self.nx))
        return free

    def _cell(self, x: float, y: float) -> tuple[int, int]:
        cell = self.cell
        assert cell is not None
        return (min(self.nx - 1, max(0, math.floor((x - self.x0) / cell))),
                min(self.ny - 1, max(0, math.floor((y - self.y0) / cell))))

    def reach(self, x: float, y: float) -> set[tuple[int, int]]:
        """The runs (row, index) reachable from (x, y), moving between cells that share a side."""
        i, j = self._cell(x, y)
        # the run holding the start cell, which is free when the robot is (see the class docstring); for
        # safety against rounding, else those holding its neighbours
        todo = [(j, k) for k, (a, b) in enumerate(self.runs[j]) if a <= i < b]
        if not todo:
            todo = [(j2, k) for j2 in range(max(0, j - 1), min(self.ny, j + 2))
                    for k, (a, b) in enumerate(self.runs[j2]) if a <= i + 1 and i - 1 < b]
        seen = set(todo)
        while todo:
            j, k = todo.pop()
            a, b = self.runs[j][k]
            for j2 in (j - 1, j + 1):
                if 0 <= j2 < self.ny:
                    for k2, (a2, b2) in enumerate(self.runs[j2]):
                        if a2 < b and a < b2 and (j2, k2) not in seen:
                            seen.add((j2, k2))
                            todo.append((j2, k2))
        return seen

    def reaches(self, reached: set[tuple[int, int]], x: float, y: float, radius: float) -> bool:
        """True if a reached cell's centre lies within `radius` of (x, y) (within 3/4 of a cell, at least,
        so the cell holding (x, y) counts)."""
        cell = self.cell
        assert cell is not None
        radius = max(radius, 0.75 * cell)
        j0 = max(0, math.floor((y - radius - self.y0) / cell - 0.5))
        j1 = min(self.ny - 1, math.ceil((y + radius - self.y0) / cell - 0.5))
        for j in range(j0, j1 + 1):
            dy = self.y0 + (j + 0.5) * cell - y
            if abs(dy) > radius:
                continue
            half = math.sqrt(radius * radius - dy * dy)
            a, b = self._col_below(x - half), self._col_above(x + half)  # columns with centres within it
            for k, (a2, b2) in enumerate(self.runs[j]):
                if a2 < b and a < b2 and (j, k) in reached:
                    return True
        return False


def _box_row(box: Box, clear: float, y: float) -> tuple[float, float] | None:
    """The x span, at height y, of the points nearer than `clear` to the box."""
    dy = max(box[1] - y, 0.0, y - box[3])
    if dy >= clear:
        return None
    half = math.sqrt(clear * clear - dy * dy)
    return (box[0] - half, box[2] + half)


def _capsule_row(w: WallSpec, rho: float, y: float) -> tuple[float, float] | None:
    """The x span, at height y, of the points nearer than `rho` to the wall's centre line segment: the union
    of the two end discs and the band along the segment (a convex shape, so one span)."""
    spans: list[tuple[float, float]] = []
    for ex, ey in ((w.x0, w.y0), (w.x1, w.y1)):
        if abs(y - ey) < rho:
            half = math.sqrt(rho * rho - (y - ey) ** 2)
            spans.append((ex - half, ex + half))
    dx, dy = w.x1 - w.x0, w.y1 - w.y0
    length2 = dx * dx + dy * dy
    if dy == 0:
        if abs(y - w.y0) < rho:
            spans.append((min(w.x0, w.x1), max(w.x0, w.x1)))
    else:
        # within rho of the line: |(x - x0) dy - (y - y0) dx| / L < rho
        xc = w.x0 + (y - w.y0) * dx / dy
        half = rho * math.sqrt(length2) / abs(dy)
        lo, hi = xc - half, xc + half
        # and projecting onto the segment: 0 <= ((x - x0) dx + (y - y0) dy) / L^2 <= 1
        if dx == 0:
            t = (y - w.y0) * dy / length2
            if not 0 <= t <= 1:
                lo, hi = 1.0, 0.0
        else:
            ta = w.x0 - (y - w.y0) * dy / dx
            tb = w.x0 + (length2 - (y - w.y0) * dy) / dx
            lo, hi = max(lo, min(ta, tb)), min(hi, max(ta, tb))
        if lo < hi:
            spans.append((lo, hi))
    if not spans:
        return None
    return (min(s[0] for s in spans), max(s[1] for s in spans))
