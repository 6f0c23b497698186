"""The simulated world: composes its rooms (scene, body, conveyor, objects, gripper, observation, camera,
execution) and steps them; the one object the other layers hold."""

from __future__ import annotations

import os

import pymunk

from .body import RobotBody
from .camera import Camera, Picture
from .clock import Clock
from .conveyor import Conveyor
from .execution import Execution
from .faults import Fault, inject, parse_fault
from .gripper import Arm, Gripper
from .objects import LooseObjects
from .observation import Observation, Work
from .physics import DT, ROBOT_RADIUS
from .rooms import Rooms
from .scene import Scene
from .world_file import PlaceSpec, WorldSpec, load_world_spec

__all__ = ["DT", "Picture", "ROBOT_RADIUS", "World"]


class World:
    """A world built from a WorldSpec; step() it headless or from a render loop."""

    def __init__(self, spec: WorldSpec) -> None:
        self.spec = spec
        self.clock = Clock()
        # the order bodies and shapes enter the space is part of the physics: desks, walls, the robot,
        # the belt's carried places, the objects (each settled as it is added), then the map's edge
        self.scene = Scene(spec)
        self.body = RobotBody(self.scene, spec.robot)
        self.conveyor = Conveyor(self.scene.space, spec)
        self.objects = LooseObjects(self.scene.space, spec, self.conveyor)
        self.arm = Arm()
        self.gripper = Gripper(self.scene.space, self.body.body, self.objects, spec.robot.overhead)
        self.objects.build()
        self.scene.build_bounds()
        self.work: Work = {}
        self.observation = Observation(spec, self.body, self.arm, self.gripper, self.objects, self.conveyor,
                                       self.work)
        self.camera = Camera(self.scene, self.body, self.conveyor, self.objects, self.clock)
        self.rooms = Rooms(spec, self.clock, self.scene, self.body, self.conveyor, self.objects, self.arm,
                           self.gripper, self.work, self.observation, self.camera)
        self.execution = Execution(self.rooms)

    @classmethod
    def from_name(cls, name_or_path: str | os.PathLike[str]) -> World:
        return cls(load_world_spec(name_or_path))

    def step(self) -> None:
        """Advance DT: update the running primitive and the belt, then the physics."""
        if self.gripper.returning:  # the arm puts back what it carried before anything else moves
            self.body.brake()
            self.gripper.update()
        else:
            self.execution.update()
        if self.conveyor.carried:
            self.conveyor.run()
        self.scene.space.step(DT)
        self.clock.time += DT

    # -- carrying out primitives (Execution) -------------------------------------------

    def primitives(self) -> list[str]:
        return self.execution.names()

    def check(self, action: str, args: tuple[str, ...] = ()) -> None:
        """Raise ValueError, saying why, if `action(*args)` is not a primitive this world can start; change nothing."""
        self.execution.make(action, tuple(args))

    def start(self, action: str, args: tuple[str, ...] = ()) -> None:
        """Begin primitive `action(*args)`, first terminating any running one."""
        self.execution.start(action, tuple(args))

    def halt(self) -> None:
        """Terminate the running primitive (its status: "halted") and brake."""
        self.execution.halt()

    @property
    def status(self) -> str:
        return self.execution.status

    @property
    def current(self) -> tuple[str, tuple[str, ...]] | None:
        prim = self.execution.running
        return None if prim is None else (prim.name, prim.args)

    @property
    def failure(self) -> str | None:
        """Why the most recent primitive failed, if it did."""
        return self.execution.last_failure if self.execution.status == "failed" else None

    def inject(self, fault: str | Fault) -> str:
        """Inject a fault (sim2d.faults: slip, move, push, block, remove); returns what was done.
        Raises FaultError when it cannot be done; the world is then unchanged."""
        return inject(self.rooms, fault if isinstance(fault, Fault) else parse_fault(fault))

    # -- reading the world (Observation, Camera, RobotBody, Conveyor) -------------------

    @property
    def time(self) -> float:
        return self.clock.time

    def facts(self) -> frozenset[tuple[str, ...]]:
        """Facts read off the physics now (Observation.facts defines each predicate)."""
        return self.observation.facts()

    def body_positions(self) -> dict[str, tuple[float, float, float]]:
        return self.observation.body_positions()

    def where(self, name: str) -> tuple[float, float] | None:
        return self.objects.where(name)

    @property
    def pictures(self) -> list[Picture]:
        return self.camera.pictures

    @property
    def held(self) -> str | None:
        """The object in the hand, read off the grip joint and where the object is (Gripper.holding)."""
        return self.gripper.holding

    @property
    def arm_up(self) -> bool:
        return self.arm.up

    @property
    def robot_pose(self) -> tuple[float, float, float]:
        return self.body.pose

    def heading_degrees(self) -> float:
        return self.body.heading_degrees()

    def facing(self) -> str | None:
        return self.body.facing()

    def grid_position(self) -> tuple[int, int] | None:
        """The robot's position in map units, rounded, when the world has a grid."""
        if self.spec.grid is None:
            return None
        x, y = self.body.position
        return (round(x / self.spec.grid), round(y / self.spec.grid))

    @property
    def places(self) -> dict[str, PlaceSpec]:
        return self.conveyor.places

    def place_now(self, name: str) -> PlaceSpec:
        return self.conveyor.place_now(name)

    def served_plates(self) -> list[tuple[float, float, list[tuple[str, float, float, float]]]]:
        """Each plate the belt has carried on and still holds, oldest first: where it is and what rides it."""
        return [(b.position.x, b.position.y, self.objects.riding(b)) for b in self.conveyor.served]

    def place_moving(self, name: str) -> bool:
        return self.conveyor.moving(name)

    @property
    def belt_running(self) -> bool:
        return self.conveyor.running

    def within_bounds(self, x: float, y: float, margin: float = ROBOT_RADIUS) -> bool:
        return self.scene.within_bounds(x, y, margin)

    def path_clear(self, a: tuple[float, float], b: tuple[float, float], radius: float) -> bool:
        return self.scene.path_clear(a, b, radius)

    # -- the pymunk bodies, for callers that move them by hand (tests, the REPL's restart, the bench) --

    @property
    def space(self) -> pymunk.Space:
        return self.scene.space

    @property
    def robot_body(self) -> pymunk.Body:
        return self.body.body

    @property
    def control_body(self) -> pymunk.Body:
        return self.body.control

    @property
    def object_bodies(self) -> dict[str, pymunk.Body]:
        return self.objects.bodies

    def drive(self, speed: float, turn: float) -> None:
        self.body.drive(speed, turn)
