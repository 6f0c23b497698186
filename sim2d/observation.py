"""Facts read off the bodies and joints now: nothing is remembered between calls."""

from __future__ import annotations

import math

from .body import RobotBody
from .conveyor import Conveyor
from .gripper import Arm, Gripper
from .objects import LooseObjects
from .spatial import PlaceGrid
from .world_file import PlaceSpec, WorldSpec

FLOOR_REACH = 1.5  # m: a grasp creeps up to an object on the floor this close (GraspObject.REACH + a little)

Work = dict[tuple[str, str, str], float]


class Observation:
    """Reads the facts and the bodies' poses; `work` is what tools did, as the workpiece records it:
    (use, workpiece, tool) -> fraction of the job done (a job is done at 1.0 and cannot be undone)."""

    def __init__(self, spec: WorldSpec, body: RobotBody, arm: Arm, gripper: Gripper, objects: LooseObjects,
                 conveyor: Conveyor, work: Work) -> None:
        self.spec, self.body, self.arm, self.gripper = spec, body, arm, gripper
        self.objects, self.conveyor, self.work = objects, conveyor, work
        # places that never move, indexed by where their footprints lie: what an object is on is found fast
        self.fixed_places = [p for p in spec.places if not p.carried]
        self.place_grid = PlaceGrid(self.fixed_places)

    def body_positions(self) -> dict[str, tuple[float, float, float]]:
        """Name -> (x, y, angle in degrees) for every moving body, robot first, then carried places."""
        out = {"robot": self.body.pose}
        for name, b in (*self.conveyor.carried.items(), *self.objects.bodies.items()):
            out[name] = (b.position.x, b.position.y, math.degrees(b.angle) % 360.0)
        return out

    def facts(self) -> frozenset[tuple[str, ...]]:
        """Facts read off the physics now. Each predicate is defined here once:
        - holding: the grip binds the object and it is at the hand (Gripper.holding);
        - handempty: nothing is held;
        - on: an object not held has its centre over the place's footprint;
        - on-floor: an object not held is over no place; near: such an object within FLOOR_REACH.
        An object the arm is still carrying to or from the hand counts as where it is, not held: that is
        what a halt leaves (the arm opens), so a correction is planned from the state it will find.
        - at: the robot's centre is in the place's zone; in: it is in the place's area (a room);
        - arm-up: the arm is all the way up;
        - turned/hit/tightened/loosened: the workpiece records the job done with that tool;
        - facing (compass worlds): the heading is within FACING_WITHIN of a compass point."""
        facts: set[tuple[str, ...]] = set()
        if self.arm.up:
            facts.add(("arm-up", "robot"))
        held = self.gripper.holding
        if held is None:
            facts.add(("handempty", "robot"))
        else:
            facts.add(("holding", "robot", held))
        rx, ry = self.body.position
        carried = [self.conveyor.place_now(name) for name in self.conveyor.carried]
        for p in (*self.fixed_places, *carried):
            if math.hypot(rx - p.zone.x, ry - p.zone.y) <= p.zone.radius:
                facts.add(("at", "robot", p.name))
            if p.around(rx, ry):
                facts.add(("in", "robot", p.name))
        self._add_resting(facts, held, carried, (rx, ry))
        self._add_belt(facts)
        facts |= {job for job, done in self.work.items() if done >= 1.0}
        if self.spec.compass:
            facing = self.body.facing()
            if facing is not None:
                facts.add(("facing", "robot", facing))
        return frozenset(facts)

    def _add_belt(self, facts: set[tuple[str, ...]]) -> None:
        """The belt and the bins: at-arm names the plate at the station by its number along the belt
        (plate_1 first); a bin that has more of its food to bring out is stocked, one with none on it and none
        left is empty, and its stock says how many it holds, the one out included; served-on names what each
        plate carried on held, and served a meal of the world file that some plate carried on held exactly."""
        belt = self.spec.conveyor
        for k, foods in enumerate(self.conveyor.log, 1):
            facts |= {("served-on", f, f"plate_{k}") for f in foods}
            facts |= {("served", m.name) for m in self.spec.meals if foods and sorted(m.foods) == list(foods)}
        for name in self.conveyor.carried:
            facts.add(("at-arm", f"{name}_{self.conveyor.turns + 1}"))
            if belt is not None and belt.holds:
                taken = sum(1 for f in facts if f[0] == "on" and f[2] == name)
                facts.add(("room", name, f"n{max(0, belt.holds - taken)}"))
        for o in self.spec.objects:
            if o.on is None or not self.conveyor.carried:
                continue
            more = self.objects.supply.get(o.name, 0)
            facts.add(("stock", o.on, f"n{more + sum(1 for f in facts if f[0] == 'on' and f[2] == o.on)}"))
            if more > 0:
                facts.add(("stocked", o.on))
            elif not any(f[0] == "on" and f[2] == o.on for f in facts):
                facts.add(("empty", o.on))

    def _add_resting(self, facts: set[tuple[str, ...]], held: str | None, carried: list[PlaceSpec],
                     robot: tuple[float, float]) -> None:
        """What each object not held lies on: places, or the floor (and then whether it is near the robot)."""
        rx, ry = robot
        for name in self.objects.bodies:
            if name == held:
                continue
            x, y = self.gripper.resting_point(name)
            under = self.place_grid.under(x, y) + [p.name for p in carried if p.contains(x, y)]
            facts |= {("on", name, p) for p in under}
            if not under:  # lying on the floor: picked up from there when it is within a grasp's reach
                facts.add(("on-floor", name))
                if math.hypot(x - rx, y - ry) <= FLOOR_REACH:
                    facts.add(("near", "robot", name))
