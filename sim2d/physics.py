"""The physics' constants: the step, the robot's body and drive, friction, and who collides with whom."""

from __future__ import annotations

import pymunk

DT = 1 / 60  # fixed step: same calls give the same trajectory

ROBOT_RADIUS = 0.25
ROBOT_MASS = 10.0
# The control body drags the robot through these joints; max_force sets how hard it can
# accelerate/brake (25 N / 10 kg = 2.5 m/s^2) and how hard it resists being shoved.
ROBOT_PIVOT_FORCE = 25.0
ROBOT_GEAR_FORCE = 5.0
MAX_TURN = 2.0  # rad/s, the gear's max_bias caps how fast it corrects heading

OBJECT_MASS = 0.2
# Top-down there is no gravity, so table friction is emulated with joints to the static body.
OBJECT_FRICTION_FORCE = 1.0
OBJECT_FRICTION_TORQUE = 0.01

# Collision categories: blocks sit *on* desks, so they must not collide with them; walls stop everything.
CAT_ROBOT, CAT_DESK, CAT_OBJECT, CAT_WALL = 0b0001, 0b0010, 0b0100, 0b1000
ALL = pymunk.ShapeFilter.ALL_MASKS()
OBSTACLES = CAT_DESK | CAT_WALL  # what the robot's range sensing sees: not loose objects, nor itself
OBJECT_FILTER = pymunk.ShapeFilter(categories=CAT_OBJECT, mask=ALL ^ CAT_DESK)
# A held object is lifted in the gripper: it passes over desks and other blocks alike.
HELD_FILTER = pymunk.ShapeFilter(categories=CAT_OBJECT, mask=0)
SWEEP_MARGIN = 0.03  # the range sensing's swept circle is this much narrower than the robot
HAND_GAP = 0.02  # between the robot's front and a held object's near edge
# An overhead gripper (an arm above the work area) touches nothing until it grasps, but the walls along the
# world's bounds (its rails' ends) stop it too.
OVERHEAD_FILTER = pymunk.ShapeFilter(categories=CAT_ROBOT, mask=CAT_WALL)
EDGE = "the edge of the map"  # how the walls along a world's bounds are named when one is in the way
