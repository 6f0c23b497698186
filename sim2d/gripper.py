"""The robot's hand: a grip joint binds an object to it, and the arm carries it by moving the joint's anchor.

Nothing here sets a body's position. Grasping pins the object where it lies and then moves the pin, over
the grasp's duration, to the hand; placing moves it from the hand to the spot and lets go. The joint drags
the body, so a fault (a slip, an object moved away) shows in where the body is, and `holding` is read off
that: the grip binds the object *and* the object is at the hand. A halt leaves one of two states, as the
facts said at the halt: still at the hand, held; off it, put down where it was going and let go."""

from __future__ import annotations

import pymunk

from .objects import LooseObjects
from .physics import DT, HAND_GAP, HELD_FILTER, OBJECT_FILTER, ROBOT_RADIUS

HOLD_TOLERANCE = 0.05  # m: a gripped object further than this from the hand point is not held
ARM_SPEED = 1.5  # m/s: how fast the arm puts back what it was carrying when it is stopped
# How fast the pin pulls the body onto it: half the remaining error each step, so a carried object lags
# the moving anchor by a few centimetres and sits on it within a few steps once the anchor stops.
GRIP_ERROR_BIAS = pow(1.0 - 0.5, 60.0)


class Arm:
    """How high the arm is: 0 = down, 1 = up; raiseArm and lowerArm move it."""

    def __init__(self) -> None:
        self.height = 0.0

    @property
    def up(self) -> bool:
        return self.height >= 1.0 - 1e-9


class Gripper:
    """One grip joint at most; `bound` names what it binds, `holding` what is in the hand."""

    def __init__(self, space: pymunk.Space, robot: pymunk.Body, objects: LooseObjects, overhead: bool) -> None:
        self.space, self.robot, self.objects, self.overhead = space, robot, objects, overhead
        self.bound: str | None = None
        # Where the object the arm is carrying (to or from the hand) comes to rest if the arm is stopped now:
        # where a grasp took it from, or the spot a placing is setting it on. A halt sends it there and lets
        # go, so a correction finds the state the facts promised.
        self.rest: tuple[float, float] | None = None
        self.returning = False
        self.broken = False  # a fault: the grip will not close, so every grasp fails (sim2d/faults.py)
        self._pin: pymunk.PivotJoint | None = None
        self._joints: tuple[pymunk.Constraint, ...] = ()

    def hand_local(self, name: str) -> pymunk.Vec2d:
        """Where `name`'s centre sits when held, in the robot's frame: just in front of it, or right under an
        overhead gripper."""
        if self.overhead:
            return pymunk.Vec2d(0.0, 0.0)
        return pymunk.Vec2d(ROBOT_RADIUS + HAND_GAP + self.objects.sizes[name] / 2, 0.0)

    def hand_point(self, name: str) -> pymunk.Vec2d:
        return self.robot.local_to_world(self.hand_local(name))

    def gap(self, name: str) -> float:
        """How far `name`'s centre is from the hand point."""
        return self.objects.bodies[name].position.get_distance(self.hand_point(name))

    @property
    def holding(self) -> str | None:
        """The object in the hand: bound by the grip and within HOLD_TOLERANCE of the hand point, and not
        being put down by a stopped arm (it may pass near the hand on its way, and is not held again)."""
        name = self.bound
        if name is None or name not in self.objects.bodies or self.returning:
            return None
        return name if self.gap(name) <= HOLD_TOLERANCE else None

    def take(self, name: str) -> None:
        """Close the grip on `name` where it lies and lift it (it passes over everything from now on)."""
        robot = self.robot
        body = self.objects.bodies[name]
        self.objects.unsettle(name)
        shape = next(iter(body.shapes))
        shape.filter = HELD_FILTER
        self.space.reindex_shapes_for_body(body)
        pin = pymunk.PivotJoint(robot, body, robot.world_to_local(body.position), (0, 0))
        pin.error_bias = GRIP_ERROR_BIAS
        turn = pymunk.GearJoint(robot, body, body.angle - robot.angle, 1.0)  # it turns with the robot
        self.space.add(pin, turn)
        self.bound, self._pin, self._joints = name, pin, (pin, turn)
        self.rest = (body.position.x, body.position.y)

    def stop(self) -> None:
        """The arm is stopped part way, and what the facts say now is made so: an object still at the hand
        (held) is taken back into it and is held from now on; one that has left the hand is put down where
        it would rest (self.rest). Leaving the pin part way would keep the object gripped while the facts,
        once it drifted off the hand, said it lay at the rest point: both held and put down."""
        name = self.bound
        if name is None or self.rest is None:
            return
        if self.holding == name:
            self.carry(self.hand_local(name))
            self.rest = None
            # and it stops moving on the arm: the physics moves a body before its joints act, so the speed
            # the arm gave it would carry it one step further out, off the hand for that step
            body = self.objects.bodies[name]
            body.velocity = self.robot.velocity_at_world_point(body.position)
            body.angular_velocity = self.robot.angular_velocity
        else:
            self.returning = True

    def update(self) -> None:
        """One step of putting back, while returning: move the pin towards the rest point, then let go."""
        if not self.returning or self.bound is None or self.rest is None:
            self.returning = False
            return
        body, robot = self.objects.bodies[self.bound], self.robot
        if body.position.get_distance(self.rest) <= 0.01:
            self.let_go()
            return
        goal = robot.world_to_local(self.rest)
        step = goal - self.anchor
        reach = ARM_SPEED * DT
        self.carry(goal if step.length <= reach else self.anchor + step.normalized() * reach)

    def resting_point(self, name: str) -> tuple[float, float]:
        """Where `name` counts as lying for the facts: its rest point while the arm carries it, else where it is."""
        if name == self.bound and self.rest is not None and self.holding is None:
            return self.rest
        p = self.objects.bodies[name].position
        return (p.x, p.y)

    def carry(self, local: pymunk.Vec2d) -> None:
        """Move the pin (where the arm holds the object, in the robot's frame)."""
        assert self._pin is not None
        self._pin.anchor_a = local

    @property
    def anchor(self) -> pymunk.Vec2d:
        assert self._pin is not None
        return self._pin.anchor_a

    def let_go(self) -> str | None:
        """Open the grip: the object stays where it is now and settles there (on whatever is under it)."""
        name = self.bound
        if name is None:
            return None
        self.space.remove(*self._joints)
        self.bound, self._pin, self._joints = None, None, ()
        self.rest, self.returning = None, False
        body = self.objects.bodies.get(name)
        if body is not None:
            next(iter(body.shapes)).filter = OBJECT_FILTER
            self.space.reindex_shapes_for_body(body)
            self.objects.settle(name)
        return name
