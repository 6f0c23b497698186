"""Text rendering of a World: a one-line status and an ASCII top-down map."""

from __future__ import annotations

import math
from dataclasses import dataclass

from .physics import ROBOT_RADIUS
from .world import World
from .world_file import DOORWAY, PlaceSpec, WorldSpec


def describe(world: World) -> str:
    """One line, e.g. `robot (3.0, 3.0) bearing 45° northeast, at beta_desk; goTo(beta_desk) running`."""
    x, y, _ = world.robot_pose
    facts = world.facts()
    at = sorted(f[2] for f in facts if f[:2] == ("at", "robot"))
    held = sorted(f[2] for f in facts if f[:2] == ("holding", "robot"))
    # One way to say a heading in every world (issue 29: the office said "90°" for up, the building "bearing 0°
    # north"): the compass bearing, north up as in every picture, and its word when it is near one.
    facing = world.facing()
    where = f"robot ({x:.1f}, {y:.1f}) bearing {world.heading_degrees():.0f}°{' ' + facing if facing else ''}, "
    parts = [where + (f"at {', '.join(at)}" if at else "at no place")]
    if held:
        parts.append(f"holding {', '.join(held)}")
    if ("arm-up", "robot") in facts:
        parts.append("arm up")
    line = ", ".join(parts)
    cur = world.current
    if cur is not None:
        line += f"; {cur[0]}({', '.join(cur[1])}) running"
    elif world.status in ("succeeded", "failed"):
        line += f"; last primitive {world.status}"
        if world.failure:
            line += f": {world.failure}"
    return line


_ARROWS = ">^<v"  # heading 0, 90, 180, 270 degrees
# Drawn for things other than places and objects, so no place or object is marked with one of them.
_RESERVED = set(" #.=:-|/\\<>^v")


def marks(spec: WorldSpec) -> dict[str, str]:
    """Name -> the one character that marks it on a map and in its legend, a different one for every place
    and object (`:where` and the live view share it). Places get capitals: an initial of their label (in a
    world with walls, where many labels share a word - "kitchen", "kitchen table" - the kind's first),
    else another letter of it. Objects get lower case: their colour's initial, their kind's, else
    another letter of their name. Doorways are drawn as `:` in their gap. Digits when
    letters run out."""
    taken: set[str] = set(_RESERVED)
    out: dict[str, str] = {}

    def pick(tries: list[str]) -> str:
        mark = next((c for c in tries if c not in taken), "?")
        taken.add(mark)
        return mark

    for p in spec.places:
        if p.kind == DOORWAY:
            out[p.name] = ":"
            continue
        words = p.label.upper().split()
        initials = [w[0] for w in (words[::-1] if spec.walls else words)]
        out[p.name] = pick(initials + [c for w in words for c in w if c.isalpha()]
                           + list("ABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"))
    for o in spec.objects:
        said = [w for part in (o.colour, o.kind) if part for w in part.lower().split()]
        letters = [c for c in o.name.lower() if c.isalpha()]
        out[o.name] = pick([w[0] for w in said] + letters + list("abcdefghijklmnopqrstuwxyz0123456789"))
    return out


def _wall_char(dx: float, dy: float) -> str:
    angle = math.degrees(math.atan2(dy, dx)) % 180.0
    return "-" if angle < 22.5 or angle >= 157.5 else "/" if angle < 67.5 else "|" if angle < 112.5 else "\\"


@dataclass
class MapGrid:
    """A top-down map as cells: each holds its ASCII character and what it shows (`what`): "belt", "desk",
    "zone", "wall", "robot", or a place's or object's name where its mark is drawn; "" for floor."""

    chars: list[list[str]]
    what: list[list[str]]
    marks: dict[str, str]  # name -> its mark, for every place and every object drawn
    drawn: list[str]  # the objects drawn (one taken away by a fault is not)
    held: str | None  # the object the robot holds (drawn under it)
    heading: float  # the robot's heading, degrees


