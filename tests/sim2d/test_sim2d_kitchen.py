"""The kitchen world (paper Scenarios 4 and 5): an overhead gripper, nine food bins, a plate on a belt, meals."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from world_text import line_of, ok, run, write

from sim2d import DT, World, WorldError, load_world_spec
from sim2d.render import ascii_map

KITCHEN = (Path(__file__).resolve().parents[2] / "sim2d" / "worlds" / "kitchen.toml").read_text()
OFFICE = (Path(__file__).resolve().parents[2] / "sim2d" / "worlds" / "office.toml").read_text()

FOODS = ["peanut_butter", "orange_juice", "grapes", "fries", "soda", "chicken", "peaches", "cereal", "milk"]




def wait(world: World, seconds: float) -> None:
    for _ in range(round(seconds / DT)):
        world.step()


def pos(world: World, name: str) -> tuple[float, float]:
    x, y, _ = world.body_positions()[name]
    return (x, y)


def test_kitchen_loads_with_bins_foods_plate_and_meals() -> None:
    spec = load_world_spec("kitchen")
    assert spec.robot.overhead and (spec.robot.x, spec.robot.y) == (0.0, 1.0)
    belt = spec.conveyor
    assert belt is not None
    assert (belt.y, belt.x0, belt.x1, belt.start, belt.station, belt.speed) == (0.0, -3.0, 3.0, -2.5, 0.0, 0.5)
    bins = [p for p in spec.places if p.kind == "bin"]
    assert [p.name for p in bins] == [f"{f}_bin" for f in FOODS]
    for x, (p, food) in enumerate(zip(bins, FOODS), start=-4):
        assert (p.x, p.y, p.width, p.depth, p.solid, p.carried) == (x, 2.0, 0.6, 0.6, False, False)
        assert (p.zone.x, p.zone.y, p.zone.radius) == (x, 2.0, 0.3)
        assert p.label == food.replace("_", " ") + " bin"
    plate = spec.place("plate")
    assert (plate.label, plate.kind, plate.carried, plate.solid) == ("plate", "plate", True, False)
    assert (plate.x, plate.y, plate.width, plate.depth, plate.zone.radius) == (-2.5, 0.0, 0.8, 0.8, 0.3)
    objects = {o.name: o for o in spec.objects}
    assert list(objects) == FOODS
    for name, o in objects.items():
        assert (o.type, o.kind, o.on, o.shape) == ("food", name.replace("_", " "), f"{name}_bin", "box")
    assert [(m.name, m.number, m.foods) for m in spec.meals] == [
        ("meal_one", 1, ("peaches", "cereal", "milk")),
        ("meal_two", 2, ("peanut_butter", "orange_juice", "grapes")),
        ("meal_three", 3, ("soda", "fries", "chicken")),
    ]
    assert spec.meal("meal_two").number == 2
    facts = World(spec).facts()
    for name in FOODS:
        assert ("on", name, f"{name}_bin") in facts
    assert not any(f[0] == "on" and f[2] == "plate" for f in facts)
    assert ("handempty", "robot") in facts and not any(f[0] == "at" for f in facts)


def test_other_worlds_have_no_conveyor_or_meals() -> None:
    for name in ("office", "blocks", "tools", "map"):
        spec = load_world_spec(name)
        assert spec.conveyor is None and spec.meals == () and not spec.robot.overhead
        assert not any(p.carried for p in spec.places)
        assert not World(spec).belt_running


def test_belt_brings_the_plate_to_the_station_and_stops() -> None:
    world = World.from_name("kitchen")
    assert pos(world, "plate") == (-2.5, 0.0) and world.belt_running
    arrived = None
    while world.time < 6.0:
        world.step()
        if arrived is None and not world.belt_running:
            arrived = world.time
    assert arrived is not None and 4.9 <= arrived <= 5.1  # 2.5 m at 0.5 m/s
    assert pos(world, "plate") == pytest.approx((0.0, 0.0), abs=1e-6)
    assert not world.place_moving("plate")
    wait(world, 1.0)
    assert pos(world, "plate") == pytest.approx((0.0, 0.0), abs=1e-6)  # it stays stopped
    plate = world.place_now("plate")
    assert (plate.zone.x, plate.zone.y) == pytest.approx((0.0, 0.0), abs=1e-6)


def test_soda_to_the_plate_and_back_to_its_bin() -> None:
    world = World.from_name("kitchen")
    wait(world, 6.0)
    start = world.time
    ok(world, "goTo", "soda_bin")
    assert ("at", "robot", "soda_bin") in world.facts()
    ok(world, "graspObject", "soda", limit=3)
    assert ("holding", "robot", "soda") in world.facts()
    ok(world, "goTo", "plate")
    ok(world, "placeObject", "soda", "plate", limit=3)
    # from the start pose: ~2.3 s to the bin, 1 s grasp, ~4.6 s to the plate (turning round), 1 s place
    assert world.time - start < 11.0
    facts = world.facts()
    assert ("on", "soda", "plate") in facts and ("on", "soda", "soda_bin") not in facts
    assert ("handempty", "robot") in facts and ("at", "robot", "plate") in facts
    here = pos(world, "soda")
    wait(world, 1.0)
    assert math.dist(pos(world, "soda"), here) < 0.01  # pinned to the plate

    ok(world, "graspObject", "soda", limit=3)  # from the plate
    assert ("on", "soda", "plate") not in world.facts()
    ok(world, "goTo", "soda_bin")
    ok(world, "placeObject", "soda", "soda_bin", limit=3)
    facts = world.facts()
    assert ("on", "soda", "soda_bin") in facts and ("on", "soda", "plate") not in facts
    assert math.dist(pos(world, "soda"), (0.0, 2.0)) < 0.05


def test_go_to_the_moving_plate_waits_for_it_at_the_station() -> None:
    world = World.from_name("kitchen")
    ok(world, "goTo", "plate")  # started at once: the plate is 2.5 m away and moving
    assert not world.belt_running and world.time >= 5.0
    assert math.dist(pos(world, "robot"), (0.0, 0.0)) <= 0.1
    assert ("at", "robot", "plate") in world.facts()


def test_placing_on_the_plate_while_it_moves_fails_with_a_reason() -> None:
    world = World.from_name("kitchen")
    ok(world, "goTo", "soda_bin")
    ok(world, "graspObject", "soda", limit=3)
    assert world.belt_running
    assert run(world, "placeObject", "soda", "plate", limit=3) == "failed"
    assert world.failure == "the plate is still moving"
    assert world.held == "soda"


def test_the_gripper_passes_over_bins_and_food() -> None:
    world = World.from_name("kitchen")
    before = {name: pos(world, name) for name in FOODS}
    ok(world, "goTo", "peanut_butter_bin")
    ok(world, "goTo", "milk_bin")  # straight along the row of bins, over every food
    for name in FOODS:
        assert math.dist(pos(world, name), before[name]) < 1e-6, name
    assert ("at", "robot", "milk_bin") in world.facts()


def test_food_on_the_plate_rides_the_belt(tmp_path: Path) -> None:
    text = KITCHEN.replace('on = "milk_bin"', 'on = "plate"')
    world = World.from_name(write(tmp_path, text))
    assert pos(world, "milk") == (-2.5, 0.0) and ("on", "milk", "plate") in world.facts()
    wait(world, 6.0)
    assert pos(world, "milk") == pytest.approx((0.0, 0.0), abs=0.01)
    assert ("on", "milk", "plate") in world.facts()


def test_render_draws_belt_bins_plate_and_food() -> None:
    world = World.from_name("kitchen")
    first = ascii_map(world)
    for ch in "=#Ppsm^":
        assert ch in first
    assert "= belt" in first
    wait(world, 6.0)
    moved = ascii_map(world)
    rows = [r for r in moved.splitlines() if "=" in r and "P" in r]
    assert rows and rows[0] != next(r for r in first.splitlines() if "=" in r and "P" in r)


# -- the file additions ----------------------------------------------------------------


def test_meal_naming_an_unknown_object_reports_its_line(tmp_path: Path) -> None:
    text = KITCHEN.replace('foods = ["soda", "fries", "chicken"]', 'foods = ["soda", "pizza", "chicken"]')
    path = write(tmp_path, text)
    with pytest.raises(WorldError) as e:
        load_world_spec(path)
    assert e.value.line == line_of(text, 'foods = ["soda", "pizza"')
    assert "meal 'meal_three' names unknown object 'pizza'" in str(e.value)
    assert str(e.value).startswith(f"{path}:")
    # an array over several lines: the element's own line
    text = KITCHEN.replace('foods = ["soda", "fries", "chicken"]', 'foods = [\n  "soda",\n  "pizza",\n  "chicken",\n]')
    with pytest.raises(WorldError) as e:
        load_world_spec(write(tmp_path, text))
    assert e.value.line == line_of(text, '"pizza"')


@pytest.mark.parametrize("old, new, message", [
    ("number = 3", "number = 2", "number 2 is already meal 'meal_two'"),
    ("number = 3", "number = 3.5", "'number' must be a whole number"),
    ("number = 3", "number = true", "'number' must be a whole number"),
    ('foods = ["soda", "fries", "chicken"]', "foods = []", "must name at least one object"),
    ('foods = ["soda", "fries", "chicken"]', 'foods = ["soda", "soda"]', "names 'soda' twice"),
    ('name = "meal_three"', 'name = "milk"', "duplicate name 'milk'"),
    ('name = "meal_three"', 'drink = "tea"\nname = "meal_three"', "unknown key 'drink'"),
])
def test_bad_meals_report_their_line(tmp_path: Path, old: str, new: str, message: str) -> None:
    assert KITCHEN.count(old) == 1
    text = KITCHEN.replace(old, new)
    with pytest.raises(WorldError) as e:
        load_world_spec(write(tmp_path, text))
    # the last meal is the bad one, so its line is the last one reading like that
    first = new.split("\n")[0]
    assert e.value.line == max(i + 1 for i, ln in enumerate(text.splitlines()) if ln.strip() == first)
    assert message in str(e.value)


@pytest.mark.parametrize("old, new, bad_line, message", [
    ("speed = 0.5", "speed = 0.5\nlength = 6", "length = 6", "[conveyor]: unknown key 'length'"),
    ("station = 0.0", "station = 4.0", "station = 4.0", "'station' must lie on the belt"),
    ("speed = 0.5", "speed = 0", "speed = 0", "'speed' must be positive"),
    ("carried = true", "carried = true\nsolid = true", "solid = true", "a carried place cannot be solid"),
    ("x = -2.5\ny = 0.0\nwidth = 0.8", "x = -2.0\ny = 0.0\nwidth = 0.8", "x = -2.0", "starts on the belt at x = -2.5"),
    ("carried = true", 'carried = "yes"', 'carried = "yes"', "'carried' must be true or false"),
    ("overhead = true", "overhead = 1", "overhead = 1", "'overhead' must be true or false"),
])
def test_bad_conveyor_and_carried_place_report_their_line(
    tmp_path: Path, old: str, new: str, bad_line: str, message: str,
) -> None:
    assert old in KITCHEN
    text = KITCHEN.replace(old, new, 1)
    with pytest.raises(WorldError) as e:
        load_world_spec(write(tmp_path, text))
    assert e.value.line == line_of(text, bad_line) and message in str(e.value)


def test_carried_place_needs_a_conveyor_and_only_one_rides_it(tmp_path: Path) -> None:
    text = OFFICE.replace('kind = "desk"', 'kind = "desk"\ncarried = true\nsolid = false', 1)
    with pytest.raises(WorldError) as e:
        load_world_spec(write(tmp_path, text))
    assert e.value.line == line_of(text, "carried = true") and "'carried' needs a [conveyor] table" in str(e.value)
    text = KITCHEN.replace('kind = "bin"\nsolid = false', 'kind = "bin"\ncarried = true', 1)
    with pytest.raises(WorldError, match="the conveyor already carries 'plate'"):
        load_world_spec(write(tmp_path, text))
