"""The robot's body: driven through a control body, braked, and sensing how much room it has.

This is the seam a primitive drives through: a second body (a real robot behind ROS) would stand here,
with the same drive, brake, clearance and pose."""

from __future__ import annotations

import math

import pymunk

from .physics import (
    ALL, CAT_ROBOT, MAX_TURN, OBSTACLES, OVERHEAD_FILTER, ROBOT_GEAR_FORCE, ROBOT_MASS, ROBOT_PIVOT_FORCE,
    ROBOT_RADIUS, SWEEP_MARGIN,
)
from .catalog import COMPASS_WORDS
from .scene import Scene
from .world_file import RobotSpec

COMPASS = COMPASS_WORDS  # clockwise from north, 45 degrees apart: the index maths below relies on it
FACING_WITHIN = 5.0  # degrees: ("facing", "robot", "east") holds only this close to due east


class RobotBody:
    """The robot's pymunk body (`body`) and the kinematic `control` body that drags it."""

    def __init__(self, scene: Scene, robot: RobotSpec) -> None:
        self.scene = scene
        self.commanded_speed = 0.0  # m/s, the last drive command's
        body = pymunk.Body(ROBOT_MASS, pymunk.moment_for_circle(ROBOT_MASS, 0, ROBOT_RADIUS))
        body.position = (robot.x, robot.y)
        body.angle = math.radians(robot.heading)
        shape = pymunk.Circle(body, ROBOT_RADIUS)
        shape.friction = 0.5
        shape.filter = OVERHEAD_FILTER if robot.overhead else pymunk.ShapeFilter(categories=CAT_ROBOT, mask=ALL)
        # Control-body idiom (pymunk examples/tank.py): we steer a kinematic body and joints
        # drag the real robot after it with bounded force, so motion stays physical.
        control = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
        control.position = body.position
        control.angle = body.angle
        pivot = pymunk.PivotJoint(control, body, (0, 0), (0, 0))
        pivot.max_bias = 0  # match velocity only, never snap position
        pivot.max_force = ROBOT_PIVOT_FORCE
        gear = pymunk.GearJoint(control, body, 0.0, 1.0)
        gear.error_bias = 0  # correct heading fully each step...
        gear.max_bias = MAX_TURN  # ...but no faster than MAX_TURN
        gear.max_force = ROBOT_GEAR_FORCE
        scene.space.add(body, shape, control, pivot, gear)
        self.body, self.control = body, control

    # -- what a primitive reads off the body ------------------------------------------

    @property
    def position(self) -> pymunk.Vec2d:
        return self.body.position

    @property
    def velocity(self) -> pymunk.Vec2d:
        return self.body.velocity

    @property
    def angle(self) -> float:
        """Heading in radians, counter-clockwise from +x, unwrapped."""
        return self.body.angle

    @property
    def angular_velocity(self) -> float:
        return self.body.angular_velocity

    @property
    def rotation_vector(self) -> pymunk.Vec2d:
        return self.body.rotation_vector

    def world_to_local(self, point: tuple[float, float]) -> pymunk.Vec2d:
        return self.body.world_to_local(point)

    @property
    def pose(self) -> tuple[float, float, float]:
        b = self.body
        return (b.position.x, b.position.y, math.degrees(b.angle) % 360.0)

    def heading_degrees(self) -> float:
        """The robot's compass bearing in degrees, 0 <= b < 360: 0 = north (+y), 90 = east (+x)."""
        b = (90.0 - math.degrees(self.body.angle)) % 360.0
        return 0.0 if b >= 360.0 - 1e-9 else b  # float rounding can make due north 360

    def facing(self) -> str | None:
        """The compass word ("northwest") the robot faces, if it is within FACING_WITHIN of one."""
        b = self.heading_degrees()
        i = round(b / 45.0) % 8
        off = abs((b - 45.0 * i + 180.0) % 360.0 - 180.0)
        return COMPASS[i] if off <= FACING_WITHIN else None

    # -- motion commands ---------------------------------------------------------------

    def drive(self, speed: float, turn: float) -> None:
        """Command forward `speed` (m/s) along the robot's heading and a heading change `turn` (rad)."""
        angle = self.body.angle
        control = self.control  # a kinematic body that never spins by itself: its angle is all it needs
        control.velocity = (math.cos(angle) * speed, math.sin(angle) * speed)
        control.angle = angle + turn  # the gear closes this at <= MAX_TURN
        self.commanded_speed = abs(speed)

    def brake(self) -> None:
        """Stop commanding motion; the joints decelerate the robot with bounded force."""
        self.drive(0.0, 0.0)

    # -- range sensing -----------------------------------------------------------------

    def obstacle_ahead(self, clearance: float) -> bool:
        """True if a solid static shape (desk, wall) is within `clearance` of the robot's front.
        Three rays (centre line and either side) so a desk corner off the axis is seen too."""
        body = self.body
        ahead, side = body.rotation_vector, body.rotation_vector.perpendicular()
        flt = pymunk.ShapeFilter(mask=OBSTACLES)  # objects and the robot itself are not obstacles
        for lateral in (0.0, 0.7 * ROBOT_RADIUS, -0.7 * ROBOT_RADIUS):
            start = body.position + side * lateral
            reach = math.sqrt(ROBOT_RADIUS**2 - lateral**2) + clearance  # to the front at this offset
            if self.scene.space.segment_query_first(start, start + ahead * reach, 0.0, flt) is not None:
                return True
        return False

    def clearance(self, direction: tuple[float, float], reach: float) -> tuple[float, str | None]:
        """How far the robot can move along the unit vector `direction` (up to `reach`) before its body
        meets a wall or solid place, and what that is (None when nothing is within reach).
        The swept circle is a little narrower than the body, so a wall it slides along is not in
        the way; a corner within that margin is met by the physics instead."""
        start = self.body.position
        end = start + pymunk.Vec2d(*direction) * reach
        flt = pymunk.ShapeFilter(mask=OBSTACLES)
        hit = self.scene.space.segment_query_first(start, end, ROBOT_RADIUS - SWEEP_MARGIN, flt)
        if hit is None:
            return reach, None
        return max(0.0, hit.alpha * reach - SWEEP_MARGIN), self.scene.name_of(hit.shape)

    def blocker(self) -> str | None:
        """What solid thing (desk, wall, box) the robot is up against, if any."""
        flt = pymunk.ShapeFilter(mask=OBSTACLES)
        hit = self.scene.space.point_query_nearest(self.body.position, ROBOT_RADIUS + 0.1, flt)
        return None if hit is None else self.scene.name_of(hit.shape)
