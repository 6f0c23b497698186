"""Whether the robot can reach every zone from its start: a grid of free cells over the bounds."""

from __future__ import annotations

import math
from collections.abc import Callable
from functools import partial

from .bodies import Bodies
from .shapes import ROBOT_RADIUS, Box, grow, place_box
from .spec import WallSpec


CELL = 0.1  # metres: the reachability check's grid cells, ...
MAX_SIDE_CELLS = 2000  # ... coarser in worlds over 200 m across ...
MAX_CELL = 0.3  # ... and not used over 600 m: a robot-wide gap may then fall between cell centres


class FreeGrid:
    """Where the robot's centre may go, on a grid of square cells over the bounds, kept as runs of free cells
    per row. A cell is blocked when its centre is within `clear` of a solid place, a wall or the bounds'
    edge; `clear` is the robot's radius less 3/4 of a cell, so a gap the robot fits through always leaves a
    line of free cells (the check errs towards passing), and a cell whose centre is within a cell's half
    diagonal of a spot with room for the robot is free."""

    def __init__(self, b: Bodies, bounds: Box) -> None:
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
            self._block(blocked, place_box(p), clear, partial(box_row, place_box(p), clear))
        for w, _ in b.walls:
            rho = clear + w.thickness / 2
            box = grow((min(w.x0, w.x1), min(w.y0, w.y1), max(w.x0, w.x1), max(w.y0, w.y1)), rho)
            self._block(blocked, box, 0.0, partial(capsule_row, w, rho))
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


def box_row(box: Box, clear: float, y: float) -> tuple[float, float] | None:
    """The x span, at height y, of the points nearer than `clear` to the box."""
    dy = max(box[1] - y, 0.0, y - box[3])
    if dy >= clear:
        return None
    half = math.sqrt(clear * clear - dy * dy)
    return (box[0] - half, box[2] + half)


def capsule_row(w: WallSpec, rho: float, y: float) -> tuple[float, float] | None:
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
