"""The arm: raise and lower it, grasp an object where it lies and place it on a place."""

from __future__ import annotations

import math

import pymunk

from ..physics import DT
from ..rooms import Rooms
from .base import Primitive, Status, gone, object_arg, the
from .steering import Approach


class RaiseArm(Primitive):
    """raiseArm(): lift the arm (about a second); the arm's height is moved, so a halt leaves it part way."""

    name = "raiseArm"
    UP = True
    RATE = 1.0  # the arm's full travel per second

    def initialise(self, world: Rooms) -> None:
        self.last = world.clock.time  # the arm moves by the time since it was last commanded

    def update(self, world: Rooms) -> Status:
        world.body.brake()
        goal = 1.0 if self.UP else 0.0
        if abs(world.arm.height - goal) <= 1e-9:
            world.arm.height = goal
            return "succeeded"
        step, self.last = self.RATE * (world.clock.time - self.last + DT), world.clock.time + DT
        world.arm.height = min(goal, world.arm.height + step) if self.UP else max(goal, world.arm.height - step)
        return "running"


class LowerArm(RaiseArm):
    """lowerArm(): lower the arm (about a second)."""

    name = "lowerArm"
    UP = False


class ArmMove(Primitive):
    """Approach until the thing is in reach, then move the arm for DURATION, then settle; subclasses say
    what the arm does and what must hold throughout."""

    DURATION = 1.0
    CARRY = 0.8  # of DURATION the arm moves; the rest it waits for the object to sit where it put it
    REACH = 1.0  # m, from the robot's centre
    CREEP = 1.0  # m: it approaches a target at most this much further than REACH; further is for goTo

    def __init__(self, world: Rooms, args: tuple[str, ...]) -> None:
        super().__init__(world, args)
        self.approach = Approach(self.REACH - 0.1)
        self.started: float | None = None  # when the arm began to move

    def check(self, world: Rooms) -> str | None:
        """Why it cannot be done now, or None; asked every step."""
        return None

    @property
    def target_name(self) -> str:
        """What the arm reaches for, as a failure names it."""
        return self.args[0]

    def aim(self, world: Rooms) -> tuple[float, float]:
        raise NotImplementedError

    def begin(self, world: Rooms) -> None:
        """The arm starts (the target is in reach)."""

    def move(self, world: Rooms, fraction: float) -> None:
        """The arm is `fraction` of the way (0..1)."""

    def end(self, world: Rooms) -> str | None:
        """The arm has finished: why it did not work, or None."""
        return None

    def update(self, world: Rooms) -> Status:
        self.failure = self.check(world)
        if self.failure is not None:
            return "failed"
        if self.started is None:
            target = self.aim(world)
            if self.approach.deadline is None and math.dist(target, world.body.position) > self.REACH + self.CREEP:
                gap = math.dist(target, world.body.position)
                self.failure = f"{the(self.target_name)} is out of reach ({gap:.2f} m away)"
                return "failed"
            where = self.approach(world, target)
            if where == "running":
                return "running"
            gap = math.dist(target, world.body.position)
            if where == "blocked" and gap > self.REACH:
                self.failure = f"{the(self.target_name)} is out of reach ({gap:.2f} m away)"
                return "failed"
            self.started = world.clock.time
            self.begin(world)
        world.body.brake()
        t = (world.clock.time - self.started) / self.DURATION
        if t + 1e-9 < 1.0:
            self.move(world, min(1.0, t / self.CARRY))
            return "running"
        self.move(world, 1.0)
        self.failure = self.end(world)
        return "failed" if self.failure is not None else "succeeded"


