"""The user-study worlds (blocks, tools, map), the arm/grasp/place/move primitives and the new file keys."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from world_text import line_of, ok, run, write

from sim2d import DT, World, WorldError, list_worlds, load_world_spec
from sim2d.render import ascii_map, describe

OFFICE = (Path(__file__).resolve().parents[2] / "sim2d" / "worlds" / "office.toml").read_text()




def dist(a: tuple[float, float], b: tuple[float, float]) -> float:
    return math.hypot(a[0] - b[0], a[1] - b[1])


def pos(world: World, name: str) -> tuple[float, float]:
    x, y, _ = world.body_positions()[name]
    return (x, y)


# -- the worlds load with the names other code relies on --------------------------------


def test_all_worlds_are_shipped() -> None:
    assert {"office", "blocks", "tools", "map", "kitchen"} <= set(list_worlds())


BLOCKS_WHITE = {
    "red_square_block": ("block", "red", "square"),
    "blue_round_block": ("block", "blue", "round"),
    "green_triangle_block": ("block", "green", "triangle"),
    "yellow_arch_block": ("block", "yellow", "arch"),
    "red_box": ("box", "red", None),
}
BLOCKS_BLUE = {
    "orange_star_block": ("block", "orange", "star"),
    "purple_long_block": ("block", "purple", "long"),
    "green_box": ("box", "green", None),
    "blue_box": ("box", "blue", None),
}


def test_blocks_world_has_its_tables_and_objects() -> None:
    spec = load_world_spec("blocks")
    assert spec.grid is None
    assert (spec.robot.x, spec.robot.y, spec.robot.heading) == (0.0, 0.0, 90.0)
    for name, label, x in (("white_table", "white table", -1.5), ("blue_table", "blue table", 1.5)):
        p = spec.place(name)
        assert (p.label, p.kind, p.x, p.y, p.width, p.depth, p.solid) == (label, "table", x, 2.0, 1.6, 0.8, True)
        assert (p.zone.x, p.zone.y) == (x, 1.0)
    objects = {o.name: o for o in spec.objects}
    assert set(objects) == set(BLOCKS_WHITE) | set(BLOCKS_BLUE)
    for table, expected in (("white_table", BLOCKS_WHITE), ("blue_table", BLOCKS_BLUE)):
        zone = spec.place(table).zone
        for name, (kind, colour, shape) in expected.items():
            o = objects[name]
            assert (o.kind, o.colour, o.on, o.type) == (kind, colour, table, "object")
            if shape is not None:
                assert o.shape == shape
            assert spec.place(table).contains(o.x, o.y)
            # reachable from anywhere goTo may stop in (within 0.1 m of the zone centre)
            assert dist((o.x, o.y), (zone.x, zone.y)) <= 0.9
    world = World(spec)
    facts = world.facts()
    for table, expected in (("white_table", BLOCKS_WHITE), ("blue_table", BLOCKS_BLUE)):
        for name in expected:
            assert ("on", name, table) in facts
    assert ("handempty", "robot") in facts


def test_blocks_world_objects_do_not_overlap() -> None:
    spec = load_world_spec("blocks")
    objs = spec.objects
    for i, a in enumerate(objs):
        for b in objs[i + 1:]:
            assert max(abs(a.x - b.x), abs(a.y - b.y)) >= (a.size + b.size) / 2, (a.name, b.name)


def test_tools_world_has_a_bench_a_bolt_and_tools() -> None:
    spec = load_world_spec("tools")
    bench = spec.place("bench")
    assert (bench.label, bench.kind, bench.x, bench.y, bench.width, bench.depth) == ("workbench", "bench", 0.0, 1.5, 2.4, 0.8)
    assert (bench.zone.x, bench.zone.y) == (0.0, 0.6)
    objects = {o.name: o for o in spec.objects}
    assert (objects["bolt"].kind, objects["bolt"].type, objects["bolt"].colour) == ("bolt", "workpiece", "grey")
    tools = {"socket", "pliers", "hammer", "screwdriver", "wrench", "mallet"}
    assert set(objects) == tools | {"bolt"}
    for name in tools:
        assert (objects[name].kind, objects[name].type) == (name, "tool")
    for o in spec.objects:
        assert o.on == "bench" and bench.contains(o.x, o.y)
        assert dist((o.x, o.y), (bench.zone.x, bench.zone.y)) <= 0.9


MAP_PLACES = {"lake": (-2, 3), "city": (3, 2), "forest": (-3, -2), "farm": (2, -3), "mountain": (0, 4), "bridge": (4, -1)}


def test_map_world_has_spots_on_a_grid() -> None:
    spec = load_world_spec("map")
    assert spec.grid == 1.0
    assert {p.name for p in spec.places} == set(MAP_PLACES)
    for name, (x, y) in MAP_PLACES.items():
        p = spec.place(name)
        assert (p.kind, p.x, p.y, p.solid) == (name, x, y, False)
        assert (p.zone.x, p.zone.y, p.zone.radius) == (x, y, 0.3)
    assert spec.place("lake").label == "lake"
    world = World(spec)
    assert world.grid_position() == (0, 0)
    assert World.from_name("office").grid_position() is None


# -- blocks: pick and place --------------------------------------------------------------


def test_blocks_grasp_carry_and_place() -> None:
    world = World.from_name("blocks")
    ok(world, "goTo", "white_table", limit=15)
    assert ("at", "robot", "white_table") in world.facts()
    ok(world, "graspObject", "yellow_arch_block", limit=3)
    facts = world.facts()
    assert ("holding", "robot", "yellow_arch_block") in facts
    assert ("on", "yellow_arch_block", "white_table") not in facts
    assert ("handempty", "robot") not in facts
    assert world.held == "yellow_arch_block"
    assert "holding yellow_arch_block" in describe(world)

    # it is carried: stays just in front of the robot at every step of the drive, never jumps
    world.start("goTo", ("blue_table",))
    last = pos(world, "yellow_arch_block")
    while world.status == "running" and world.time < 60:
        world.step()
        here = pos(world, "yellow_arch_block")
        assert dist(here, last) < 2.0 * DT + 0.02  # a step's worth of travel, swinging included
        assert dist(here, pos(world, "robot")) < 0.4
        last = here
    assert world.status == "succeeded"
    assert dist(pos(world, "yellow_arch_block"), (1.5, 1.0)) < 0.45
    assert ("holding", "robot", "yellow_arch_block") in world.facts()

    ok(world, "placeObject", "yellow_arch_block", "blue_table", limit=3)
    facts = world.facts()
    assert ("on", "yellow_arch_block", "blue_table") in facts
    assert ("holding", "robot", "yellow_arch_block") not in facts
    assert ("handempty", "robot") in facts
    # the other blocks on the blue table were not disturbed, and it stays put
    for name in BLOCKS_BLUE:
        assert ("on", name, "blue_table") in facts
    before = pos(world, "yellow_arch_block")
    for _ in range(60):
        world.step()
    assert dist(pos(world, "yellow_arch_block"), before) < 0.01


def test_grasp_out_of_reach_fails_with_a_reason() -> None:
    world = World.from_name("blocks")
    assert run(world, "graspObject", "red_square_block", limit=3) == "failed"
    assert world.failure and "the red square block is out of reach" in world.failure
    assert world.held is None and ("on", "red_square_block", "white_table") in world.facts()
    # at the white table the blue table's blocks are still out of reach
    ok(world, "goTo", "white_table", limit=15)
    assert run(world, "graspObject", "orange_star_block", limit=3) == "failed"
    assert world.failure and "out of reach" in world.failure


def test_grasp_while_holding_and_bad_places_fail_with_reasons() -> None:
    world = World.from_name("blocks")
    ok(world, "goTo", "white_table", limit=15)
    ok(world, "graspObject", "red_square_block", limit=3)
    assert run(world, "graspObject", "blue_round_block", limit=3) == "failed"
    assert world.failure == "already holding the red square block"
    assert run(world, "placeObject", "blue_round_block", "white_table", limit=3) == "failed"
    assert world.failure == "not holding the blue round block"
    assert run(world, "placeObject", "red_square_block", "blue_table", limit=3) == "failed"
    assert world.failure and world.failure.startswith("the blue table is out of reach")
    assert world.held == "red_square_block"
    # putting it back where it came from: its old spot is free again
    ok(world, "placeObject", "red_square_block", "white_table", limit=3)
    assert ("on", "red_square_block", "white_table") in world.facts()


def test_placing_on_an_occupied_centre_offsets_the_object() -> None:
    world = World.from_name("office")
    ok(world, "goTo", "alpha_desk")
    ok(world, "driveUntilObstacle", limit=6)
    ok(world, "graspObject", "red_block", limit=3)
    ok(world, "goTo", "beta_desk")
    ok(world, "placeObject", "red_block", "beta_desk", limit=3)
    red, blue = pos(world, "red_block"), pos(world, "blue_block")
    assert max(abs(red[0] - blue[0]), abs(red[1] - blue[1])) >= 0.1  # side by side, not stacked
    facts = world.facts()
    assert ("on", "red_block", "beta_desk") in facts and ("on", "blue_block", "beta_desk") in facts


def test_unknown_objects_and_places_raise() -> None:
    world = World.from_name("blocks")
    with pytest.raises(ValueError, match="unknown object 'pink_block'"):
        world.start("graspObject", ("pink_block",))
    with pytest.raises(ValueError, match="unknown place 'green_table'"):
        world.start("placeObject", ("red_box", "green_table"))
    with pytest.raises(ValueError, match="takes 0 argument"):
        world.start("raiseArm", ("now",))
    assert world.status == "idle"


# -- office: arm, creeping up to the desk, grasping from there ---------------------------


def test_office_raise_arm_creep_to_desk_and_grasp() -> None:
    world = World.from_name("office")
    ok(world, "goTo", "alpha_desk", limit=15)
    _, _, heading = world.robot_pose
    assert abs(heading - 90) < 3  # it faces the desk (straight ahead, +y)
    start = world.time
    ok(world, "raiseArm", limit=3)
    assert 0.9 <= world.time - start <= 1.2
    assert world.arm_up and ("arm-up", "robot") in world.facts()
    y0 = world.robot_pose[1]
    ok(world, "driveUntilObstacle", limit=6)
    x, y, _ = world.robot_pose
    assert 0.1 <= y - y0 <= 0.45  # a short creep forward...
    assert 0.05 <= 3.7 - (y + 0.25) <= 0.16  # ...stopping ~0.15 m short of the desk's front edge
    assert ("at", "robot", "alpha_desk") in world.facts()
    ok(world, "graspObject", "red_block", limit=3)
    facts = world.facts()
    assert ("holding", "robot", "red_block") in facts
    assert ("at", "robot", "alpha_desk") in facts
    assert "arm up" in describe(world)
    ok(world, "lowerArm", limit=3)
    assert not world.arm_up and ("arm-up", "robot") not in world.facts()


def test_raise_arm_twice_is_immediate_and_halt_leaves_it_down() -> None:
    world = World.from_name("office")
    world.start("raiseArm", ())
    for _ in range(30):
        world.step()
    world.halt()
    assert not world.arm_up  # halted half-way: the arm did not get there
    ok(world, "raiseArm", limit=3)
    start = world.time
    ok(world, "raiseArm", limit=3)
    assert world.time - start < 0.1


def test_drive_until_obstacle_gives_up_in_open_space() -> None:
    world = World.from_name("map")
    assert run(world, "driveUntilObstacle", limit=10) == "failed"
    assert world.failure and "no obstacle" in world.failure
    assert 1.0 < world.robot_pose[1] < 2.0  # ~5 s at 0.3 m/s


# -- map: moving by grid squares ---------------------------------------------------------


def test_map_move_down_one_square() -> None:
    world = World.from_name("map")
    ok(world, "move", "down", "1", limit=8)
    assert world.grid_position() == (0, -1)
    assert dist(pos(world, "robot"), (0.0, -1.0)) <= 0.05
    assert abs(world.robot_pose[2] - 270) < 3


def test_map_halted_move_then_move_back_up() -> None:
    world = World.from_name("map")
    ok(world, "move", "down", "1", limit=8)
    world.start("move", ("down", "2"))
    for _ in range(int(1.0 / DT)):
        world.step()
    world.halt()
    for _ in range(60):
        world.step()
    x, y, _ = world.robot_pose
    assert -3.0 + 0.5 < y < -1.0 - 0.2  # part-way there, not at the target
    ok(world, "move", "up", "1", limit=10)  # one square up from where it stopped
    assert dist(pos(world, "robot"), (x, y + 1.0)) <= 0.05
    assert abs(world.robot_pose[2] - 90) < 3
    ok(world, "move", "right", "2", limit=10)
    assert dist(pos(world, "robot"), (x + 2.0, y + 1.0)) <= 0.05


def test_map_go_to_city_drives_over_other_spots() -> None:
    world = World.from_name("map")
    ok(world, "goTo", "city", limit=15)
    assert world.grid_position() == (3, 2)
    assert ("at", "robot", "city") in world.facts()
    ok(world, "goTo", "forest", limit=20)
    assert world.grid_position() == (-3, -2)
    assert "F" in ascii_map(world)


def test_move_validates_its_arguments() -> None:
    world = World.from_name("map")
    with pytest.raises(ValueError, match="unknown direction 'north'"):
        world.start("move", ("north", "1"))
    with pytest.raises(ValueError, match="distance must be a number"):
        world.start("move", ("up", "two"))
    with pytest.raises(ValueError, match="distance must be positive"):
        world.start("move", ("up", "0"))
    assert world.status == "idle"


# -- world file additions ----------------------------------------------------------------


def test_office_objects_default_to_plain_objects() -> None:
    spec = load_world_spec("office")
    assert all(o.type == "object" and o.size_word is None for o in spec.objects)
    assert all(p.solid for p in spec.places)
    assert spec.grid is None


def test_object_type_and_size_word_are_read_and_checked(tmp_path: Path) -> None:
    text = OFFICE.replace('kind = "block"', 'kind = "block"\ntype = "food"\nsize_word = "small"', 1)
    red = {o.name: o for o in load_world_spec(write(tmp_path, text)).objects}["red_block"]
    assert (red.type, red.size_word) == ("food", "small")
    bad = OFFICE.replace('kind = "block"', 'kind = "block"\ntype = "weapon"', 1)
    with pytest.raises(WorldError) as e:
        load_world_spec(write(tmp_path, bad))
    assert e.value.line == line_of(bad, 'type = "weapon"')
    assert "'type' must be one of object, tool, food, workpiece" in str(e.value)
    bad = OFFICE.replace('kind = "block"', 'kind = "block"\nsize_word = "huge"', 1)
    with pytest.raises(WorldError, match="'size_word' must be one of small, large"):
        load_world_spec(write(tmp_path, bad))


def test_a_tools_uses_are_read_and_checked(tmp_path: Path) -> None:
    tools = {o.name: o for o in load_world_spec("tools").objects}
    assert tools["hammer"].affords == ("hit",) and tools["screwdriver"].affords[0] == "turn"
    assert tools["bolt"].affords == ()
    text = OFFICE.replace('kind = "block"', 'kind = "block"\ntype = "tool"\naffords = ["hit", "turn"]', 1)
    red = {o.name: o for o in load_world_spec(write(tmp_path, text)).objects}["red_block"]
    assert red.affords == ("hit", "turn")
    for extra, message in [('type = "tool"\naffords = ["saw"]', "'affords' holds 'saw', not one of turn, hit"),
                           ('affords = ["hit"]', "only a tool affords uses"),
                           ('type = "tool"\naffords = "hit"', "'affords' must be an array of tool uses")]:
        bad = OFFICE.replace('kind = "block"', f'kind = "block"\n{extra}', 1)
        with pytest.raises(WorldError) as e:
            load_world_spec(write(tmp_path, bad))
        assert message in str(e.value) and e.value.line == line_of(bad, "affords"), str(e.value)


def test_non_solid_place_needs_no_size_and_is_driven_over(tmp_path: Path) -> None:
    text = OFFICE.replace("width = 1.2\ndepth = 0.6\nzone = { x = 3.0", "solid = false\nzone = { x = 3.0")
    spec = load_world_spec(write(tmp_path, text))
    beta = spec.place("beta_desk")
    assert (beta.solid, beta.width, beta.depth) == (False, 0.0, 0.0)
    # a solid place still needs its size
    with pytest.raises(WorldError, match="missing key 'width'"):
        load_world_spec(write(tmp_path, OFFICE.replace("width = 1.2\ndepth = 0.6\nzone = { x = 3.0", "zone = { x = 3.0")))
    with pytest.raises(WorldError, match="'solid' must be true or false"):
        load_world_spec(write(tmp_path, OFFICE.replace('kind = "desk"', 'kind = "desk"\nsolid = "no"', 1)))


def test_grid_is_read_and_must_be_positive(tmp_path: Path) -> None:
    text = OFFICE.replace('name = "office"', 'name = "office"\ngrid = 0.5', 1)
    assert load_world_spec(write(tmp_path, text)).grid == 0.5
    bad = OFFICE.replace('name = "office"', 'name = "office"\ngrid = 0', 1)
    with pytest.raises(WorldError) as e:
        load_world_spec(write(tmp_path, bad))
    assert e.value.line == line_of(bad, "grid = 0")


def test_unknown_table_is_rejected_at_its_header(tmp_path: Path) -> None:
    text = OFFICE + '\n[[recipe]]\nname = "lunch"\n'  # [[meal]] is known since the kitchen world
    path = write(tmp_path, text)
    with pytest.raises(WorldError) as e:
        load_world_spec(path)
    assert e.value.line == line_of(text, "[[recipe]]")
    assert "unknown table 'recipe'" in str(e.value) and str(e.value).startswith(f"{path}:")
