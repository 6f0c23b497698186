"""The belt, run by the robot: send the plate at the arm on and wait for the empty one it brings."""

from __future__ import annotations

from ..rooms import Rooms
from .base import Primitive, Status


class NextPlate(Primitive):
    """nextPlate(): the conveyor carries the plate at the arm on, with what is on it (served: no longer the
    world's objects; each bin brings out another of its food while its supply lasts), and brings an empty
    plate from the belt's start; done when that plate stands at the station. It cannot be undone."""

    name = "nextPlate"
    arity = 0

    def __init__(self, world: Rooms, args: tuple[str, ...]) -> None:
        super().__init__(world, args)
        if not world.conveyor.carried:
            raise ValueError("nextPlate: there is no plate on a belt here")
        self.sent = False

    def initialise(self, world: Rooms) -> None:
        world.body.brake()
        plate = next(iter(world.conveyor.carried.values()))
        gone = world.conveyor.next_plate()
        world.conveyor.log.append(tuple(sorted(world.objects.serve(plate, gone))))
        self.sent = True

    def update(self, world: Rooms) -> Status:
        world.body.brake()
        name = next(iter(world.conveyor.carried))
        return "running" if world.conveyor.moving(name) else "succeeded"
