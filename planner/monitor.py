"""Execution monitoring: which facts a running plan relies on, what a step was predicted to bring about, and
how a mismatch with what is observed is said.

The goal manager asks these after each step and while one runs; a mismatch means the world is not as the
plan assumed (something slipped, was moved, was taken away), so it says what happened and plans again from
what it observes."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Callable, Iterable

from planner.strips import Fact, Goal, GroundAction, fact_str
from planner.undo_words import be

# Facts of the robot's own motion: a running step changes them, and where the robot stands is checked by
# each step that needs it, so they are not watched.
UNWATCHED = {"at", "in", "facing", "cell"}

Name = Callable[[str], str]  # symbol -> "the red block"
Locate = Callable[[str], "str | None"]  # symbol -> "on the Beta desk", "at x 1.2, y 3.0"; None: not there


def relied_on(plan: list[GroundAction], index: int, goal: Goal) -> frozenset[Fact]:
    """Facts the steps from `index` on need and do not bring about themselves, with the goal's facts that
    no later step brings about: what must stay true for the rest of the plan to work."""
    needed: set[Fact] = set()
    made: set[Fact] = set()
    for step in plan[index:]:
        needed |= step.pre - made
        made |= step.add
        made -= step.delete
    needed |= goal.holds - made
    return frozenset(f for f in needed if f[0] not in UNWATCHED)


def watched(plan: list[GroundAction], index: int, goal: Goal, observed: frozenset[Fact]) -> frozenset[Fact]:
    """What to watch while step `index` runs: what the rest relies on, true now, and not the step's to change."""
    step = plan[index]
    return frozenset(f for f in relied_on(plan, index, goal) if f in observed and f not in step.delete)


@dataclass(frozen=True)
class Mismatch:
    """What is observed against what was expected: facts lost while they were relied on, and effects that
    did not come about."""

    lost: frozenset[Fact] = frozenset()
    missing: frozenset[Fact] = frozenset()

    def __bool__(self) -> bool:
        return bool(self.lost or self.missing)


def compare(watch: frozenset[Fact], effects: frozenset[Fact], observed: frozenset[Fact]) -> Mismatch:
    return Mismatch(frozenset(watch - observed), frozenset(f for f in effects - observed if f[0] not in UNWATCHED))


def explain(mismatch: Mismatch, name: Name, locate: Locate) -> list[str]:
    """What happened, in sentences: "The red block slipped out of my hand.", "The soda is not on the tray
    any more; it is on the table." One sentence per object."""
    said: list[str] = []
    told: set[str] = set()

    def gone_or(obj: str, text: str) -> str:
        where = locate(obj)
        return f"{cap(name(obj))} is not there any more." if where is None else text.format(where=where)

    for f in sorted(mismatch.lost):
        match f:
            case ("holding", _, obj):
                said.append(gone_or(obj, f"{cap(name(obj))} slipped out of my hand; it is {{where}}."))
                told.add(obj)
            case ("on", obj, place):
                said.append(gone_or(obj, f"{cap(name(obj))} is not on {name(place)} any more; it is {{where}}."))
                told.add(obj)
            case ("arm-up", _):
                said.append("My arm came down.")
            case ("handempty", _):
                said.append("Something is in my hand.")
            case _:
                said.append(f"{fact_str(f)} no longer holds.")
    for f in sorted(mismatch.missing):
        match f:
            case ("holding", _, obj) if obj not in told:
                said.append(gone_or(obj, f"I did not get hold of {name(obj)}; it is {{where}}."))
            case ("on", obj, place) if obj not in told:
                said.append(gone_or(obj, f"{cap(name(obj))} did not stay on {name(place)}; it is {{where}}."))
            case ("holding" | "on", *_):
                pass
            case ("arm-up", _):
                said.append("My arm did not go up.")
            case _:
                said.append(f"{fact_str(f)} did not come about.")
    return said


def objects_of(task_goal: Goal, plan: Iterable[GroundAction]) -> list[str]:
    """The objects a task is about, for asking for help: those its goal names first, then its steps'."""
    seen: list[str] = []
    for f in sorted(task_goal.holds):
        if f[0] in ("holding", "on"):
            obj = f[2] if f[0] == "holding" else f[1]
            if obj not in seen:
                seen.append(obj)
    for step in plan:
        for f in sorted(step.add):
            if f[0] == "holding" and f[2] not in seen:
                seen.append(f[2])
    return seen


def help_request(goal: Goal, plan: Iterable[GroundAction], name: Name, locate: Locate) -> str | None:
    """Where the things a task is about are now, and a request for help ("The soda is on the floor. Can you
    help me?"); None when it is about nothing to point at."""
    objects = objects_of(goal, plan)
    if not objects:
        return None
    where = [(obj, locate(obj)) for obj in objects]
    said = [f"{cap(be(name(obj)))} {at}." if at is not None else f"I cannot find {name(obj)}." for obj, at in where]
    return " ".join([*said, "Can you help me?"])


def cap(text: str) -> str:
    return text[:1].upper() + text[1:]
