"""What the robot carries while a task runs that is not the task's to put down: a thing that slips from the hand on
the way is told at once, though no step relies on it ("go to the Beta desk" while holding the red block). Without
this, the task ended "done" and the person never heard the block was on the floor."""
from __future__ import annotations

from planner.monitor import Mismatch
from planner.strips import Fact, GroundAction

# Steps that, failed where the world is as planned, may be tried again where they stand: their effect does not
# depend on where they start (a relative move tried again would go further). A grasp whose grip would not close.
AGAIN_AS_IS = ("graspObject",)


def carried(observed: frozenset[Fact]) -> frozenset[Fact]:
    """The robot's (holding robot X) facts."""
    return frozenset(f for f in observed if f[:2] == ("holding", "robot"))


def dropped(held: frozenset[Fact], plan: list[GroundAction], index: int, observed: frozenset[Fact]) -> frozenset[Fact]:
    """What was held when the task began and is not now, though no step so far, nor the running one, lets go of it."""
    released = frozenset().union(*(s.delete for s in plan[: index + 1])) if plan else frozenset()
    return frozenset(f for f in held if f not in observed and f not in released)


def again_as_is(step: GroundAction | None, mismatch: Mismatch) -> bool:
    """Whether a failed step of given steps (a script's) is tried again as it is."""
    return step is not None and step.name in AGAIN_AS_IS and not mismatch
