"""The pieces of a world that primitives and faults work with, passed to them instead of the whole World."""

from __future__ import annotations

from dataclasses import dataclass

from .body import RobotBody
from .camera import Camera
from .clock import Clock
from .conveyor import Conveyor
from .gripper import Arm, Gripper
from .objects import LooseObjects
from .observation import Observation, Work
from .scene import Scene
from .world_file import PlaceSpec, WorldSpec


@dataclass(frozen=True)
class Rooms:
    """References to the world's rooms (each mutable; the set of them is fixed when the world is built)."""

    spec: WorldSpec
    clock: Clock
    scene: Scene
    body: RobotBody
    conveyor: Conveyor
    objects: LooseObjects
    arm: Arm
    gripper: Gripper
    work: Work
    observation: Observation
    camera: Camera

    @property
    def places(self) -> dict[str, PlaceSpec]:
        return self.conveyor.places