@dataclass(frozen=True)
class _Frame:
    """How world metres map to the cells of a map `width` columns by `height` rows, centred on (cx, cy)."""

    cx: float
    cy: float
    cell: float  # metres per column; a row covers twice that
    width: int
    height: int

    def to_world(self, col: int, row: int) -> tuple[float, float]:
        return (self.cx + (col + 0.5 - self.width / 2) * self.cell,
                self.cy - (row + 0.5 - self.height / 2) * 2 * self.cell)

    def to_cell(self, x: float, y: float) -> tuple[int, int]:
        return (int(math.floor((x - self.cx) / self.cell + self.width / 2)),
                int(math.floor((self.cy - y) / (2 * self.cell) + self.height / 2)))

    def cells_around(self, xa: float, xb: float, ya: float, yb: float) -> list[tuple[int, int]]:
        """The cells whose centres may lie in the box from (xa, ya) to (xb, yb): only they need a test."""
        (ca, rb), (cb, ra) = self.to_cell(xa, ya), self.to_cell(xb, yb)
        return [(c, r) for r in range(max(ra - 1, 0), min(rb + 2, self.height))
                for c in range(max(ca - 1, 0), min(cb + 2, self.width))]


def _frame(world: World, places: list[PlaceSpec], poses: dict[str, tuple[float, float, float]], width: int,
           height: int) -> _Frame:
    """Bounds of everything worth showing, with a margin so nothing sits on the border; the robot's start
    pose is included so the map does not rescale every time it moves."""
    spec, belt = world.spec, world.spec.conveyor
    rx, ry, _ = poses["robot"]
    xs: list[float] = [spec.robot.x - ROBOT_RADIUS, spec.robot.x + ROBOT_RADIUS, rx]
    ys: list[float] = [spec.robot.y - ROBOT_RADIUS, spec.robot.y + ROBOT_RADIUS, ry]
    if belt is not None:  # it spans every position a carried place can have
        xs += [belt.x0, belt.x1]
        ys += [belt.y - belt.width / 2, belt.y + belt.width / 2]
    for p in places:
        xs += [p.x - p.width / 2, p.x + p.width / 2, p.zone.x - p.zone.radius, p.zone.x + p.zone.radius]
        ys += [p.y - p.depth / 2, p.y + p.depth / 2, p.zone.y - p.zone.radius, p.zone.y + p.zone.radius]
    for ox, oy, _ in poses.values():
        xs.append(ox)
        ys.append(oy)
    for w in spec.walls:
        xs += [w.x0, w.x1]
        ys += [w.y0, w.y1]
    x0, x1, y0, y1 = min(xs) - 0.5, max(xs) + 0.5, min(ys) - 0.5, max(ys) + 0.5
    # terminal cells are about twice as tall as wide, so a row covers twice a column's metres
    cell = max((x1 - x0) / width, (y1 - y0) / (2 * height))
    return _Frame((x0 + x1) / 2, (y0 + y1) / 2, cell, width, height)


class _Canvas:
    """The cells being drawn: a character and what it shows, per cell."""

    def __init__(self, frame: _Frame) -> None:
        self.frame = frame
        self.chars = [[" "] * frame.width for _ in range(frame.height)]
        self.what = [[""] * frame.width for _ in range(frame.height)]

    def mark(self, col: int, row: int, ch: str, thing: str) -> None:
        self.chars[row][col], self.what[row][col] = ch, thing

    def put(self, x: float, y: float, ch: str, thing: str) -> None:
        col, row = self.frame.to_cell(x, y)
        if 0 <= row < self.frame.height and 0 <= col < self.frame.width:
            self.mark(col, row, ch, thing)


def _draw_floor(canvas: _Canvas, world: World, places: list[PlaceSpec]) -> None:
    """The belt, under the places (the plate rides on it); then each place's box `#` and zone `.`."""
    frame, belt = canvas.frame, world.spec.conveyor
    if belt is not None:
        for col, row in frame.cells_around(belt.x0, belt.x1, belt.y - belt.width / 2, belt.y + belt.width / 2):
            wx, wy = frame.to_world(col, row)
            if belt.x0 <= wx <= belt.x1 and abs(wy - belt.y) <= belt.width / 2:
                canvas.mark(col, row, "=", "belt")
    for p in places:
        z = p.zone
        box = frame.cells_around(min(p.x - p.width / 2, z.x - z.radius), max(p.x + p.width / 2, z.x + z.radius),
                                 min(p.y - p.depth / 2, z.y - z.radius), max(p.y + p.depth / 2, z.y + z.radius))
        for col, row in box:
            wx, wy = frame.to_world(col, row)
            if p.contains(wx, wy):
                canvas.mark(col, row, "#", "desk")
            elif math.hypot(wx - z.x, wy - z.y) <= z.radius and canvas.chars[row][col] in " =":
                canvas.mark(col, row, ".", "zone")
    for w in world.spec.walls:
        length = math.hypot(w.x1 - w.x0, w.y1 - w.y0)
        n = max(1, int(length / (frame.cell / 2)))
        for i in range(n + 1):
            canvas.put(w.x0 + (w.x1 - w.x0) * i / n, w.y0 + (w.y1 - w.y0) * i / n,
                       _wall_char(w.x1 - w.x0, w.y1 - w.y0), "wall")


