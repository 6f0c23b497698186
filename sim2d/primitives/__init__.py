"""Robot primitives with the py_trees lifecycle (initialise / update / terminate), by name."""

from __future__ import annotations

from .arm import GraspObject, LowerArm, PlaceObject, RaiseArm
from .base import Primitive, Status
from .belt import NextPlate
from .camera import TakePicture
from .driving import Drive, DriveUntilObstacle, Face, Move, Turn
from .going import GoThrough, GoTo
from .tools import TOOL_PRIMITIVES, TOOL_USES

_ALL: tuple[type[Primitive], ...] = (GoTo, Move, DriveUntilObstacle, RaiseArm, LowerArm, GraspObject, PlaceObject,
                                     Drive, Turn, Face, GoThrough, TakePicture, NextPlate,
                                     *TOOL_PRIMITIVES)
PRIMITIVES: dict[str, type[Primitive]] = {cls.name: cls for cls in _ALL}

__all__ = ["PRIMITIVES", "Primitive", "Status", "TOOL_USES"]
