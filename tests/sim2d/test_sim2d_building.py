"""The building world: walls the physics enforces, doorways, landmarks, and continuous moves in metres and degrees."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from world_text import line_of, ok, run, write

from sim2d import World, WorldError, load_world_spec
from sim2d.primitives import PRIMITIVES
from sim2d.render import ascii_map, describe
from sim2d.world import ROBOT_RADIUS, Picture

DOORWAYS = {"kitchen_doorway": (-6.0, 1.0), "office_doorway": (4.0, 1.0), "lab_doorway": (-3.0, -1.0),
            "lounge_doorway": (6.0, -1.0)}
LANDMARKS = {"hallway_end": "hallway end", "front_door": "front door", "exit_sign": "exit sign", "cone": "orange cone",
             "kitchen": "kitchen", "kitchen_table": "kitchen table", "plant": "potted plant", "office": "office",
             "office_chair": "office chair", "lab": "lab", "filing_cabinet": "filing cabinet", "lounge": "lounge",
             "sofa": "blue sofa", "hallway": "hallway",
             # landmarks commanders mention (issue 25)
             "fire_extinguisher": "fire extinguisher", "crate": "wooden crate", "calendar": "calendar",
             "shovel": "shovel", "boxes": "boxes"}
COMPASS = {"north": 0, "northeast": 45, "east": 90, "southeast": 135, "south": 180, "southwest": 225, "west": 270,
           "northwest": 315}


def building() -> World:
    return World.from_name("building")


def angle_diff(a: float, b: float) -> float:
    return abs((a - b + 180.0) % 360.0 - 180.0)


def wall_gap(world: World) -> float:
    """The robot's edge to the nearest wall's surface (negative: in contact)."""
    x, y, _ = world.robot_pose
    return min(w.distance(x, y) - w.thickness / 2 - ROBOT_RADIUS for w in world.spec.walls)


def settle(world: World, seconds: float) -> None:
    for _ in range(round(seconds * 60)):
        world.step()


# -- the world --------------------------------------------------------------------------------


def test_building_loads_with_walls_doorways_and_landmarks() -> None:
    spec = load_world_spec("building")
    assert spec.compass and len(spec.walls) == 12
    places = {p.name: p for p in spec.places}
    assert set(places) == set(DOORWAYS) | set(LANDMARKS)
    for name, (x, y) in DOORWAYS.items():
        p = places[name]
        assert (p.kind, p.solid, p.zone.x, p.zone.y) == ("doorway", False, x, y)
        assert p.label == name.replace("_", " ")
    for name, label in LANDMARKS.items():
        assert places[name].label == label and places[name].label.split()[-1] == places[name].kind
    assert places["hallway_end"].kind == "end"
    assert dict(spec.synonyms) == {"sofa": ("couch",), "cone": ("pylon",), "crate": ("wooden box",),
                                   "calendar": ("wall calendar",), "shovel": ("spade",),
                                   "boxes": ("cardboard boxes", "pile of boxes", "stack of boxes"),
                                   "hallway": ("hall", "corridor")}
    world = World(spec)
    assert (spec.robot.x, spec.robot.y) == (-8.0, 0.0) and abs(spec.robot.y) < 1  # in the hallway
    assert world.heading_degrees() == pytest.approx(90.0)  # heading 0 = +x = east
    assert world.facts() == {("handempty", "robot"), ("facing", "robot", "east"), ("in", "robot", "hallway")}
    for name in ("drive", "turn", "face", "goThrough", "takePicture"):
        assert name in world.primitives() and PRIMITIVES[name].name == name


def test_the_map_draws_walls_doorways_and_north() -> None:
    world = building()
    text = ascii_map(world)
    top, *rows = text.splitlines()
    assert "N ^ north" in top
    assert "|" in "".join(r[1:-1] for r in rows[:-2]) and "-----" in "".join(rows[:-2])
    assert sum(r.count(":") for r in rows[:-2]) == 4  # a doorway in each gap
    assert ": kitchen_doorway" in rows[-1] and "-| wall" in rows[-1]
    assert describe(world) == "robot (-8.0, 0.0) bearing 90° east, at no place"
    # the other worlds draw as before: no north mark
    assert "north" not in ascii_map(World.from_name("office")).splitlines()[0]


# -- drive ------------------------------------------------------------------------------------


def test_drive_ten_feet_moves_3_05_m_read_off_the_body() -> None:
    world = building()
    ok(world, "drive", "3.048", limit=20)
    x, y, _ = world.robot_pose
    assert math.hypot(x + 8.0, y) == pytest.approx(3.048, abs=0.02)
    assert abs(y) < 0.01 and world.heading_degrees() == pytest.approx(90.0, abs=1)
    assert world.time < 6.0
    ok(world, "drive", "-1.5")  # backwards, from where this one begins
    assert world.robot_pose[0] == pytest.approx(-8.0 + 3.048 - 1.5, abs=0.02)
    assert world.robot_body.velocity.length < 0.02


def test_a_wall_stops_the_robot_and_it_says_how_far_it_got() -> None:
    world = building()
    ok(world, "face", "0")
    assert run(world, "drive", "3") == "failed"
    x, y, _ = world.robot_pose
    assert y < 1.0 - ROBOT_RADIUS and wall_gap(world) > 0  # it stopped short of the wall at y = 1
    assert world.failure == f"a wall is in the way after {y:.2f} m"
    assert y == pytest.approx(0.65, abs=0.03)  # 0.95 (the wall's face) - 0.25 (radius) - 0.05 (gap)
    settle(world, 2)
    assert world.robot_pose[1] == pytest.approx(y, abs=0.005)
    # backwards into the west wall
    world = building()
    assert run(world, "drive", "-4") == "failed"
    assert world.failure is not None and world.failure.startswith("a wall is in the way after 1.6")
    assert world.robot_pose[0] > -10.0 + ROBOT_RADIUS


def test_the_physics_holds_a_wall_even_when_pushed() -> None:
    world = building()
    world.control_body.angle = math.pi / 2
    world.robot_body.angle = math.pi / 2
    for _ in range(300):  # shove it north at 1 m/s for 5 s, with no primitive sensing anything
        world.drive(1.0, 0.0)
        world.step()
    assert world.robot_pose[1] < 1.0 - ROBOT_RADIUS + 0.01


def test_drive_stops_for_a_solid_place_and_names_it() -> None:
    world = building()
    world.robot_body.position = world.control_body.position = (1.5, 0.6)
    ok(world, "face", "180")
    assert run(world, "drive", "2") == "failed"
    assert world.failure is not None and world.failure.startswith("the orange cone is in the way after ")


# -- turn and face ----------------------------------------------------------------------------


def test_turn_ninety_then_minus_forty_five() -> None:
    world = building()
    x0, y0, _ = world.robot_pose
    ok(world, "turn", "90")  # left: from east to north
    assert angle_diff(world.heading_degrees(), 0.0) <= 1.0
    ok(world, "turn", "-45")  # right: north-east
    assert angle_diff(world.heading_degrees(), 45.0) <= 1.0
    assert ("facing", "robot", "northeast") in world.facts()
    x, y, _ = world.robot_pose
    assert math.hypot(x - x0, y - y0) < 0.01  # in place


def test_turn_is_unwrapped_so_a_full_turn_turns() -> None:
    world = building()
    a0 = world.robot_body.angle
    ok(world, "turn", "360")
    assert math.degrees(world.robot_body.angle - a0) == pytest.approx(360.0, abs=1.0)
    assert world.time > 3.0  # it really went round (2 rad/s at most)


@pytest.mark.parametrize("word,bearing", sorted(COMPASS.items()))
def test_face_each_compass_bearing(word: str, bearing: int) -> None:
    world = building()
    a0 = world.robot_body.angle
    ok(world, "face", str(bearing))
    assert angle_diff(world.heading_degrees(), bearing) <= 1.0
    assert ("facing", "robot", word) in world.facts()
    assert [f for f in world.facts() if f[0] == "facing"] == [("facing", "robot", word)]
    turned = math.degrees(world.robot_body.angle - a0)
    assert abs(turned) <= 180.0 + 1.0  # the shortest way
    ok(world, "face", word)  # the word does the same
    assert angle_diff(world.heading_degrees(), bearing) <= 1.0


def test_facing_holds_only_within_five_degrees() -> None:
    world = building()
    ok(world, "turn", "4")
    assert ("facing", "robot", "east") in world.facts()
    ok(world, "turn", "4")
    assert not any(f[0] == "facing" for f in world.facts())
    assert world.heading_degrees() == pytest.approx(82.0, abs=1.0)
    assert not any(f[0] == "facing" for f in World.from_name("office").facts())  # compass worlds only


@pytest.mark.parametrize("prim,arg", [("drive", "far"), ("drive", "inf"), ("drive", "nan"), ("turn", "left"),
                                      ("face", "up"), ("goThrough", "kitchen"), ("goThrough", "nowhere")])
def test_bad_arguments_are_refused_before_anything_moves(prim: str, arg: str) -> None:
    world = building()
    ok(world, "drive", "0.5")
    world.start("drive", ("2",))
    with pytest.raises(ValueError, match=prim):
        world.start(prim, (arg,))
    assert world.current == ("drive", ("2",))  # the running one goes on


# -- goTo and goThrough -----------------------------------------------------------------------


@pytest.mark.parametrize("place", sorted(set(DOORWAYS) | set(LANDMARKS)))
def test_go_to_every_place_from_the_start_goes_round_walls(place: str) -> None:
    world = building()
    world.start("goTo", (place,))
    nearest = math.inf
    while world.status == "running" and world.time < 40.0:
        world.step()
        nearest = min(nearest, wall_gap(world))
    assert world.status == "succeeded", world.failure
    assert ("at", "robot", place) in world.facts()
    assert nearest > 0.0  # it never touched a wall on the way


def test_go_to_one_place_after_another_across_the_building() -> None:
    world = building()
    for place in ("kitchen_table", "sofa", "plant", "office_chair", "filing_cabinet", "front_door"):
        start = world.time
        ok(world, "goTo", place, limit=60)
        assert ("at", "robot", place) in world.facts()
        assert world.time - start < 45.0
    assert wall_gap(world) > 0


@pytest.mark.parametrize("door", sorted(DOORWAYS))
def test_go_through_a_doorway_ends_on_the_far_side(door: str) -> None:
    world = building()
    _, dy = DOORWAYS[door]
    ok(world, "goThrough", door, limit=40)
    x, y, _ = world.robot_pose
    assert x == pytest.approx(DOORWAYS[door][0], abs=0.1)
    assert y == pytest.approx(dy + math.copysign(1.0, dy), abs=0.1)  # 1 m past the gap, in the room
    # and back through it, to the hallway side
    ok(world, "goThrough", door, limit=20)
    assert world.robot_pose[1] == pytest.approx(dy - math.copysign(1.0, dy), abs=0.1)


# -- takePicture ------------------------------------------------------------------------------


def test_take_picture_lists_what_is_in_front_and_not_behind_walls() -> None:
    world = building()
    ok(world, "takePicture", limit=1)
    assert world.time <= 0.3
    pic = world.pictures[-1]
    assert isinstance(pic, Picture) and (pic.x, pic.y, pic.bearing) == pytest.approx((-8.0, 0.0, 90.0))
    assert pic.seen == ("kitchen_doorway", "lab_doorway", "exit_sign", "cone")  # east along the hallway, nearest first
    assert "hallway_end" not in pic.seen  # 16 m away: out of range
    # facing north, the kitchen table and the plant are in the field of view but behind the hallway's wall
    ok(world, "face", "north")
    ok(world, "takePicture")
    x, y, _ = world.robot_pose
    for name in ("kitchen_table", "plant"):
        p = world.places[name]
        assert angle_diff(math.degrees(math.atan2(p.x - x, p.y - y)), 0.0) < 30 and math.hypot(p.x - x, p.y - y) < 10
    assert world.pictures[-1].seen == ()
    assert len(world.pictures) == 2 and world.pictures[-1].time > world.pictures[0].time
    # from the kitchen doorway it sees into the kitchen
    ok(world, "goThrough", "kitchen_doorway")
    ok(world, "face", "northwest")
    ok(world, "takePicture")
    assert {"kitchen_table", "plant"} <= set(world.pictures[-1].seen)


# -- halting ----------------------------------------------------------------------------------


@pytest.mark.parametrize("prim,arg", [("drive", "5"), ("turn", "180"), ("goTo", "office_chair"),
                                      ("goThrough", "lab_doorway")])
def test_a_halted_primitive_stops_the_robot_and_it_stays_put(prim: str, arg: str) -> None:
    world = building()
    world.start(prim, (arg,))
    settle(world, 1.5)
    assert world.status == "running"
    world.halt()
    assert world.status == "idle" and world.current is None
    settle(world, 2.0)  # braking
    x, y, h = world.robot_pose
    assert world.robot_body.velocity.length < 0.01 and abs(world.robot_body.angular_velocity) < 0.01
    settle(world, 3.0)
    x2, y2, h2 = world.robot_pose
    assert math.hypot(x2 - x, y2 - y) < 0.002 and angle_diff(h, h2) < 0.2


def test_a_new_primitive_pre_empts_a_drive_and_measures_from_where_it_begins() -> None:
    world = building()
    world.start("drive", ("4",))
    settle(world, 1.5)
    x_mid = world.robot_pose[0]
    world.start("drive", ("-1",))  # corrected mid-drive: measured from here
    while world.status == "running":
        world.step()
    assert world.status == "succeeded"
    assert world.robot_pose[0] == pytest.approx(x_mid - 1.0, abs=0.02)
    assert world.time < 10


# -- the file's walls and doorways are checked ---------------------------------------------


BASE = """name = "t"
[robot]
x = 0.0
y = 0.0
"""


def test_a_wall_with_no_length_or_a_bad_key_is_reported_at_its_line(tmp_path) -> None:
    text = BASE + "[[wall]]\nx0 = 1.0\ny0 = 1.0\nx1 = 1.0\ny1 = 1.0\n"
    with pytest.raises(WorldError) as e:
        load_world_spec(write(tmp_path, text))
    assert "wall #1: it has no length" in str(e.value) and e.value.line == line_of(text, "x1 =")
    text = BASE + "[[wall]]\nx0 = 0.0\ny0 = 1.0\nx1 = 2.0\ny1 = 1.0\nthick = 0.2\n"
    with pytest.raises(WorldError) as e:
        load_world_spec(write(tmp_path, text))
    assert "unknown key 'thick'" in str(e.value) and e.value.line == line_of(text, "thick =")
    text = BASE + "[[wall]]\nx0 = 0.0\ny0 = 1.0\nx1 = 2.0\ny1 = 1.0\nthickness = -1\n"
    with pytest.raises(WorldError) as e:
        load_world_spec(write(tmp_path, text))
    assert "'thickness' must be positive" in str(e.value) and e.value.line == line_of(text, "thickness =")


DOOR = """[[wall]]
x0 = -5.0
y0 = 1.0
x1 = -0.5
y1 = 1.0

