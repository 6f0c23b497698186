"""The conveyor: a belt that carries one place (a plate) to its station, and where every place is now."""

from __future__ import annotations

import dataclasses

import pymunk

from .physics import DT
from .world_file import PlaceSpec, WorldSpec


class Conveyor:
    """The world's places by name, and the kinematic body of each carried one (its footprint and zone follow it)."""

    def __init__(self, space: pymunk.Space, spec: WorldSpec) -> None:
        self.spec, self.space = spec, space
        # plates carried on from the arm, oldest first: the belt takes each to its exit, and drops the oldest
        # off its end when it holds more than `plates`; `turns` counts them (the plate at the arm is turns + 1)
        self.served: list[pymunk.Body] = []
        self.turns = 0
        # what each plate carried on held, plate 1 first: the belt's record of the service (a plate that has
        # dropped off the end is still one that was served)
        self.log: list[tuple[str, ...]] = []
        self.places: dict[str, PlaceSpec] = {p.name: p for p in spec.places}
        self.carried: dict[str, pymunk.Body] = {}
        # The belt itself is only drawn: nothing rests on it but the carried place, which is a
        # shapeless kinematic body (the arm passes over it, and what is on it is pinned to it).
        for p in spec.places:
            if p.carried:
                body = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
                body.position = (p.x, p.y)
                space.add(body)
                self.carried[p.name] = body

    def run(self) -> None:
        """Carry the carried place towards the station at the belt's speed; stop it there."""
        belt = self.spec.conveyor
        for body in self.carried.values():
            assert belt is not None  # the loader allows carried places only with a conveyor
            remaining = belt.station - body.position.x
            # the last step covers just the remainder, so it stops exactly at the station
            vx = max(-belt.speed, min(belt.speed, remaining / DT)) if abs(remaining) > 1e-9 else 0.0
            body.velocity = (vx, 0.0)
        for k, body in enumerate(self.served):
            assert belt is not None
            # served plates queue back from the exit, a plate's width apart, the oldest at the exit and the newest
            # last (each only goes on: the newest stops behind the one before it, not on top of it)
            width = next(p.width for p in self.places.values() if p.carried)
            remaining = max(belt.exit or belt.x1, belt.station) - k * width - body.position.x
            vx = max(0.0, min(belt.speed, remaining / DT)) if remaining > 1e-9 else 0.0
            body.velocity = (vx, 0.0)

    def next_plate(self) -> pymunk.Body | None:
        """The belt carries the plate at the arm on (what is on it rides along) and brings an empty one from
        its start; returns the plate that leaves the belt's end to make room, if one does."""
        belt = self.spec.conveyor
        name = next(iter(self.carried), None)
        if belt is None or name is None:
            return None
        self.served.append(self.carried[name])
        body = pymunk.Body(body_type=pymunk.Body.KINEMATIC)
        body.position = (belt.start, self.places[name].y)
        self.space.add(body)
        self.carried[name] = body
        self.turns += 1
        if len(self.served) + 1 > belt.plates:
            gone = self.served.pop(0)
            self.space.remove(gone)
            return gone
        return None
    @property
    def running(self) -> bool:
        """True while the belt is still carrying something to the station."""
        return any(self.moving(name) for name in self.carried)

    def place_now(self, name: str) -> PlaceSpec:
        """Place `name` where it is now: a carried place's footprint and zone moved with its body."""
        p = self.places[name]
        body = self.carried.get(name)
        if body is None:
            return p
        dx, dy = body.position.x - p.x, body.position.y - p.y
        zone = dataclasses.replace(p.zone, x=p.zone.x + dx, y=p.zone.y + dy)
        return dataclasses.replace(p, x=body.position.x, y=body.position.y, zone=zone)

    def moving(self, name: str) -> bool:
        """True if `name` is a carried place not yet at the station (the belt is still moving it)."""
        body, belt = self.carried.get(name), self.spec.conveyor
        return body is not None and belt is not None and abs(body.position.x - belt.station) > 1e-9
