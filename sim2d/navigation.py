"""Routes past walls: a shortest path over a visibility graph of doorway waypoints."""

from __future__ import annotations

import heapq
import math
from .scene import Scene
from .world_file import DOORWAY, PlaceSpec

Point = tuple[float, float]

# The approach: each doorway gives three waypoints, its gap centre and a point APPROACH metres out on
# either side, square to its wall, so the robot lines up before it passes the jambs; each solid place
# (a table in the way) gives its four corners pushed CORNER metres out diagonally. Two points are
# joined when a circle a little wider than the robot (CLEAR) can slide between them without touching
# a wall or solid place (with room for the robot's curving between waypoints); from the robot's own
# position a narrower one only if it has stopped close to a wall. Dijkstra over that graph gives the shortest such path. Worlds without walls need
# no route, so goTo there drives straight as it always has.
APPROACH = 0.8
CLEAR = 0.35
CLEAR_FROM_START = 0.2
CORNER = 0.45


def doorway_normal(scene: Scene, door: PlaceSpec) -> Point:
    """A unit vector square to the wall the doorway is a gap in (either of the two)."""
    zx, zy = door.zone.x, door.zone.y
    wall = min(scene.spec.walls, key=lambda w: w.line_distance(zx, zy))
    dx, dy = wall.x1 - wall.x0, wall.y1 - wall.y0
    n = math.hypot(dx, dy)
    return (-dy / n, dx / n)


def doorway_waypoints(scene: Scene) -> list[Point]:
    points: list[Point] = []
    for p in scene.spec.places:
        if p.kind != DOORWAY:
            continue
        nx, ny = doorway_normal(scene, p)
        cx, cy = p.zone.x, p.zone.y
        points += [(cx, cy), (cx + nx * APPROACH, cy + ny * APPROACH), (cx - nx * APPROACH, cy - ny * APPROACH)]
    return points


def corner_waypoints(scene: Scene) -> list[Point]:
    """Points just off the corners of solid places and of boxes put in the way, where a path around one bends."""
    boxes = [(p.x - p.width / 2, p.y - p.depth / 2, p.x + p.width / 2, p.y + p.depth / 2)
             for p in scene.spec.places if p.solid]
    boxes += [(s.bb.left, s.bb.bottom, s.bb.right, s.bb.top) for s, _ in scene.blocks]
    points: list[Point] = []
    for x0, y0, x1, y1 in boxes:
        for x in (x0 - CORNER, x1 + CORNER):
            for y in (y0 - CORNER, y1 + CORNER):
                if scene.room_for((x, y), CLEAR):
                    points.append((x, y))
    return points


def route(scene: Scene, start: Point, goal: Point) -> list[Point]:
    """Waypoints from `start` to `goal` (goal last, start not included) that keep clear of walls.
    [goal] when the straight line is clear, there are no walls, or no route is found (the robot
    then tries the straight line, and a primitive fails on its deadline)."""
    if not scene.spec.walls and not scene.blocks:
        return [goal]
    from_start = CLEAR if scene.room_for(start, CLEAR) else CLEAR_FROM_START
    if scene.path_clear(start, goal, from_start):
        return [goal]
    nodes = [start, goal, *doorway_waypoints(scene), *corner_waypoints(scene)]

    def clear(i: int, j: int) -> bool:
        return scene.path_clear(nodes[i], nodes[j], from_start if 0 in (i, j) else CLEAR)

    best = {0: 0.0}
    came: dict[int, int] = {}
    queue = [(0.0, 0)]
    done: set[int] = set()
    while queue:
        d, i = heapq.heappop(queue)
        if i in done:
            continue
        done.add(i)
        if i == 1:
            break
        for j in range(1, len(nodes)):
            if j in done:
                continue
            nd = d + math.dist(nodes[i], nodes[j])
            if nd < best.get(j, math.inf) and clear(i, j):
                best[j] = nd
                came[j] = i
                heapq.heappush(queue, (nd, j))
    if 1 not in came:
        return [goal]
    path = [goal]
    i = 1
    while came[i] != 0:
        i = came[i]
        path.append(nodes[i])
    return path[::-1]


def path_length(start: Point, points: list[Point]) -> float:
    total, here = 0.0, start
    for p in points:
        total += math.dist(here, p)
        here = p
    return total
