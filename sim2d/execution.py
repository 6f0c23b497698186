"""Carrying out one primitive at a time: start, halt, its status, and its update at the controller's rate."""

from __future__ import annotations

from .physics import DT
from .primitives import PRIMITIVES, Primitive
from .rooms import Rooms

CONTROL_EVERY = 3  # physics steps per controller update: primitives command at 20 Hz, the physics runs at 60


class Execution:
    """The running primitive (py_trees-style: initialise, update until it is done, terminate) and its status."""

    def __init__(self, rooms: Rooms) -> None:
        self.rooms = rooms
        self.status = "idle"
        self.running: Primitive | None = None
        self.last_failure: str | None = None

    @staticmethod
    def names() -> list[str]:
        return sorted(PRIMITIVES)

    def make(self, action: str, args: tuple[str, ...]) -> Primitive:
        """The primitive `action(*args)`, not started; ValueError, saying why, when it is not one this world can start."""
        cls = PRIMITIVES.get(action)
        if cls is None:
            raise ValueError(f"unknown primitive {action!r} (known: {', '.join(self.names())})")
        return cls(self.rooms, tuple(args))  # the constructor validates and touches nothing

    def start(self, action: str, args: tuple[str, ...]) -> None:
        """Begin primitive `action(*args)`, first terminating any running one."""
        prim = self.make(action, args)  # validates args before we disturb the running one
        if self.running is not None:
            self.running.terminate(self.rooms, "halted")
        self.running = prim
        self.status = "running"
        self.last_failure = None
        self.rooms.clock.wake = 0.0
        prim.initialise(self.rooms)

    def halt(self) -> None:
        """Terminate the running primitive (its status: "halted") and brake."""
        if self.running is not None:
            self.running.terminate(self.rooms, "halted")
            self.running = None
        self.rooms.body.brake()
        self.status = "idle"

    def update(self) -> None:
        """Update the running primitive when it is due (Clock.wake); finish it when it is done."""
        prim, clock = self.running, self.rooms.clock
        if prim is None or clock.time + 1e-9 < clock.wake:
            return
        result = prim.update(self.rooms)
        if result != "running":
            prim.terminate(self.rooms, result)
            self.running = None
            self.status = result
            self.last_failure = prim.failure
        elif clock.wake <= clock.time + 1e-9:
            clock.wake = clock.time + (CONTROL_EVERY - 1) * DT  # the controller's own period
