"""Tool uses: turnWith, hitWith, tightenWith, loosenWith work on a workpiece with the tool in hand."""

from __future__ import annotations

import math

from ..catalog import TOOL_USES as CATALOG_TOOL_USES
from ..rooms import Rooms
from .arm import ArmMove
from .base import gone, object_arg, the


class UseTool(ArmMove):
    """turnWith(workpiece, tool) and its kin: work on a thing within reach with the tool in hand. The job
    is done bit by bit over DURATION, and the workpiece records how much of it (Rooms.work): a tool that
    slips stops the job where it got to."""

    arity = 2
    DURATION = 1.5
    CARRY = 1.0
    REACH = 1.5  # the tool lengthens the arm
    PAST = ""  # the fact it leaves: ("turned", "bolt", "socket")

    def __init__(self, world: Rooms, args: tuple[str, ...]) -> None:
        super().__init__(world, args)
        for name in args:
            object_arg(world, self.name, name)

    def check(self, world: Rooms) -> str | None:
        workpiece, tool = self.args
        missing = gone(world, workpiece) or gone(world, tool)
        if missing is not None:
            return missing
        if world.gripper.holding != tool:
            return f"not holding {the(tool)}"
        if self.started is not None:
            gap = math.dist(self.aim(world), world.body.position)
            if gap > self.REACH:
                return f"{the(workpiece)} is out of reach ({gap:.2f} m away)"
        return None

    def aim(self, world: Rooms) -> tuple[float, float]:
        p = world.objects.bodies[self.args[0]].position
        return (p.x, p.y)

    def move(self, world: Rooms, fraction: float) -> None:
        job = (self.PAST, *self.args)
        world.work[job] = max(world.work.get(job, 0.0), fraction)  # ("turned", "bolt", "socket"): which tool matters


def tool_use(name: str, past: str) -> type[UseTool]:
    return type(name[0].upper() + name[1:], (UseTool,), {"name": name, "PAST": past, "__doc__": UseTool.__doc__})


TOOL_USES = {use.action: use.past for use in CATALOG_TOOL_USES}  # action -> the fact its past tense names


TOOL_PRIMITIVES = tuple(tool_use(name, past) for name, past in TOOL_USES.items())
