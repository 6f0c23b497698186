"""Undo to the minimum extent (paper §3.6): what the cancelled goal's own execution changed that the new goal
does not want, negated into an undo goal; irreversible effects are named, not pretended away."""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from planner.belt import RECORD
from planner.strips import Fact, Goal, GroundAction

# The robot's own pose is incidental to what a goal means: never undone.
_POSE = ("at", "in", "cell", "arm-up", "handempty", "facing", "near")


# Steps that serve what was made: their effects are the service's, not changes a correction undoes.
SERVING = ("nextPlate",)

# What follows from where things are (the plate's room, which plate is at the arm, a bin's supply): never
# undone itself; undoing where things are sets it.
_DERIVED = ("room", "at-arm", "stocked", "empty", *RECORD)


def _incidental(f: Fact) -> bool:
    return len(f) > 1 and f[1] == "robot" and f[0] in _POSE or f[0] in _DERIVED


def _subject(f: Fact) -> str:
    """What a fact is about: the first argument that is not the robot ('soda' in (on soda plate))."""
    return next((a for a in f[1:] if a != "robot"), "robot")


def _after_serving(start: frozenset[Fact], executed: Sequence[GroundAction]) -> frozenset[Fact]:
    """Where undoing goes back to: the state after the last plate was served, when the task served one (a
    new plate's soda is not the soda that rode away on the last one, though both are `on soda plate`)."""
    state, after = start, start
    for a in executed:
        state = a.apply(state)
        if a.name in SERVING:
            after = state
    return after


@dataclass(frozen=True)
class Undo:
    goal: Goal  # empty when nothing needs undoing
    irreversible: frozenset[Fact]  # changes that cannot be undone

    @property
    def needed(self) -> bool:
        return bool(self.goal.holds or self.goal.absent)


def undo_goal(start: frozenset[Fact], now: frozenset[Fact], new_goal: Goal, executed: Sequence[GroundAction]) -> Undo:
    """start: the state when the cancelled task began; now: the state after halting it;
    executed: its steps that ran (they say which effects cannot be undone)."""
    start = _after_serving(start, executed)
    added = {f for f in now - start if not _incidental(f)}
    removed = {f for f in start - now if not _incidental(f)}
    wanted = {_subject(f) for f in new_goal.holds | new_goal.absent}
    # Only what the new goal does not contain and does not decide itself: facts about things it
    # mentions are left for its own plan to settle.
    unwanted = {f for f in added if f not in new_goal.holds}
    # A plate the belt carried on is served: neither it nor the food each bin brought out in its place is
    # undone, or said to be past undoing; the correction changes the plate at the arm (§3.6).
    unwanted -= {f for a in executed if a.name in SERVING for f in a.add}
    cannot = {f for f in unwanted if any(f in a.add and not a.reversible for a in executed)}
    undo_absent = {f for f in unwanted - cannot if _subject(f) not in wanted}
    undone = {_subject(f) for f in undo_absent}
    # Put things back where they were: "the soda goes back to its bin", not merely off the plate.
    restore = {f for f in removed if _subject(f) in undone and f not in new_goal.absent}
    return Undo(Goal(frozenset(restore), frozenset(undo_absent)), frozenset(cannot))


@dataclass(frozen=True)
class Corrected:
    """The task a correction replaces, as it stood when the correction came: what it was for, its steps, how far
    it got, and the state and pose it began in (None: it never began). A value: planning reads it, and the goal
    manager compares the one a correction was planned against with the one it replaces."""

    goal: Goal
    fixed: bool  # its steps were given (a script, a move), not planned
    plan: tuple[GroundAction, ...] = ()
    index: int = 0
    start_facts: frozenset[Fact] | None = None
    start_pose: tuple[float, ...] | None = None

    @property
    def began(self) -> bool:
        return self.start_facts is not None

    @property
    def executed(self) -> tuple[GroundAction, ...]:
        """Its steps that ran, the one under way with them: they say which effects cannot be undone."""
        return self.plan[: self.index + 1]


def undo_for(corrected: Corrected | None, now: frozenset[Fact], goal: Goal) -> Undo | None:
    """What a correction to `goal` must undo of the task it corrects, from the state `now` (§3.6); None when
    that task never began."""
    if corrected is None or corrected.start_facts is None:
        return None
    return undo_goal(corrected.start_facts, now, goal, corrected.executed)
