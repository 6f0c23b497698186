"""Boxes and distances for the world-file checks, and how a message writes a number, a point or a box."""

from __future__ import annotations

import math

from .spec import PlaceSpec, WallSpec
from .table import Table

ROBOT_RADIUS = 0.25  # as in sim2d.physics (which the reader does not import): the robot is a circle this big
Box = tuple[float, float, float, float]  # xmin, ymin, xmax, ymax
EPS = 1e-9  # bodies that just touch do not overlap


def num_text(v: float) -> str:
    """A computed coordinate for a message: rounded, so 3.7 does not read 3.7000000000000002."""
    return repr(round(v, 6) + 0.0)  # + 0.0 turns -0.0 into 0.0


def span_text(box: Box) -> str:
    return f"x {num_text(box[0])} to {num_text(box[2])}, y {num_text(box[1])} to {num_text(box[3])}"


def point_text(x: float, y: float) -> str:
    return f"({num_text(x)}, {num_text(y)})"


def defined_at(t: Table, more: str = "") -> str:
    """"(defined at line 12)", with `more` after it: "(defined at line 12; at (0.0, 0.0))"."""
    parts = ([f"defined at line {t.line}"] if t.line else []) + ([more] if more else [])
    return f"({'; '.join(parts)})" if parts else ""


def wall_text(w: WallSpec, t: Table) -> str:
    line = f"defined at line {t.line}, " if t.line else ""
    return f"{t.what} ({line}from {point_text(w.x0, w.y0)} to {point_text(w.x1, w.y1)}, {num_text(w.thickness)} m thick)"


def object_key(t: Table, axis: str) -> str:
    """The key that puts an object where it is along `axis`: x or y when written, else its `on`."""
    return axis if axis in t.data or "on" not in t.data else "on"


def where_text(t: Table, x: float, y: float) -> str:
    """Where a body is, naming the keys that put it there ("'x', 'y' = (1.0, 2.0)")."""
    if "x" in t.data or "y" in t.data or "on" not in t.data:
        return f"'x', 'y' = {point_text(x, y)}"
    return f"{point_text(x, y)} (the centre of its 'on' place)"


def place_box(p: PlaceSpec) -> Box:
    return (p.x - p.width / 2, p.y - p.depth / 2, p.x + p.width / 2, p.y + p.depth / 2)


def circle_box(x: float, y: float, r: float) -> Box:
    return (x - r, y - r, x + r, y + r)


def shift(box: Box, dx: float) -> Box:
    return (box[0] + dx, box[1], box[2] + dx, box[3])


def grow(box: Box, margin: float) -> Box:
    return (box[0] - margin, box[1] - margin, box[2] + margin, box[3] + margin)


def boxes_overlap(a: Box, b: Box) -> bool:
    return a[0] < b[2] - EPS and b[0] < a[2] - EPS and a[1] < b[3] - EPS and b[1] < a[3] - EPS


def point_box_distance(x: float, y: float, box: Box) -> float:
    dx = max(box[0] - x, 0.0, x - box[2])
    dy = max(box[1] - y, 0.0, y - box[3])
    return math.hypot(dx, dy)


def segment_meets_box(w: WallSpec, box: Box) -> bool:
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


def box_wall_distance(box: Box, w: WallSpec) -> float:
    """From the box to the wall's centre line segment (0 when it crosses the box)."""
    if segment_meets_box(w, box):
        return 0.0
    corners = ((box[0], box[1]), (box[2], box[1]), (box[0], box[3]), (box[2], box[3]))
    return min(min(w.distance(x, y) for x, y in corners),
               point_box_distance(w.x0, w.y0, box), point_box_distance(w.x1, w.y1, box))


def crosses(box: Box, w: WallSpec) -> bool:
    return box_wall_distance(box, w) < w.thickness / 2 - EPS