[[wall]]
x0 = 0.5
y0 = 1.0
x1 = 5.0
y1 = 1.0

[[place]]
name = "door"
label = "doorway"
kind = "doorway"
x = {x}
y = 1.0
solid = {solid}
zone = {{ x = {x}, y = {y}, radius = 0.4 }}
"""


def test_a_doorway_must_be_a_gap_in_a_wall(tmp_path) -> None:
    good = BASE + DOOR.format(x=0.0, y=1.0, solid="false")
    assert load_world_spec(write(tmp_path, good)).place("door").kind == "doorway"
    for x, y, solid, message, key in ((0.0, 1.0, "true", "must have solid = false", "solid ="),
                                      (2.0, 1.0, "false", "is inside the wall", "zone ="),
                                      (0.0, 3.0, "false", "is not on the line of any [[wall]]", "zone =")):
        text = BASE + DOOR.format(x=x, y=y, solid=solid)
        with pytest.raises(WorldError) as e:
            load_world_spec(write(tmp_path, text))
        assert message in str(e.value) and e.value.line == line_of(text, key), str(e.value)
        assert str(e.value).startswith(str(tmp_path))


def test_an_area_that_misses_its_zone_or_is_upside_down_is_named_with_its_line() -> None:
    from sim2d.world_file import parse_world
    text = (Path(__file__).parents[2] / "sim2d" / "worlds" / "building.toml").read_text()
    bad = text.replace("area = { x0 = -10.0, y0 = 1.0, x1 = 0.0, y1 = 7.0 }", "area = { x0 = 0.0, y0 = 1.0, x1 = -10.0, y1 = 7.0 }")
    with pytest.raises(WorldError) as err:
        parse_world(bad, "building.toml")
    assert "lower left corner" in str(err.value) and "building.toml:" in str(err.value)
    far = text.replace("area = { x0 = -10.0, y0 = 1.0, x1 = 0.0, y1 = 7.0 }", "area = { x0 = 1.0, y0 = 1.0, x1 = 2.0, y1 = 7.0 }")
    with pytest.raises(WorldError) as err:
        parse_world(far, "building.toml")
    assert "outside its area" in str(err.value)