class GraspObject(ArmMove):
    """graspObject(obj): approach until the object is in reach, close the grip on it where it lies and carry
    it to the hand; from then on it moves with the robot. It is held only once it is at the hand."""

    name = "graspObject"
    arity = 1

    def __init__(self, world: Rooms, args: tuple[str, ...]) -> None:
        super().__init__(world, args)
        object_arg(world, self.name, args[0])
        self.start_local = (0.0, 0.0)

    def check(self, world: Rooms) -> str | None:
        obj = self.args[0]
        missing = gone(world, obj)
        if missing is not None:
            return missing
        bound = world.gripper.bound
        if self.started is None and bound is not None:
            return f"already holding {the(bound)}"
        if self.started is not None and world.gripper.broken:
            return f"my grip would not close on {the(obj)}"
        if self.started is not None and bound != obj:
            return f"{the(obj)} slipped out of my hand"
        return None

    def aim(self, world: Rooms) -> tuple[float, float]:
        p = world.objects.bodies[self.args[0]].position
        return (p.x, p.y)

    def begin(self, world: Rooms) -> None:
        if world.gripper.broken:  # a broken grip closes on nothing: the thing stays where it lies
            return
        world.gripper.take(self.args[0])
        self.start_local = tuple(world.gripper.anchor)  # type: ignore[assignment]

    def move(self, world: Rooms, fraction: float) -> None:
        if world.gripper.bound != self.args[0]:
            return
        a, b = self.start_local, world.gripper.hand_local(self.args[0])
        world.gripper.carry(pymunk.Vec2d(a[0] + (b[0] - a[0]) * fraction, a[1] + (b[1] - a[1]) * fraction))

    def end(self, world: Rooms) -> str | None:
        if world.gripper.holding != self.args[0]:
            return f"could not lift {the(self.args[0])}"
        world.gripper.rest = None  # in the hand: from now on it is where it is
        return None

    def terminate(self, world: Rooms, status: str) -> None:
        world.body.brake()
        if status != "succeeded" and world.gripper.bound == self.args[0]:
            world.gripper.stop()  # stopped half way: kept if at the hand yet, else put back where it lay


class PlaceObject(ArmMove):
    """placeObject(obj, place): approach until a free spot on the place is in reach, carry the held object
    there, let go and let it settle. It fails on a place the belt is still moving (rather than waiting for
    it: goTo waits), and when the object did not come to rest on the place."""

    name = "placeObject"
    arity = 2

    def __init__(self, world: Rooms, args: tuple[str, ...]) -> None:
        super().__init__(world, args)
        object_arg(world, self.name, args[0])
        if args[1] not in world.places:
            known = ", ".join(world.places) or "none"
            raise ValueError(f"placeObject: unknown place {args[1]!r} (known: {known})")
        self.spot: tuple[float, float] | None = None
        self.hand = (0.0, 0.0)

    def check(self, world: Rooms) -> str | None:
        obj, place = self.args
        missing = gone(world, obj)
        if missing is not None:
            return missing
        if self.started is None and world.gripper.holding != obj:
            return f"not holding {the(obj)}"
        if self.started is not None and world.gripper.bound != obj:
            return f"{the(obj)} slipped out of my hand"
        if self.started is None and world.conveyor.moving(place):
            return f"{the(place)} is still moving"
        if self.spot is None:
            self.spot = world.objects.free_spot(world.conveyor.place_now(place), obj, world.gripper.bound)
            if self.spot is None:
                return f"no room for {the(obj)} on {the(place)}"
        return None

    @property
    def target_name(self) -> str:
        return self.args[1]

    def aim(self, world: Rooms) -> tuple[float, float]:
        assert self.spot is not None
        return self.spot

    def begin(self, world: Rooms) -> None:
        self.hand = tuple(world.gripper.anchor)  # type: ignore[assignment]
        world.gripper.rest = self.spot  # from now on it is being set down there

    def move(self, world: Rooms, fraction: float) -> None:
        assert self.spot is not None
        b = world.body.world_to_local(self.spot)
        a = self.hand
        world.gripper.carry(pymunk.Vec2d(a[0] + (b[0] - a[0]) * fraction, a[1] + (b[1] - a[1]) * fraction))

    def end(self, world: Rooms) -> str | None:
        obj, place = self.args
        world.gripper.let_go()
        if ("on", obj, place) not in world.observation.facts():
            return f"{the(obj)} did not come to rest on {the(place)}"
        return None

    def terminate(self, world: Rooms, status: str) -> None:
        world.body.brake()
        if status != "succeeded" and self.started is not None and world.gripper.bound == self.args[0]:
            world.gripper.stop()  # stopped half way: kept if still at the hand, else set down on the spot
