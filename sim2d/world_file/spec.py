"""A world's description as frozen values: the robot, places, objects, walls, the belt, meals."""

from __future__ import annotations

import math
from dataclasses import dataclass

DOORWAY = "doorway"  # the kind of a place that is a gap in a wall (goTo routes through them)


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
    area: tuple[float, float, float, float] | None = None  # a room: the box (x0, y0, x1, y1) the robot is *in*

    def around(self, x: float, y: float) -> bool:
        """True if (x, y) lies in the place's area (a room's floor); False for a place that has none."""
        return self.area is not None and self.area[0] <= x <= self.area[2] and self.area[1] <= y <= self.area[3]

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
    supply: int = 1  # how many of it its place holds: one more comes each time a plate carries one away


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
    plates: int = 1  # how many plates the belt holds: the one at the arm and those carried on, waiting
    exit: float | None = None  # where a served plate is carried to (default: the belt's end, x1)
    holds: int = 0  # how many foods a plate takes (0: no limit the planner knows of)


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