def _draw_place_marks(canvas: _Canvas, places: list[PlaceSpec], letters: dict[str, str],
                      under_objects: set[tuple[int, int]]) -> None:
    """So desks can be told apart; a spot on a map has no box, so its letter marks the spot. The letter
    goes in a cell of the box's middle row that no object covers (a bin's food sits in its middle)."""
    frame = canvas.frame
    for p in places:
        col, row = frame.to_cell(p.x - p.width / 2 + frame.cell if p.solid else p.x, p.y)
        if p.width > 0 and (col, row) in under_objects:
            inside = [c for c in range(frame.width) if p.contains(frame.to_world(c, row)[0], p.y)]
            col = next((c for c in inside if (c, row) not in under_objects), col)
        if 0 <= row < frame.height and 0 <= col < frame.width:
            canvas.mark(col, row, letters[p.name], p.name)


def map_grid(world: World, width: int, height: int) -> MapGrid:
    """The map's cells, `width` columns by `height` rows: everything worth showing, scaled to fit. A place
    the belt carries is drawn where it is now; its mark goes in a cell of its footprint no object covers."""
    spec = world.spec
    places = [world.place_now(p.name) for p in spec.places]
    poses = world.body_positions()
    canvas = _Canvas(_frame(world, places, poses, width, height))
    _draw_floor(canvas, world, places)
    letters = marks(spec)
    present = [o for o in spec.objects if o.name in poses]  # one taken away (a fault) is not drawn
    under_objects = {canvas.frame.to_cell(poses[o.name][0], poses[o.name][1]) for o in present}
    _draw_place_marks(canvas, places, letters, under_objects)
    for o in present:
        ox, oy, _ = poses[o.name]
        canvas.put(ox, oy, letters[o.name], o.name)
    for _, _, riding in world.served_plates():  # the food on plates the belt carried on, where it has them
        for name, fx, fy, _ in riding:
            canvas.put(fx, fy, letters.get(name, "*"), name)
    rx, ry, rh = poses["robot"]
    canvas.put(rx, ry, _ARROWS[int(((rh + 45) % 360) // 90)], "robot")
    shown = {p.name: letters[p.name] for p in spec.places} | {o.name: letters[o.name] for o in present}
    return MapGrid(canvas.chars, canvas.what, shown, [o.name for o in present], world.held, rh)


def ascii_map(world: World, width: int | None = None, height: int | None = None) -> str:
    """Top-down map: `#` desks, `.` zones, `=` a conveyor belt, each place's and object's own mark
    (`marks`), robot as an arrow. A place the belt carries is drawn where it is now. A world with
    walls draws them (`-`, `|`, `/`, `\\`) and its doorways as `:` in the gaps; a compass world marks
    north (always up) on the top border."""
    spec = world.spec
    # a building needs finer cells than a room of desks, or a 2 m hallway is lost between its walls
    width = width or (60 if spec.walls else 40)
    height = height or (18 if spec.walls else 12)
    grid = map_grid(world, width, height)
    legend = "  ".join(
        [f"{grid.marks[p.name]}{'#' if p.solid else ''} {p.name}" for p in spec.places]
        + [f"{grid.marks[name]} {name}" for name in grid.drawn]
        + [". zone", *(["= belt"] if spec.conveyor is not None else []), *(["-| wall"] if spec.walls else []), "^ robot"]
    )
    border = "+" + "-" * width + "+"
    top = border
    if spec.compass:
        mark = " N ^ north "
        at = (len(border) - len(mark)) // 2
        top = border[:at] + mark + border[at + len(mark):]
    return "\n".join([top, *("|" + "".join(r) + "|" for r in grid.chars), border, legend])
