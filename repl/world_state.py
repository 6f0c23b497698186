"""The world as the session reads it (its facts, the robot's pose, where things are, the scene the policy
reads), and the start a seed moves the robot to."""
from __future__ import annotations

import math
import random
from types import MappingProxyType
from typing import Callable

from planner.dialogue import Scene, Spot
from planner.goal_manager import Task
from planner.strips import Fact
from planner.tasking import Situation
from repl.knowledge import Knowledge
from repl.world_language import locations, relations
from sim2d import World

START_JITTER = (0.05, 2.0)  # metres and degrees: how far a seed may move the robot's start


def perturb_start(world: World, seed: int) -> None:
    """A seed other than 0 starts the robot a little off its pose in the world file (up to START_JITTER),
    drawn from the seed: the physics is deterministic, so this is what a seed varies. A transcript
    replayed under several seeds shows it does not hang on the exact start."""
    rnd = random.Random(seed)
    metres, degrees = START_JITTER
    body, control = world.robot_body, world.control_body
    offset = (rnd.uniform(-metres, metres), rnd.uniform(-metres, metres))
    turn = math.radians(rnd.uniform(-degrees, degrees))
    body.position = control.position = body.position + offset
    body.angle = control.angle = body.angle + turn


def facts_of(world: World) -> frozenset[Fact]:
    """The world's facts, plus the robot's grid cell on a map world."""
    facts = world.facts()
    cell = world.grid_position()
    if cell is not None:
        facts = facts | {("cell", "robot", str(cell[0]), str(cell[1]))}
    return facts


def pose_of(world: World) -> tuple[float, float, float]:
    """x, y and the heading in radians, unwrapped (a full turn is 2 pi, not 0)."""
    body = world.robot_body
    return (body.position.x, body.position.y, body.angle)


def whereabouts(world: World, symbol: str, name_of: Callable[[str], str]) -> str | None:
    """Where an object is now, in words ("on the Beta desk", "in my hand", "on the floor at x 1.2, y 3.4");
    None when it is not in the world."""
    at = world.where(symbol)
    if at is None:
        return None
    facts = world.facts()
    if ("holding", "robot", symbol) in facts:
        return "in my hand"
    on = sorted(f[2] for f in facts if f[0] == "on" and f[1] == symbol)
    if on:
        return "on " + name_of(on[0])
    return f"on the floor at x {at[0]:.1f}, y {at[1]:.1f}"


def situation_of(world: World, known: Knowledge) -> Situation:
    """What planning reads, taken once per utterance."""
    plate = next((p.name for p in world.spec.places if p.kind == "plate"), None)
    meals = {e.symbol: tuple(e.parts) for e in known.entities if e.parts}
    return Situation(facts_of(world), pose_of(world), frozenset(world.primitives()), world.spec.grid,
                     MappingProxyType(dict(known.scripts)), MappingProxyType(meals), plate,
                     MappingProxyType({o.name: o.on for o in world.spec.objects if o.on}),
                     relations(world.spec))


def scene_of(world: World, known: Knowledge, pending: tuple[Task, ...], paused: bool) -> Scene:
    """What the conversation policy reads of the world and the tasks, taken once per utterance; the world
    itself only answers the policy's checks of steps planned."""
    at = situation_of(world, known)
    spots = tuple(Spot(p.name, p.x, p.y, getattr(p, "solid", True), getattr(p, "area", None)) for p in world.spec.places)
    foods = {e.kind: e.symbol for e in known.entities if e.sem_type == "food"}
    return Scene(at, MappingProxyType(dict(known.labels)), MappingProxyType(locations(at.facts)), spots,
                 world.robot_pose[:2], world, pending, paused, MappingProxyType(foods), frozenset(known.store.scripts),
                 world.time)
