"""Load world descriptions (TOML files) into frozen dataclasses, with FILE:LINE errors."""

from __future__ import annotations

import math
import os
import re
import tomllib
from dataclasses import dataclass
from importlib import resources
from importlib.resources.abc import Traversable
from pathlib import Path
from typing import Any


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
        return parse_world(path.read_text(encoding="utf-8"), s)
    res = _shipped().joinpath(f"{s}.toml")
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

    def fail(self, message: str, key: str | None = None) -> None:
        line = self.lines.key(key, self.line) if key else self.line
        raise WorldError(message, file=self.file, line=line)

    def get(self, key: str, kind: type | tuple[type, ...], default: Any = ..., desc: str = "") -> Any:
        if key not in self.data:
            if default is not ...:
                return default
            self.fail(f"{self.what}: missing key {key!r}")
        value = self.data[key]
        # bool is an int subclass in Python; a true/false where a number belongs is a mistake
        if isinstance(value, bool) and kind in (_NUM, int) or not isinstance(value, kind):
            self.fail(f"{self.what}: {key!r} must be {desc or _kind_name(kind)}, not {_toml(value)}", key)
        return float(value) if kind is _NUM else value

    def positive(self, key: str, default: Any = ...) -> float:
        value = self.get(key, _NUM, default=default)
        if value is not None and value <= 0:
            self.fail(f"{self.what}: {key!r} must be positive, not {value!r}", key)
        return value

    def non_negative(self, key: str, default: float) -> float:
        value = self.get(key, _NUM, default=default)
        if value < 0:
            self.fail(f"{self.what}: {key!r} must not be negative, not {value!r}", key)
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


_TOP = {"name", "description", "grid", "compass", "robot", "conveyor", "wall", "place", "object", "meal", "synonyms"}
_ROBOT = {"x", "y", "heading", "overhead"}
_CONVEYOR = {"y", "x0", "x1", "start", "station", "speed", "width"}
_PLACE = {"name", "label", "kind", "x", "y", "width", "depth", "zone", "solid", "carried"}
_ZONE = {"x", "y", "radius"}
_OBJECT = {"name", "kind", "type", "colour", "shape", "size", "size_word", "on", "x", "y", "affords"}
TOOL_USES = ("turn", "hit", "tighten", "loosen")  # the tool primitives, turnWith ... loosenWith
_MEAL = {"name", "number", "foods"}
_WALL = {"x0", "y0", "x1", "y1", "thickness"}
DOORWAY = "doorway"  # the kind of a place that is a gap in a wall (goTo routes through them)
# A doorway's centre lies on a wall's line, within DOOR_ON_LINE of it, and at least DOOR_CLEAR from
# every wall's centre line: a robot 0.5 m across fits through (the gap is then at least 0.6 m wide).
DOOR_ON_LINE = 0.5
DOOR_CLEAR = 0.3

OBJECT_TYPES = ("object", "tool", "food", "workpiece")
SIZE_WORDS = ("small", "large")


def parse_world(text: str, file: str = "<world>") -> WorldSpec:
    """Parse and validate world TOML text; `file` is used in error messages."""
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
        rt.get("x", _NUM), rt.get("y", _NUM), rt.get("heading", _NUM, default=90.0),
        overhead=rt.get("overhead", bool, default=False, desc="true or false"),
    )
    conveyor = _conveyor(top.get("conveyor", dict, default=None), file, lines)
    walls = _walls(top.get("wall", list, default=[], desc="an array of [[wall]] tables"), file, lines)

    places: list[PlaceSpec] = []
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
    by_name = {p.name: p for p in places}

    objects: list[ObjectSpec] = []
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
        ))

    meals = _meals(top.get("meal", list, default=[], desc="an array of [[meal]] tables"), seen, file, lines)
    synonyms = _synonyms(top.get("synonyms", dict, default=None), places, objects, file, lines)
    return WorldSpec(
        name, description, robot, tuple(places), tuple(objects), file, grid, conveyor=conveyor, meals=meals,
        synonyms=synonyms, walls=walls, compass=compass,
    )


def _walls(raws: list[Any], file: str, lines: _Lines) -> tuple[WallSpec, ...]:
    """[[wall]] tables: segments from (x0, y0) to (x1, y1) the physics makes solid."""
    walls: list[WallSpec] = []
    for i, raw in enumerate(raws):
        t = _Table(raw, f"wall #{i + 1}", file, lines, lines.header("wall", i))
        t.only(_WALL)
        x0, y0, x1, y1 = (t.get(k, _NUM) for k in ("x0", "y0", "x1", "y1"))
        if (x0, y0) == (x1, y1):
            t.fail(f"{t.what}: it has no length (x1, y1 = x0, y0 = {x0!r}, {y0!r})", "x1")
        walls.append(WallSpec(x0, y0, x1, y1, t.positive("thickness", 0.1)))
    return tuple(walls)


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


def _conveyor(raw: Any, file: str, lines: _Lines) -> ConveyorSpec | None:
    if raw is None:
        return None
    t = _Table(raw, "[conveyor]", file, lines, lines.header("conveyor", array=False))
    t.only(_CONVEYOR)
    x0, x1 = t.get("x0", _NUM), t.get("x1", _NUM)
    if x1 <= x0:
        t.fail(f"[conveyor]: 'x1' must be greater than 'x0' ({x0!r}), not {x1!r}", "x1")
    start, station = t.get("start", _NUM), t.get("station", _NUM)
    for key, value in (("start", start), ("station", station)):
        if not x0 <= value <= x1:
            t.fail(f"[conveyor]: {key!r} must lie on the belt ({x0!r} to {x1!r}), not {value!r}", key)
    return ConveyorSpec(t.get("y", _NUM), x0, x1, start, station, t.positive("speed"), t.positive("width", 0.8))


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
