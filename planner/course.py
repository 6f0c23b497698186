"""An instruction's course from one state: first undo, to the minimum extent, what a corrected task did that the
new goal does not want (paper §3.6), then the task's own steps; planned once, by `plan_course`."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

from planner.domain import Domain
from planner.strips import Fact, Goal, GroundAction
from planner.undo import Corrected, undo_for
from planner.script_course import fit


class Planner(Protocol):
    """What planning needs of the goal manager: its plans (kept, so a question asked twice is answered once)
    and its model of the primitives."""

    domain: Domain | None
    actions: list[GroundAction]

    def plan(self, state: frozenset[Fact], goal: Goal) -> list[GroundAction] | None: ...


@dataclass(frozen=True)
class Course:
    """The steps from one state, the undo first, and what a correction cannot undo."""

    steps: tuple[GroundAction, ...] | None  # None: the goal cannot be reached from that state
    undo: int = 0  # how many of the first steps undo (a corrected move's own, or the planner's undo steps)
    undo_goal: Goal | None = None  # what the planner's undo steps achieve; None: there are none
    given_up: Goal | None = None  # an undo that could not be planned: said, and gone on without
    irreversible: frozenset[Fact] = frozenset()  # what the corrected task did that cannot be undone


def plan_course(state: frozenset[Fact], goal: Goal, given: tuple[GroundAction, ...] | None, given_undo: int,
                corrected: Corrected | None, planner: Planner, undo: Goal | None = None) -> Course:
    """The course from `state` to `goal`: the `given` steps (a script's, a move's, of which the first
    `given_undo` undo a corrected move) or the planner's. A correction of the task `corrected` first undoes
    what it did that `goal` does not want; a replan partway through an undo goes on to the `undo` goal left.
    An undo that cannot be planned, or after which the goal cannot be reached, is given up (and said)."""
    found = undo_for(corrected, state, goal) if corrected is not None else None
    wanted = found.goal if found is not None and found.needed else undo
    cannot = found.irreversible if found is not None else frozenset()
    undo_steps = planner.plan(state, wanted) if wanted is not None else None
    if wanted is not None and undo_steps is not None:
        after = state
        for step in undo_steps:
            after = step.apply(after)
        rest = _own(after, goal, given, planner)
        if rest is not None:
            return Course(tuple(undo_steps) + rest, len(undo_steps), wanted, None, cannot)
    rest = _own(state, goal, given, planner)
    return Course(rest, given_undo if rest is not None else 0, None, wanted if rest is not None else None, cannot)


def _own(state: frozenset[Fact], goal: Goal, given: tuple[GroundAction, ...] | None,
         planner: Planner) -> tuple[GroundAction, ...] | None:
    """The task's own steps from `state`: the given ones, or the planner's; None when there are none."""
    if given is not None:  # a script's steps, with what makes each possible from here
        return fit(state, given, planner)
    found = planner.plan(state, goal)
    return tuple(found) if found is not None else None


@dataclass(frozen=True)
class Planned:
    """An instruction's goal and how to reach it, as planned when it was said."""

    goal: Goal
    given: tuple[GroundAction, ...] | None  # fixed steps (a script, a move), undo moves first; None: planned
    given_undo: int  # how many of the given steps undo a corrected move
    course: Course | None  # its course from `state`; None: planned when the task starts
    state: frozenset[Fact]  # the state it was planned from: the goal manager follows `course` only from there
    undoes: Corrected | None = None  # the begun task it corrects, as it stood then: what `course` undoes
    notes: tuple[str, ...] = ()  # for :why ("changes step 2 of retrieveFrom: ...")

    @classmethod
    def goal_only(cls, goal: Goal) -> Planned:
        """A goal to be planned when its task starts."""
        return cls(goal, None, 0, None, frozenset())

    @property
    def steps(self) -> tuple[GroundAction, ...] | None:
        """The whole plan from `state`, undo first; None: planned when the task starts."""
        return self.course.steps if self.course is not None else None

    @property
    def undo(self) -> int:
        return self.course.undo if self.course is not None else self.given_undo

    @property
    def undo_goal(self) -> Goal | None:
        return self.course.undo_goal if self.course is not None else None

    def fits(self, state: frozenset[Fact], undoes: Corrected | None) -> bool:
        """Whether `course` still holds: the world is in the state it was planned from and the task it undoes
        stands as it did. Otherwise the world has moved on, and the course is planned again from there."""
        return self.course is not None and self.state == state and self.undoes == undoes
