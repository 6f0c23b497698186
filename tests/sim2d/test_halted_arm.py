"""A grasp or a place halted at any instant leaves one state: the object is held (and goes with the robot) or
it is put down (the grip opens and it stays where the facts say it lies), never gripped yet said to lie."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Callable

import pytest
from world_text import ok

from sim2d import DT, World


@dataclass(frozen=True)
class Setup:
    world: str
    obj: str
    reach: Callable[[World], None]  # brings the robot to where the arm move starts
    action: tuple[str, ...]
    away: str  # where the robot drives after the halt


def _kitchen_to_bin(world: World) -> None:
    for _ in range(round(6.0 / DT)):  # the plate rides the belt to the station first
        world.step()
    ok(world, "goTo", "soda_bin")


def _kitchen_to_plate(world: World) -> None:
    _kitchen_to_bin(world)
    ok(world, "graspObject", "soda")
    ok(world, "goTo", "plate")


def _office_to_alpha(world: World) -> None:
    ok(world, "goTo", "alpha_desk")


def _office_to_beta(world: World) -> None:
    _office_to_alpha(world)
    ok(world, "graspObject", "red_block")
    ok(world, "goTo", "beta_desk")


SETUPS = {
    "kitchen grasp": Setup("kitchen", "soda", _kitchen_to_bin, ("graspObject", "soda"), "fries_bin"),
    "kitchen place": Setup("kitchen", "soda", _kitchen_to_plate, ("placeObject", "soda", "plate"), "fries_bin"),
    "office grasp": Setup("office", "red_block", _office_to_alpha, ("graspObject", "red_block"), "beta_desk"),
    "office place": Setup("office", "red_block", _office_to_beta, ("placeObject", "red_block", "beta_desk"),
                          "alpha_desk"),
}
ARM_STEPS = round(1.0 / DT) + 2  # the arm's move and settling, and a step or two past its end


def about(world: World, obj: str) -> frozenset[tuple[str, ...]]:
    """What the facts say of the object: held, or what it lies on."""
    return frozenset(f for f in world.facts() if obj in f and f[0] in ("holding", "on", "on-floor"))


def _halt_after(setup: Setup, steps: int) -> None:
    world = World.from_name(setup.world)
    setup.reach(world)
    world.start(setup.action[0], setup.action[1:])
    for _ in range(steps):
        world.step()
    if world.status == "running":
        world.halt()
    said = about(world, setup.obj)
    assert len(said) == 1, said  # one place for it: in the hand, or on one thing
    held = ("holding", "robot", setup.obj) in said
    world.start("goTo", (setup.away,))
    let_go_at: tuple[float, float] | None = None  # where it was when the grip opened
    while world.status == "running":
        world.step()
        assert about(world, setup.obj) == said, f"{steps} steps in: {said} became {about(world, setup.obj)}"
        if let_go_at is None and world.gripper.bound is None:
            let_go_at = world.where(setup.obj)
    assert world.status == "succeeded", world.failure
    lies = world.where(setup.obj)
    assert lies is not None
    if held:  # it came along
        assert world.gripper.bound == setup.obj and math.dist(lies, world.robot_pose[:2]) < 0.6
    else:  # the grip opened as the robot set off, and the object stayed behind
        assert world.gripper.bound is None and let_go_at is not None and math.dist(lies, let_go_at) < 0.02

@pytest.mark.parametrize("name", SETUPS)
def test_an_arm_halted_at_any_step_leaves_the_object_held_or_put_down(name: str) -> None:
    for steps in range(ARM_STEPS):
        _halt_after(SETUPS[name], steps)
