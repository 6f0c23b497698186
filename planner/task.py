"""A task: what the person asked for (a frozen specification) and how far it has got (the goal manager's record)."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Literal

from nlu.semantics import Instruction
from planner.course import Planned
from planner.strips import Fact, Goal, GroundAction
from planner.undo import Corrected

# waiting: queued; under way: begun (its plan runs, or is planned again); paused: halted until resumed or
# replaced; the rest are ends.
Status = Literal["waiting", "under way", "paused", "achieved", "failed", "cancelled"]


@dataclass(frozen=True)
class Spec:
    """What was asked: its goal, how it is said, the instruction it was asked by and what was planned for it."""

    goal: Goal
    description: str  # "go to the Beta desk"
    said: Instruction | None  # what "don't ..." names; None: not asked by an instruction
    planned: Planned

    @property
    def given(self) -> tuple[GroundAction, ...] | None:
        """Steps given with the task (a script, a relative move), not planned; None: planned."""
        return self.planned.given

    @property
    def fixed(self) -> bool:
        return self.planned.given is not None


@dataclass(eq=False)
class Progress:
    """How far a task has got: the plan being carried out and the position in it, what it must undo first, and
    the state and pose it began in (what a correction of it undoes, and where a relative move counts from)."""

    plan: list[GroundAction] = field(default_factory=list)
    index: int = 0
    undo: int = 0  # how many of the first steps of the plan undo what a corrected task did
    undo_goal: Goal | None = None  # what those steps achieve, until they have
    replans: int = 0
    start_facts: frozenset[Fact] | None = None  # None: not begun
    start_pose: tuple[float, ...] | None = None  # x, y, heading
    corrects: Corrected | None = None  # the begun task it replaced, as it stood then: what it undoes first
    status: Status = "waiting"


@dataclass(frozen=True, eq=False)
class Task:
    """A task the goal manager holds: its specification, which never changes, and its progress, which the goal
    manager alone changes. The same task is the same object (equality is identity)."""

    spec: Spec
    progress: Progress = field(default_factory=Progress)

    @classmethod
    def of(cls, planned: Planned, description: str, said: Instruction | None = None) -> Task:
        return cls(Spec(planned.goal, description, said, planned), Progress(undo=planned.given_undo))

    # What other layers read off a task (the REPL's views, the PDDL export, planning a correction of it).
    @property
    def goal(self) -> Goal:
        return self.spec.goal

    @property
    def description(self) -> str:
        return self.spec.description

    @property
    def said(self) -> Instruction | None:
        return self.spec.said

    @property
    def given(self) -> tuple[GroundAction, ...] | None:
        return self.spec.given

    @property
    def fixed(self) -> bool:
        return self.spec.fixed

    @property
    def plan(self) -> list[GroundAction]:
        return self.progress.plan

    @property
    def index(self) -> int:
        return self.progress.index

    @property
    def undo(self) -> int:
        return self.progress.undo

    @property
    def undo_goal(self) -> Goal | None:
        return self.progress.undo_goal

    @property
    def replans(self) -> int:
        return self.progress.replans

    @property
    def start_facts(self) -> frozenset[Fact] | None:
        return self.progress.start_facts

    @property
    def start_pose(self) -> tuple[float, ...] | None:
        return self.progress.start_pose

    @property
    def status(self) -> Status:
        return self.progress.status

    @property
    def step(self) -> GroundAction | None:
        """The step under way or next; None when the plan has run out."""
        p = self.progress
        return p.plan[p.index] if p.index < len(p.plan) else None

    def standing(self) -> Corrected:
        """The task as it stands now, as a value: what a correction of it plans from."""
        p = self.progress
        return Corrected(self.goal, self.fixed, tuple(p.plan), p.index, p.start_facts, p.start_pose)
