"""World files that describe an impossible world are refused, naming the file, the line, the field and the
other body involved; every shipped world is possible, and its computed bounds hold everything in it."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import pytest
from world_text import line_of, write

from sim2d import WorldError, list_worlds, load_world_spec
from sim2d import world as sim_world
from sim2d import world_file
from sim2d.world_file import BOUNDS_MARGIN, ROBOT_RADIUS, WorldSpec, parse_world

BASE = """name = "t"

[robot]
x = 0.0
y = 0.0

[[place]]
name = "alpha_desk"
label = "Alpha desk"
kind = "desk"
x = -3.0
y = 4.0
width = 1.2
depth = 0.6
zone = { x = -3.0, y = 3.2, radius = 0.5 }

[[place]]
name = "beta_desk"
label = "Beta desk"
kind = "desk"
x = 3.0
y = 4.0
width = 1.2
depth = 0.6
zone = { x = 3.0, y = 3.2, radius = 0.5 }

[[object]]
name = "red_block"
kind = "block"
size = 0.1
on = "alpha_desk"

[[object]]
name = "blue_block"
kind = "block"
size = 0.1
on = "beta_desk"
"""

# A rug the robot drives over (not solid), with a footprint things can lie on, south of the robot.
RUG = """
[[place]]
name = "rug"
label = "rug"
kind = "rug"
solid = false
x = {x}
y = {y}
width = 2.0
depth = 2.0
zone = {{ x = {zx}, y = {zy}, radius = 0.3 }}
"""


def wall(x0: float, y0: float, x1: float, y1: float) -> str:
    return f"\n[[wall]]\nx0 = {x0}\ny0 = {y0}\nx1 = {x1}\ny1 = {y1}\n"


def sub(old: str, new: str, nth: int = 0) -> Callable[[str], str]:
    """An edit replacing the nth occurrence of `old` (which must be there)."""
    def edit(text: str) -> str:
        parts = text.split(old)
        assert len(parts) > nth + 1, old
        return old.join(parts[: nth + 1]) + new + old.join(parts[nth + 1:])
    return edit


def add(more: str) -> Callable[[str], str]:
    return lambda text: text + more


def both(*edits: Callable[[str], str]) -> Callable[[str], str]:
    def edit(text: str) -> str:
        for e in edits:
            text = e(text)
        return text
    return edit


@dataclass(frozen=True)
class Bad:
    """One way to describe an impossible world, and what its error must say."""

    edit: Callable[[str], str]
    line: tuple[str, int]  # the line the error points at: (what it starts with, which one)
    says: tuple[str, ...]  # in the message: what is wrong, the field
    other: tuple[str, int] | None  # the other body's header line, named "(defined at line N"


# BOX: four walls closing in beta_desk's zone (clear of the desk, whose front edge is at y = 3.7)
BOX = wall(2.0, 2.4, 4.0, 2.4) + wall(4.0, 2.4, 4.0, 3.6) + wall(4.0, 3.6, 2.0, 3.6) + wall(2.0, 3.6, 2.0, 2.4)

BAD = {
    "nan": Bad(sub("x = 3.0", "x = nan"), ("x = nan", 0),
               ("place 'beta_desk': 'x' must be a finite number, not nan",), None),
    "inf": Bad(sub("y = 0.0", "y = -inf"), ("y = -inf", 0), ("[robot]: 'y' must be a finite number, not -inf",), None),
    "inf in a zone": Bad(sub("radius = 0.5", "radius = inf", 1), ("zone = { x = 3.0", 0),
                         ("place 'beta_desk' zone: 'radius' must be a finite number, not inf",), None),
    "inf heading": Bad(sub("y = 0.0", "y = 0.0\nheading = inf"), ("heading = inf", 0),
                       ("[robot]: 'heading' must be a finite number, not inf",), None),
    "out-of-range coordinate": Bad(sub("x = 3.0", "x = 30000.0"), ("x = 30000.0", 0),
                                   ("place 'beta_desk': 'x' must be between -10000 and 10000, not 30000.0",), None),
    "out-of-range size": Bad(sub("size = 0.1", "size = 1e5"), ("size = 1e5", 0),
                             ("object 'red_block': 'size' must be at most 10000, not 100000.0",), None),
    "huge integer": Bad(sub("x = 0.0", "x = 100000000000000000000000"), ("x = 1000", 0),
                        ("[robot]: 'x' must be between -10000 and 10000",), None),
    "overlapping desks": Bad(sub("x = 3.0", "x = -2.5"), ("x = -2.5", 0),
                             ("place 'beta_desk' overlaps place 'alpha_desk'", "'x', 'y', 'width', 'depth'",
                              "x -3.1 to -1.9, y 3.7 to 4.3", "x -3.6 to -2.4"), ("[[place]]", 0)),
    "overlapping objects": Bad(sub('on = "beta_desk"', 'on = "alpha_desk"\nx = -2.95\ny = 4.0'), ("x = -2.95", 0),
                               ("object 'blue_block' overlaps object 'red_block'", "'x', 'y' = (-2.95, 4.0)",
                                "(-3.0, 4.0)"), ("[[object]]", 0)),
    "object crossing a wall": Bad(
        add(RUG.format(x=0.0, y=-3.0, zx=1.0, zy=-3.0) + wall(0.0, -4.0, 0.0, -2.5)
            + '\n[[object]]\nname = "green_block"\nkind = "block"\nsize = 0.1\non = "rug"\n'),
        ('on = "rug"', 0), ("object 'green_block' crosses wall #1", "from (0.0, -4.0) to (0.0, -2.5)",
                            "(0.0, -3.0) (the centre of its 'on' place)"), ("[[wall]]", 0)),
    "desk crossing a wall": Bad(add(wall(-5.0, 4.0, -2.0, 4.0)), ("x = -3.0", 0),
                                ("place 'alpha_desk' crosses wall #1", "'x', 'y', 'width', 'depth'"), ("[[wall]]", 0)),
    "object on nothing": Bad(sub('on = "beta_desk"', "x = 1.0\ny = 2.0"), ("x = 1.0", 0),
                             ("object 'blue_block' rests on nothing", "'x', 'y' = (1.0, 2.0)",
                              "the nearest is place 'beta_desk'"), ("[[place]]", 1)),
    "object off its on place": Bad(sub('on = "beta_desk"', 'on = "beta_desk"\nx = 1.0'), ("x = 1.0", 0),
                                   ("object 'blue_block' is not on place 'beta_desk'", "'x', 'y' = (1.0, 4.0)",
                                    "x 2.4 to 3.6, y 3.7 to 4.3"), ("[[place]]", 1)),
    "robot inside a desk": Bad(sub("x = 0.0\ny = 0.0", "x = -2.9\ny = 3.6"), ("x = -2.9", 0),
                               ("[robot]: the robot overlaps place 'alpha_desk'", "'x', 'y' = (-2.9, 3.6)"),
                               ("[[place]]", 0)),
    "robot on an object": Bad(
        add(RUG.format(x=0.0, y=0.0, zx=0.0, zy=-0.6)
            + '\n[[object]]\nname = "green_block"\nkind = "block"\nsize = 0.1\non = "rug"\nx = 0.2\n'),
        ("x = 0.0", 0), ("[robot]: the robot overlaps object 'green_block'", "'x', 'y' = (0.0, 0.0)"),
        ("[[object]]", 2)),
    "robot in a wall": Bad(add(wall(-1.0, 0.2, 1.0, 0.2)), ("x = 0.0", 0),
                           ("[robot]: the robot overlaps wall #1", "'x', 'y' = (0.0, 0.0)"), ("[[wall]]", 0)),
    "zone inside a desk": Bad(sub("zone = { x = 3.0, y = 3.2", "zone = { x = -3.0, y = 4.1"), ("zone = { x = -3.0", 1),
                              ("place 'beta_desk' zone: no room for the robot at its centre 'x', 'y' = (-3.0, 4.1)",
                               "overlaps place 'alpha_desk'"), ("[[place]]", 0)),
    "zone unreachable behind closed walls": Bad(
        add(BOX), ("zone = { x = 3.0", 0),
        ("place 'beta_desk' zone: the robot cannot reach it from its start", "'x', 'y' = (3.0, 3.2)",
         "at (0.0, 0.0)"), ("[robot]", 0)),
    "something outside explicit [bounds]": Bad(
        sub('name = "t"\n', 'name = "t"\n\n[bounds]\nx0 = -5.0\ny0 = -2.0\nx1 = 2.0\ny1 = 6.0\n'), ("x = 3.0", 0),
        ("place 'beta_desk': 'x' puts its footprint (x 2.4 to 3.6, y 3.7 to 4.3) outside [bounds]",
         "x -5.0 to 2.0, y -2.0 to 6.0"), ("[bounds]", 0)),
    "the robot outside explicit [bounds]": Bad(
        sub('name = "t"\n', 'name = "t"\n\n[bounds]\nx0 = -5.0\ny0 = -0.1\nx1 = 5.0\ny1 = 6.0\n'), ("y = 0.0", 0),
        ("[robot]: 'y' puts the robot (x -0.25 to 0.25, y -0.25 to 0.25) outside [bounds]",), ("[bounds]", 0)),
    "empty [bounds]": Bad(sub('name = "t"\n', 'name = "t"\n\n[bounds]\nx0 = 5.0\ny0 = -5.0\nx1 = 5.0\ny1 = 6.0\n'),
                          ("x1 = 5.0", 0), ("[bounds]: 'x1' must be greater than 'x0' (5.0), not 5.0",), None),
}


@pytest.mark.parametrize("bad", BAD.values(), ids=BAD.keys())
def test_an_impossible_world_is_refused_naming_file_line_field_and_other_body(tmp_path: Path, bad: Bad) -> None:
    assert parse_world(BASE, "base.toml")  # the world it starts from is possible
    text = bad.edit(BASE)
    path = write(tmp_path, text)
    with pytest.raises(WorldError) as e:
        load_world_spec(path)
    message = str(e.value)
    line = line_of(text, *bad.line)
    assert e.value.file == str(path) and e.value.line == line, message
    assert message.startswith(f"{path}:{line}: "), message
    for part in bad.says:
        assert part in message, message
    if bad.other is not None:
        assert f"(defined at line {line_of(text, *bad.other)}" in message, message


# -- what stays possible -------------------------------------------------------------------------


@pytest.mark.parametrize("edit", [
    sub("x = 3.0", "x = -1.8"),  # desks edge to edge touch, and do not overlap
    sub('on = "beta_desk"', 'on = "alpha_desk"\nx = -2.9\ny = 4.0'),  # blocks side by side
    sub("y = 0.0", "y = 0.0\nheading = -630.5"),  # any finite heading
    sub("x = 0.0\ny = 0.0", "x = -3.0\ny = 4.0\noverhead = true"),
    add(RUG.format(x=-3.0, y=4.0, zx=-3.0, zy=3.2)),  # a place that is not solid may overlap a desk
    add(wall(-5.0, 3.6, -1.0, 3.6)),  # a wall just behind the zone, just in front of the desk
    add(BOX.replace("x0 = 2.0\ny0 = 2.4\nx1 = 4.0", "x0 = 2.6\ny0 = 2.4\nx1 = 4.0")),  # a gap as narrow as a doorway's
], ids=["touching desks", "touching blocks", "heading", "overhead robot in a desk", "rug under a desk",
        "wall at the zone", "a doorway-wide gap in the walls"])
def test_a_possible_world_loads(edit: Callable[[str], str]) -> None:
    assert isinstance(parse_world(edit(BASE), "ok.toml"), WorldSpec)


def test_explicit_bounds_are_read() -> None:
    text = BASE.replace('name = "t"\n', 'name = "t"\n[bounds]\nx0 = -4.0\ny0 = -1\nx1 = 4\ny1 = 5.0\n')
    assert parse_world(text).bounds == (-4.0, -1.0, 4.0, 5.0)
    # touching the bounds is inside them
    text = BASE.replace('name = "t"\n', 'name = "t"\n[bounds]\nx0 = -3.6\ny0 = -0.25\nx1 = 3.6\ny1 = 4.3\n')
    assert parse_world(text).bounds == (-3.6, -0.25, 3.6, 4.3)


def test_the_robot_radius_is_the_simulations() -> None:
    assert ROBOT_RADIUS == sim_world.ROBOT_RADIUS


@pytest.mark.parametrize("size", [90.0, 200.0, 450.0, 9000.0])
def test_a_big_world_with_walls_loads(size: float) -> None:
    text = BASE.replace('name = "t"\n', f'name = "t"\n[bounds]\nx0 = {-size}\ny0 = {-size}\nx1 = {size}\ny1 = {size}\n')
    # a long wall, a slanted one, and the usual closed box (still found where the grid is fine enough)
    text += wall(-size + 1, 10.0, size - 1, 10.0) + wall(-size / 2, -size / 2, size / 2, -size / 3) + BOX
    if size <= 200:  # cells of 0.1 and 0.2 m
        with pytest.raises(WorldError, match="the robot cannot reach it"):
            parse_world(text)
    else:
        parse_world(text)  # cells too coarse to see a thin wall, or (9000) no grid: not checked


# -- the shipped worlds ---------------------------------------------------------------------------


def extent(spec: WorldSpec) -> tuple[float, float, float, float]:
    """The box around everything in a world, worked out here independently of world_file."""
    xs: list[float] = []
    ys: list[float] = []

    def box(x: float, y: float, hw: float, hd: float) -> None:
        xs.extend((x - hw, x + hw))
        ys.extend((y - hd, y + hd))

    r = spec.robot
    box(r.x, r.y, ROBOT_RADIUS, ROBOT_RADIUS)
    for p in spec.places:
        box(p.x, p.y, p.width / 2, p.depth / 2)
        box(p.zone.x, p.zone.y, p.zone.radius, p.zone.radius)
        if p.carried and spec.conveyor is not None:
            d = spec.conveyor.station - spec.conveyor.start
            box(p.x + d, p.y, p.width / 2, p.depth / 2)
            box(p.zone.x + d, p.zone.y, p.zone.radius, p.zone.radius)
    for o in spec.objects:
        box(o.x, o.y, o.size / 2, o.size / 2)
    for w in spec.walls:
        box(w.x0, w.y0, w.thickness / 2, w.thickness / 2)
        box(w.x1, w.y1, w.thickness / 2, w.thickness / 2)
    c = spec.conveyor
    if c is not None:
        box((c.x0 + c.x1) / 2, c.y, (c.x1 - c.x0) / 2, c.width / 2)
    return (min(xs), min(ys), max(xs), max(ys))


@pytest.mark.parametrize("name", list_worlds())
def test_every_shipped_world_loads_with_bounds_around_everything(name: str) -> None:
    spec = load_world_spec(name)
    assert spec.bounds is not None
    x0, y0, x1, y1 = spec.bounds
    ex0, ey0, ex1, ey1 = extent(spec)
    if "[bounds]" in world_file._shipped().joinpath(f"{name}.toml").read_text(encoding="utf-8").split("# Any other key")[1]:
        assert x0 <= ex0 and y0 <= ey0 and ex1 <= x1 and ey1 <= y1  # given in the file: around everything
    else:
        assert (x0, y0, x1, y1) == pytest.approx((ex0 - BOUNDS_MARGIN, ey0 - BOUNDS_MARGIN,
                                                  ex1 + BOUNDS_MARGIN, ey1 + BOUNDS_MARGIN))
    for p in spec.places:
        assert x0 < p.x - p.width / 2 and p.x + p.width / 2 < x1 and y0 < p.y - p.depth / 2 and p.y + p.depth / 2 < y1
        assert x0 < p.zone.x - p.zone.radius and p.zone.x + p.zone.radius < x1
        assert y0 < p.zone.y - p.zone.radius and p.zone.y + p.zone.radius < y1
    for o in spec.objects:
        assert x0 < o.x - o.size / 2 and o.x + o.size / 2 < x1 and y0 < o.y - o.size / 2 and o.y + o.size / 2 < y1
    for w in spec.walls:
        for x, y in ((w.x0, w.y0), (w.x1, w.y1)):
            assert x0 < x < x1 and y0 < y < y1
    assert x0 + ROBOT_RADIUS < spec.robot.x < x1 - ROBOT_RADIUS
    assert y0 + ROBOT_RADIUS < spec.robot.y < y1 - ROBOT_RADIUS


def test_the_shipped_worlds_share_one_schema_comment() -> None:
    heads = set()
    for name in list_worlds():
        text = world_file._shipped().joinpath(f"{name}.toml").read_text(encoding="utf-8")
        head = text[: text.index("# Any other key or table is an error")]
        assert "[bounds]  x0, y0, x1, y1" in head
        heads.add(head)
    assert len(heads) == 1
