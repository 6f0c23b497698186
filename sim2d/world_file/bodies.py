"""The parsed bodies of a world with the tables they came from, so a check can point at a key's line."""

from __future__ import annotations

from dataclasses import dataclass

from .shapes import ROBOT_RADIUS, Box, circle_box, object_key, place_box, shift
from .spec import ConveyorSpec, ObjectSpec, PlaceSpec, RobotSpec, WallSpec
from .table import Table


@dataclass
class Bodies:
    """The parsed bodies with the tables they came from, so a check can point at the line of a key."""

    robot: RobotSpec
    rt: Table
    places: list[tuple[PlaceSpec, Table, Table]]  # the place, its table and its zone's table
    objects: list[tuple[ObjectSpec, Table]]
    walls: list[tuple[WallSpec, Table]]
    conveyor: tuple[ConveyorSpec, Table] | None

    def solid(self) -> list[tuple[PlaceSpec, Table]]:
        return [(p, t) for p, t, _ in self.places if p.solid]

    def extents(self) -> list[tuple[Table, str, tuple[str, str, str, str], Box]]:
        """Each body's box, with the table and keys (for its left, bottom, right, top side) to blame when it
        lies outside [bounds]."""
        r = self.robot
        out = [(self.rt, "the robot", ("x", "y", "x", "y"), circle_box(r.x, r.y, ROBOT_RADIUS))]
        for p, t, zt in self.places:
            out.append((t, "its footprint", ("x", "y", "x", "y"), place_box(p)))
            out.append((zt, "it", ("x", "y", "x", "y"), circle_box(p.zone.x, p.zone.y, p.zone.radius)))
            if p.carried and self.conveyor is not None:  # also where the belt takes it
                c, ct = self.conveyor
                d = c.station - c.start
                keys = ("station", "y", "station", "y")
                out.append((ct, f"place {p.name!r} at the station", keys, shift(place_box(p), d)))
                zone = circle_box(p.zone.x, p.zone.y, p.zone.radius)
                out.append((ct, f"the zone of place {p.name!r} at the station", keys, shift(zone, d)))
        for o, t in self.objects:
            kx, ky = object_key(t, "x"), object_key(t, "y")
            out.append((t, "it", (kx, ky, kx, ky), circle_box(o.x, o.y, o.size / 2)))
        for w, t in self.walls:
            half = w.thickness / 2
            out.append((t, "it", ("x0", "y0", "x0", "y0"), circle_box(w.x0, w.y0, half)))
            out.append((t, "it", ("x1", "y1", "x1", "y1"), circle_box(w.x1, w.y1, half)))
        if self.conveyor is not None:
            c, ct = self.conveyor
            out.append((ct, "the belt", ("x0", "y", "x1", "y"), (c.x0, c.y - c.width / 2, c.x1, c.y + c.width / 2)))
        return out

    def extent(self) -> Box:
        """The box around everything: footprints, zones, objects, walls, the belt and the robot."""
        boxes = [box for *_, box in self.extents()]
        return (min(b[0] for b in boxes), min(b[1] for b in boxes), max(b[2] for b in boxes), max(b[3] for b in boxes))
