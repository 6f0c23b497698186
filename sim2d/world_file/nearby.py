"""Boxes found by where they lie: a uniform grid of buckets, so the checks that bodies are apart ask only
about their neighbours. Comparing every pair made a world of 1,000 places and 1,000 objects take 16 s of
checks to load (issue 29's bench); with buckets it takes a fraction of a second."""

from __future__ import annotations

import math
from collections import defaultdict

from .shapes import Box

CELL = 2.0  # metres: about a desk, so a body falls in a few buckets


class BoxIndex:
    """Boxes by number, found by the buckets their boxes cover."""

    def __init__(self, boxes: list[Box], cell: float = CELL) -> None:
        self.boxes = boxes
        self.cell = cell
        self._buckets: dict[tuple[int, int], list[int]] = defaultdict(list)
        for i, box in enumerate(boxes):
            for key in self._cells(box):
                self._buckets[key].append(i)

    def _cells(self, box: Box) -> list[tuple[int, int]]:
        c = self.cell
        x0, y0, x1, y1 = (math.floor(v / c) for v in box)
        if (x1 - x0 + 1) * (y1 - y0 + 1) > 10_000:  # a huge body: one bucket for it, asked of every query
            return [(-(2**62), -(2**62))]
        return [(x, y) for x in range(x0, x1 + 1) for y in range(y0, y1 + 1)]

    def near(self, box: Box) -> list[int]:
        """The numbers of the boxes that may overlap `box` (their buckets meet its), in order."""
        found: set[int] = set(self._buckets.get((-(2**62), -(2**62)), ()))
        for key in self._cells(box):
            found.update(self._buckets.get(key, ()))
        return sorted(found)
