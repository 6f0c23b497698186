"""The checks that a world is possible: bodies apart, objects resting on places, the robot free, zones reachable."""

from __future__ import annotations

from .bodies import Bodies
from .nearby import BoxIndex
from .reach import FreeGrid
from .shapes import (
    EPS, ROBOT_RADIUS, Box, boxes_overlap, circle_box, crosses, defined_at, grow, num_text, object_key, place_box,
    point_box_distance, point_text, span_text, wall_text, where_text,
)
from .table import Table

BOUNDS_MARGIN = 1.0  # computed bounds: the box around everything, grown by this much on each side


def check_possible(bodies: Bodies, bounds: Box | None, bt: Table | None) -> Box:
    """Check the world is possible; returns its bounds (the file's, or everything's box grown by BOUNDS_MARGIN)."""
    _check_bodies(bodies)
    if bounds is None:
        bounds = grow(bodies.extent(), BOUNDS_MARGIN)
    else:
        assert bt is not None
        _check_inside(bodies, bounds, bt)
    _check_zones(bodies, bounds)
    return bounds


def _check_bodies(b: Bodies) -> None:
    """Solid places, objects and walls do not overlap; every object rests on a place; the robot starts free.
    Each body is compared with the earlier ones near it (nearby.py), the first that overlaps it blamed."""
    solid = b.solid()
    boxes = [place_box(p) for p, _ in solid]
    index = BoxIndex(boxes)
    for i, (p, t) in enumerate(solid):
        box = boxes[i]
        for j in index.near(box):
            if j < i and boxes_overlap(box, boxes[j]):
                u = solid[j][1]
                t.fail(f"{t.what} overlaps {u.what} {defined_at(u)}: 'x', 'y', 'width', 'depth' give it "
                       f"{span_text(box)}, and that one {span_text(boxes[j])}", "x")
        for w, wt in b.walls:
            if crosses(box, w):
                t.fail(f"{t.what} crosses {wall_text(w, wt)}: 'x', 'y', 'width', 'depth' give it {span_text(box)}", "x")
    circles = [circle_box(o.x, o.y, o.size / 2) for o, _ in b.objects]
    index = BoxIndex(circles)
    for i, (o, t) in enumerate(b.objects):
        box = circles[i]
        key = object_key(t, "x")
        for j in index.near(box):
            if j < i and boxes_overlap(box, circles[j]):
                o2, t2 = b.objects[j]
                t.fail(f"{t.what} overlaps {t2.what} {defined_at(t2)}: squares {num_text(o.size)} m and {num_text(o2.size)} m "
                       f"across at {where_text(t, o.x, o.y)} and {point_text(o2.x, o2.y)}", key)
        for w, wt in b.walls:
            if crosses(box, w):
                t.fail(f"{t.what} crosses {wall_text(w, wt)}: it is a square {num_text(o.size)} m across at "
                       f"{where_text(t, o.x, o.y)}", key)
    _check_resting(b)
    _check_robot(b)


def _check_resting(b: Bodies) -> None:
    """Every object's centre lies on a place's footprint (solid or not: a bin, a plate), on its `on` place
    when it names one; nothing floats on the floor."""
    tables = {p.name: t for p, t, _ in b.places}
    by_name = {p.name: p for p, _, _ in b.places}
    for o, t in b.objects:
        key = object_key(t, "x")
        if o.on is not None:
            p = by_name[o.on]
            if not p.contains(o.x, o.y):
                t.fail(f"{t.what} is not on {tables[p.name].what} {defined_at(tables[p.name])} that 'on' names: its "
                       f"centre {where_text(t, o.x, o.y)} lies off that footprint ({span_text(place_box(p))})", key)
        elif not any(p.contains(o.x, o.y) for p, _, _ in b.places):
            if b.places:
                near, nt, _ = min(b.places, key=lambda e: point_box_distance(o.x, o.y, place_box(e[0])))
                other = f"the nearest is {nt.what} {defined_at(nt)}, {span_text(place_box(near))}"
            else:
                other = "the world has no places"
            t.fail(f"{t.what} rests on nothing: its centre {where_text(t, o.x, o.y)} is on no place's footprint "
                   f"({other})", key)


