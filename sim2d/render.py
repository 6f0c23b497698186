"""Text rendering of a World: a one-line status and an ASCII top-down map."""

from __future__ import annotations

import math

from .world import ROBOT_RADIUS, World
from .world_file import DOORWAY, WorldSpec


def describe(world: World) -> str:
    """One line, e.g. `robot (3.0, 3.0) 45°, at beta_desk; goTo(beta_desk) running`."""
    x, y, h = world.robot_pose
    facts = world.facts()
    at = sorted(f[2] for f in facts if f[:2] == ("at", "robot"))
    held = sorted(f[2] for f in facts if f[:2] == ("holding", "robot"))
    where = f"robot ({x:.1f}, {y:.1f}) {h:.0f}°, "
    if world.spec.compass:  # people steer by the compass here: say the bearing the way they do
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


def _letters(spec: WorldSpec) -> dict[str, str]:
    """Place name -> the letter that marks it. In a world with walls, where many labels share a word
    ("kitchen", "kitchen table", "kitchen doorway"), each gets its own: the kind's initial, else
    another word's, else another letter of its label; doorways are drawn as `:` in their gap."""
    if not spec.walls:
        return {p.name: p.label[:1].upper() for p in spec.places}
    taken: set[str] = set()
    out: dict[str, str] = {}
    for p in spec.places:
        if p.kind == DOORWAY:
            out[p.name] = ":"
            continue
        words = p.label.upper().split()
        tries = [w[0] for w in words[::-1]] + [c for w in words for c in w if c.isalpha()] + list("0123456789")
        out[p.name] = next((c for c in tries if c not in taken), "?")
        taken.add(out[p.name])
    return out


def _wall_char(dx: float, dy: float) -> str:
    angle = math.degrees(math.atan2(dy, dx)) % 180.0
    return "-" if angle < 22.5 or angle >= 157.5 else "/" if angle < 67.5 else "|" if angle < 112.5 else "\\"


def ascii_map(world: World, width: int | None = None, height: int | None = None) -> str:
    """Top-down map: `#` desks, `.` zones, `=` a conveyor belt, first letter of a block's colour
    (or kind), robot as an arrow. A place the belt carries is drawn where it is now. A world with
    walls draws them (`-`, `|`, `/`, `\\`) and its doorways as `:` in the gaps; a compass world marks
    north (always up) on the top border."""
    spec = world.spec
    # a building needs finer cells than a room of desks, or a 2 m hallway is lost between its walls
    width = width or (60 if spec.walls else 40)
    height = height or (18 if spec.walls else 12)
    belt = spec.conveyor
    places = [world.place_now(p.name) for p in spec.places]
    poses = world.body_positions()
    # bounds of everything worth showing, with a margin so nothing sits on the border; the
    # robot's start pose is included so the map does not rescale every time it moves
    rx, ry, rh = poses["robot"]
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
    cx, cy = (x0 + x1) / 2, (y0 + y1) / 2

    def to_world(col: int, row: int) -> tuple[float, float]:
        return cx + (col + 0.5 - width / 2) * cell, cy - (row + 0.5 - height / 2) * 2 * cell

    def to_cell(x: float, y: float) -> tuple[int, int]:
        return int(math.floor((x - cx) / cell + width / 2)), int(math.floor((cy - y) / (2 * cell) + height / 2))

    grid = [[" "] * width for _ in range(height)]
    for row in range(height):
        for col in range(width):
            wx, wy = to_world(col, row)
            if belt is not None and belt.x0 <= wx <= belt.x1 and abs(wy - belt.y) <= belt.width / 2:
                grid[row][col] = "="  # under the places: the plate rides on it
            for p in places:
                if p.contains(wx, wy):
                    grid[row][col] = "#"
                elif math.hypot(wx - p.zone.x, wy - p.zone.y) <= p.zone.radius and grid[row][col] in " =":
                    grid[row][col] = "."

    def put(x: float, y: float, ch: str) -> None:
        col, row = to_cell(x, y)
        if 0 <= row < height and 0 <= col < width:
            grid[row][col] = ch

    for w in spec.walls:
        length = math.hypot(w.x1 - w.x0, w.y1 - w.y0)
        n = max(1, int(length / (cell / 2)))
        for i in range(n + 1):
            put(w.x0 + (w.x1 - w.x0) * i / n, w.y0 + (w.y1 - w.y0) * i / n, _wall_char(w.x1 - w.x0, w.y1 - w.y0))
    letters = _letters(spec)
    for p in places:
        # so desks can be told apart; a spot on a map has no box, so its letter marks the spot
        put(p.x - p.width / 2 + cell if p.solid else p.x, p.y, letters[p.name])
    present = [o for o in spec.objects if o.name in poses]  # one taken away (a fault) is not drawn
    for o in present:
        ox, oy, _ = poses[o.name]
        put(ox, oy, (o.colour or o.kind)[:1].lower())
    put(rx, ry, _ARROWS[int(((rh + 45) % 360) // 90)])

    legend = "  ".join(
        [f"{letters[p.name]}{'#' if p.solid else ''} {p.name}" for p in spec.places]
        + [f"{(o.colour or o.kind)[:1].lower()} {o.name}" for o in present]
        + [". zone", *(["= belt"] if belt is not None else []), *(["-| wall"] if spec.walls else []), "^ robot"]
    )
    border = "+" + "-" * width + "+"
    top = border
    if spec.compass:
        mark = " N ^ north "
        at = (len(border) - len(mark)) // 2
        top = border[:at] + mark + border[at + len(mark):]
    return "\n".join([top, *("|" + "".join(r) + "|" for r in grid), border, legend])
