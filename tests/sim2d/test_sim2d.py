"""Behaviour of the sim2d world: loading, driving to desks, halting, collisions, bad files."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from world_text import line_of, write

from sim2d import DT, World, WorldError, list_worlds, load_world_spec
from sim2d.render import ascii_map, describe

OFFICE = (Path(__file__).resolve().parents[2] / "sim2d" / "worlds" / "office.toml").read_text()


def run(world: World, limit: float = 30.0) -> None:
    """Step headless until the primitive finishes or `limit` simulated seconds pass."""
    end = world.time + limit
    while world.status == "running" and world.time < end:
        world.step()


def at(world: World) -> set[str]:
    return {f[2] for f in world.facts() if f[:2] == ("at", "robot")}


def test_office_world_loads() -> None:
    assert "office" in list_worlds()
    spec = load_world_spec("office")
    assert {p.name for p in spec.places} == {"alpha_desk", "beta_desk"}
    assert {o.name: o.on for o in spec.objects} == {"red_block": "alpha_desk", "blue_block": "beta_desk"}
    assert spec.place("beta_desk").label == "Beta desk"
    world = World(spec)
    assert world.robot_pose == pytest.approx((0.0, 0.0, 90.0))
    assert world.status == "idle" and world.current is None
    assert "goTo" in world.primitives()


def test_robot_starts_at_no_desk_and_blocks_are_on_desks() -> None:
    world = World.from_name("office")
    assert at(world) == set()
    assert ("on", "red_block", "alpha_desk") in world.facts()
    assert ("on", "blue_block", "beta_desk") in world.facts()


def test_go_to_beta_desk_arrives_in_reasonable_time() -> None:
    world = World.from_name("office")
    world.start("goTo", ("beta_desk",))
    assert world.status == "running" and world.current == ("goTo", ("beta_desk",))
    run(world, 15.0)
    assert world.status == "succeeded"
    assert 4.0 <= world.time <= 8.0  # ~4.2 m at <= 1 m/s, plus turning and braking
    assert ("at", "robot", "beta_desk") in world.facts()
    assert at(world) == {"beta_desk"}
    x, y, _ = world.robot_pose
    assert math.hypot(x - 3.0, y - 3.2) <= 0.1
    # it stays there once stopped
    for _ in range(120):
        world.step()
    assert at(world) == {"beta_desk"}


def test_halt_mid_drive_then_go_to_alpha_desk() -> None:
    world = World.from_name("office")
    world.start("goTo", ("beta_desk",))
    for _ in range(int(2.5 / DT)):
        world.step()
    before = world.robot_pose
    world.halt()
    assert world.status == "idle" and world.current is None
    world.step()
    after = world.robot_pose
    # braking is physical: one step moves it at most a step's worth of travel, no teleport
    assert math.hypot(after[0] - before[0], after[1] - before[1]) < 1.1 * DT
    for _ in range(60):
        world.step()
    assert world.robot_body.velocity.length < 0.05  # it did stop
    assert at(world) == set() and world.robot_pose[0] > 0.5  # partway to Beta
    world.start("goTo", ("alpha_desk",))
    run(world, 20.0)
    assert world.status == "succeeded"
    assert at(world) == {"alpha_desk"}


def test_starting_a_new_primitive_preempts_the_old_one() -> None:
    world = World.from_name("office")
    world.start("goTo", ("beta_desk",))
    for _ in range(60):
        world.step()
    world.start("goTo", ("alpha_desk",))
    assert world.current == ("goTo", ("alpha_desk",))
    run(world, 20.0)
    assert at(world) == {"alpha_desk"}


def test_blocks_stay_on_their_desks_while_robot_drives() -> None:
    world = World.from_name("office")
    for place in ("beta_desk", "alpha_desk"):
        world.start("goTo", (place,))
        run(world)
        assert world.status == "succeeded"
    facts = world.facts()
    assert ("on", "red_block", "alpha_desk") in facts
    assert ("on", "blue_block", "beta_desk") in facts


def test_unknown_primitive_or_argument_raises() -> None:
    world = World.from_name("office")
    with pytest.raises(ValueError, match="unknown primitive 'fly'"):
        world.start("fly", ())
    with pytest.raises(ValueError, match="unknown place 'gamma_desk'"):
        world.start("goTo", ("gamma_desk",))
    with pytest.raises(ValueError, match="takes 1 argument"):
        world.start("goTo", ())
    assert world.status == "idle"


def test_same_calls_give_same_results() -> None:
    poses = []
    for _ in range(2):
        world = World.from_name("office")
        world.start("goTo", ("alpha_desk",))
        run(world)
        poses.append((world.time, world.body_positions()))
    assert poses[0] == poses[1]


BLOCKED = """
name = "blocked"
[robot]
x = 0.0
y = 0.0
heading = 90
[[place]]
name = "wall"
label = "Wall desk"
kind = "desk"
x = 0.0
y = 2.0
width = 3.0
depth = 0.6
zone = { x = 5.0, y = 5.0, radius = 0.5 }
[[place]]
name = "far_desk"
label = "Far desk"
kind = "desk"
x = 0.0
y = 6.0
width = 1.0
depth = 0.6
zone = { x = 0.0, y = 5.0, radius = 0.5 }
"""


def test_robot_cannot_drive_through_a_desk(tmp_path: Path) -> None:
    path = tmp_path / "blocked.toml"
    path.write_text(BLOCKED)
    world = World.from_name(path)
    world.start("goTo", ("far_desk",))  # straight ahead, through the wall desk
    highest = 0.0
    while world.status == "running" and world.time < 60:
        world.step()
        highest = max(highest, world.robot_pose[1])
    # wall front edge is at y = 1.7, so the robot's centre can get no closer than 1.7 - 0.25
    assert highest < 1.7 - 0.25 + 0.02
    assert world.status == "failed"
    assert world.failure == "the Wall desk is in the way (3.55 m from the far desk)"  # what stopped it, and where


def test_render_describes_and_draws() -> None:
    world = World.from_name("office")
    assert describe(world) == "robot (0.0, 0.0) bearing 0° north, at no place"
    world.start("goTo", ("beta_desk",))
    run(world)
    assert describe(world).startswith("robot (3.0, 3.2)")
    assert "at beta_desk" in describe(world)
    drawing = ascii_map(world, width=40, height=12)
    rows = drawing.splitlines()
    assert len(rows) == 12 + 3 and all(len(r) == 42 for r in rows[:-1])
    for ch in "#.rbAB":
        assert ch in drawing


# -- malformed world files -----------------------------------------------------------


def test_syntax_error_reports_file_and_line(tmp_path: Path) -> None:
    text = OFFICE.replace('kind = "desk"', 'kind = desk', 1)
    path = write(tmp_path, text)
    with pytest.raises(WorldError) as e:
        load_world_spec(path)
    assert str(e.value).startswith(f"{path}:{line_of(text, 'kind = desk')}:")
    assert e.value.line == line_of(text, "kind = desk")


def test_missing_key_reports_its_table_header_line(tmp_path: Path) -> None:
    # drop the second place's depth: the error points at the second [[place]] header
    text = OFFICE.replace("depth = 0.6\nzone = { x = 3.0", "zone = { x = 3.0")
    path = write(tmp_path, text)
    with pytest.raises(WorldError) as e:
        load_world_spec(path)
    assert str(e.value).startswith(f"{path}:{line_of(text, '[[place]]', 1)}:")
    assert "missing key 'depth'" in str(e.value)


def test_wrongly_typed_key_reports_its_line(tmp_path: Path) -> None:
    text = OFFICE.replace("size = 0.1", 'size = "small"', 1)
    path = write(tmp_path, text)
    with pytest.raises(WorldError) as e:
        load_world_spec(path)
    assert e.value.line == line_of(text, 'size = "small"')
    assert "'size' must be a number" in str(e.value)


def test_unknown_on_place_reports_line(tmp_path: Path) -> None:
    text = OFFICE.replace('on = "beta_desk"', 'on = "gamma_desk"')
    path = write(tmp_path, text)
    with pytest.raises(WorldError) as e:
        load_world_spec(path)
    assert str(e.value).startswith(f"{path}:{line_of(text, 'on = ', 1)}:")  # the second object's `on`
    assert "gamma_desk" in str(e.value)


def test_duplicate_name_reports_line(tmp_path: Path) -> None:
    text = OFFICE.replace('name = "blue_block"', 'name = "beta_desk"')
    path = write(tmp_path, text)
    with pytest.raises(WorldError) as e:
        load_world_spec(path)
    assert e.value.line == line_of(text, 'name = "beta_desk"', 1)
    assert "duplicate name 'beta_desk'" in str(e.value)


def test_missing_file_and_unknown_world(tmp_path: Path) -> None:
    missing = tmp_path / "nowhere.toml"
    with pytest.raises(WorldError) as e:
        load_world_spec(missing)
    assert str(e.value) == f"{missing}: no such file"
    with pytest.raises(WorldError) as e:
        World.from_name("atlantis")
    assert str(e.value) == "no world named 'atlantis' (known: blocks, building, kitchen, map, office, tools)"