class _Blockers:
    """What a robot at a point would overlap, with the solid places and objects found by where they lie."""

    def __init__(self, b: Bodies) -> None:
        self.b = b
        self.solid = b.solid()
        self.solid_index = BoxIndex([place_box(p) for p, _ in self.solid])
        self.object_index = BoxIndex([circle_box(o.x, o.y, o.size / 2) for o, _ in b.objects])

    def at(self, x: float, y: float, objects: bool) -> str | None:
        """A solid place, a wall or (if `objects`) an object a robot at (x, y) would overlap; None if free."""
        reach = circle_box(x, y, ROBOT_RADIUS)
        for i in self.solid_index.near(reach):
            p, t = self.solid[i]
            if point_box_distance(x, y, place_box(p)) < ROBOT_RADIUS - EPS:
                return f"{t.what} {defined_at(t)}"
        for w, t in self.b.walls:
            if w.distance(x, y) < ROBOT_RADIUS + w.thickness / 2 - EPS:
                return wall_text(w, t)
        if objects:
            for i in self.object_index.near(reach):
                o, t = self.b.objects[i]
                if point_box_distance(x, y, circle_box(o.x, o.y, o.size / 2)) < ROBOT_RADIUS - EPS:
                    return f"{t.what} {defined_at(t)}"
        return None


def _check_robot(b: Bodies) -> None:
    """The robot starts clear of solid places, walls and objects (an overhead gripper collides with nothing)."""
    r = b.robot
    if r.overhead:
        return
    other = _Blockers(b).at(r.x, r.y, objects=True)
    if other is not None:
        b.rt.fail(f"[robot]: the robot overlaps {other}: it is a circle {num_text(ROBOT_RADIUS)} m in radius at "
                  f"'x', 'y' = {point_text(r.x, r.y)} (only an overhead arm, overhead = true, may start over things)", "x")


def _check_inside(b: Bodies, bounds: Box, bt: Table) -> None:
    """Everything lies inside the file's [bounds]."""
    x0, y0, x1, y1 = bounds
    for t, desc, keys, box in b.extents():
        outside = (box[0] < x0 - EPS, box[1] < y0 - EPS, box[2] > x1 + EPS, box[3] > y1 + EPS)
        for key, out in zip(keys, outside):
            if out:
                t.fail(f"{t.what}: {key!r} puts {desc} ({span_text(box)}) outside [bounds] "
                       f"{defined_at(bt, span_text(bounds))}", key)


def _check_zones(b: Bodies, bounds: Box) -> None:
    """Each zone (but a carried place's, which moves) has room for the robot at its centre and is reachable from
    its start. An overhead gripper collides with nothing, so for it every zone is."""
    if b.robot.overhead:
        return
    x0, y0, x1, y1 = bounds
    zones = [(p, zt) for p, _, zt in b.places if not p.carried]
    blockers = _Blockers(b)
    for p, zt in zones:
        z = p.zone
        other = blockers.at(z.x, z.y, objects=False)
        if other is None and not (x0 + ROBOT_RADIUS <= z.x <= x1 - ROBOT_RADIUS
                                  and y0 + ROBOT_RADIUS <= z.y <= y1 - ROBOT_RADIUS):
            other = "the edge of [bounds]"
        if other is not None:
            zt.fail(f"{zt.what}: no room for the robot at its centre 'x', 'y' = {point_text(z.x, z.y)}: a circle "
                    f"{num_text(ROBOT_RADIUS)} m in radius there overlaps {other}", "x")
    if not zones or (not b.walls and not b.solid()):
        return  # nothing in the way inside the (convex) bounds
    grid = FreeGrid(b, bounds)
    if grid.cell is None:
        return  # too big to check this way
    reached = grid.reach(b.robot.x, b.robot.y)
    for p, zt in zones:
        z = p.zone
        if not grid.reaches(reached, z.x, z.y, z.radius):
            zt.fail(f"{zt.what}: the robot cannot reach it from its start: its centre 'x', 'y' = {point_text(z.x, z.y)} "
                    f"is closed off from [robot] {defined_at(b.rt, 'at ' + point_text(b.robot.x, b.robot.y))} "
                    f"by walls and solid places", "x")
