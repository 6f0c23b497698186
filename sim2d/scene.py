"""The pymunk space and what stands still in it: desks, walls, the map's edge and boxes put in the way."""

from __future__ import annotations

import math

import pymunk

from .space_lifetime import new_space
from .physics import ALL, CAT_DESK, CAT_OBJECT, CAT_WALL, EDGE, OBSTACLES
from .world_file import WorldSpec


class Scene:
    """The space, its solid static shapes and how a failure names each; queries of what is in the way."""

    def __init__(self, spec: WorldSpec) -> None:
        self.spec = spec
        self.blocks: list[tuple[pymunk.Shape, str]] = []  # obstacles put in the way (a fault), with their names
        self.obstacle_names: dict[pymunk.Shape, str] = {}  # static shape -> how a failure names it
        self.space = new_space()  # emptied at exit, before pymunk's callbacks go
        self.space.gravity = (0, 0)
        self.space.damping = 0.8  # keeps 80% of velocity per second, so loose bodies settle
        self.space.iterations = 10
        self._build_desks()
        self._build_walls()

    def _build_desks(self) -> None:
        flt = pymunk.ShapeFilter(categories=CAT_DESK, mask=ALL ^ CAT_OBJECT)
        for p in self.spec.places:
            if not p.solid:
                continue  # a spot on a map: nothing to bump into
            hw, hd = p.width / 2, p.depth / 2
            verts = [(p.x - hw, p.y - hd), (p.x + hw, p.y - hd), (p.x + hw, p.y + hd), (p.x - hw, p.y + hd)]
            shape = pymunk.Poly(self.space.static_body, verts)
            shape.friction = 0.5
            shape.filter = flt
            self.space.add(shape)
            self.obstacle_names[shape] = "the " + p.label

    def _build_walls(self) -> None:
        flt = pymunk.ShapeFilter(categories=CAT_WALL, mask=ALL)
        for w in self.spec.walls:
            shape = pymunk.Segment(self.space.static_body, (w.x0, w.y0), (w.x1, w.y1), w.thickness / 2)
            shape.friction = 0.5
            shape.filter = flt
            self.space.add(shape)
            self.obstacle_names[shape] = "a wall"

    def build_bounds(self) -> None:
        """Walls along the world's bounds, so nothing leaves the map however it is pushed. Added after the
        moving bodies, as they always were: the order shapes enter the space is part of the physics."""
        bounds = getattr(self.spec, "bounds", None)
        if bounds is None:
            return
        x0, y0, x1, y1 = bounds
        flt = pymunk.ShapeFilter(categories=CAT_WALL, mask=ALL)
        for a, b in (((x0, y0), (x1, y0)), ((x1, y0), (x1, y1)), ((x1, y1), (x0, y1)), ((x0, y1), (x0, y0))):
            shape = pymunk.Segment(self.space.static_body, a, b, 0.05)
            shape.filter = flt
            self.space.add(shape)
            self.obstacle_names[shape] = EDGE

    def add_box(self, x: float, y: float, half: float, name: str) -> None:
        """A solid box put in the way (a fault): sensed and routed round like a desk."""
        verts = [(x - half, y - half), (x + half, y - half), (x + half, y + half), (x - half, y + half)]
        shape = pymunk.Poly(self.space.static_body, verts)
        shape.friction = 0.5
        shape.filter = pymunk.ShapeFilter(categories=CAT_DESK, mask=ALL)
        self.space.add(shape)
        self.obstacle_names[shape] = name
        self.blocks.append((shape, name))

    def name_of(self, shape: pymunk.Shape) -> str:
        return self.obstacle_names.get(shape, "something")

    def within_bounds(self, x: float, y: float, margin: float) -> bool:
        """True if a circle of `margin` at (x, y) lies inside the world's bounds (always, without bounds)."""
        bounds = getattr(self.spec, "bounds", None)
        if bounds is None:
            return True
        x0, y0, x1, y1 = bounds
        return x0 + margin <= x <= x1 - margin and y0 + margin <= y <= y1 - margin

    def path_clear(self, a: tuple[float, float], b: tuple[float, float], radius: float) -> bool:
        """True if a circle of `radius` can slide from a to b without touching a wall or solid place."""
        return self.space.segment_query_first(a, b, radius, pymunk.ShapeFilter(mask=OBSTACLES)) is None

    def room_for(self, point: tuple[float, float], radius: float) -> bool:
        """True if a circle of `radius` at `point` touches no wall or solid place."""
        return not self.space.point_query(point, radius, pymunk.ShapeFilter(mask=OBSTACLES))

    def in_sight(self, a: tuple[float, float], b: tuple[float, float], near: float = 0.2) -> bool:
        """True if no wall stands between a and b (a wall within `near` of b is the one b hangs on)."""
        dist = math.hypot(b[0] - a[0], b[1] - a[1])
        hit = self.space.segment_query_first(a, b, 0.0, pymunk.ShapeFilter(mask=CAT_WALL))
        return hit is None or hit.alpha * dist >= dist - near
