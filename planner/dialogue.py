"""The conversation's values: the task parts asked for, the lesson, what the policy reads of the world, and its
commands."""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from types import MappingProxyType
from typing import Callable, Mapping, Protocol

from nlu.reference import Discourse
from nlu.relation_words import Relation
from nlu.semantics import Instruction, Problem
from nlu.understand import Context
from planner.goal_manager import Task
from planner.scripts import Script
from planner.tasking import Planned, Situation
from planner.teaching import Lesson


@dataclass(frozen=True)
class Part:
    """One part of the last task asked for (one, or a sequence's): the instruction said for it and its task."""

    said: Instruction
    task: Task


@dataclass(frozen=True)
class Conversation:
    """Where the conversation stands: the parts a correction may reach, "never mind" drops and "don't ..."
    cancels; the question waiting for its answer; whether the robot halted to hear what to do instead; the
    lesson being taught."""

    parts: tuple[Part, ...] = ()
    question: Problem | None = None  # a "Which block do you mean ...?" just asked
    halted: bool = False
    lesson: Lesson | None = None  # "I will teach you how to ..." until "That is how you ..."
    taught: Instruction | None = None  # what the lesson just ended names: what "do it again" does, until a task
    confirming: Confirming | None = None  # "Shall I replace it?" asked, waiting for its yes or no
    shown: tuple[Part, ...] = ()  # a lesson shown while doing: each step kept, as the task it was done by
    ended: str | None = None  # the lesson that just ended, by its phrase: an ending said again is told so
    # what "stop" dropped while it ran, and when: "keep going" goes on with it while it is recent
    stopped: tuple[Part, ...] = ()
    stopped_at: float = 0.0
    related: Related | None = None  # the last place picked by how it lay ("the doorway on your left")
    motion: Instruction | None = None  # the last motion asked for: what "the other way" after a picture reverses

    def context(self, pending: tuple[Task, ...], facts: frozenset[tuple[str, ...]], discourse: Discourse,
                told: set[tuple[str, str]], where: Callable[[str], str | None]) -> Context:
        """What nlu understands the next utterance against, derived from the parts (`discourse` and `told`
        are nlu's own memory of the conversation, kept across utterances)."""
        said = tuple(p.said for p in self.parts)
        return Context(discourse=discourse, last=said[-1] if said else None, recent=said if len(said) > 1 else (),
                       where=where, question=self.question, halted=self.halted,
                       under_way=next((i for i, p in enumerate(self.parts) if p.task in pending), None),
                       held=tuple(f[2] for f in facts if f[:2] == ("holding", "robot")), told=told,
                       teaching=self.lesson is not None, lesson_words=self.lesson.words() if self.lesson else (),
                       lesson_steps=self.lesson is not None, last_motion=self.motion)

    def live(self, pending: tuple[Task, ...]) -> tuple[Part, ...]:
        """The parts that are under way or waiting."""
        return tuple(p for p in self.parts if p.task in pending)

    def part_of(self, task: Task | None) -> int | None:
        return next((i for i, p in enumerate(self.parts) if p.task is task), None)


@dataclass(frozen=True)
class Spot:
    """A place, as far as putting something down on it goes."""

    name: str
    x: float
    y: float
    solid: bool = True
    area: tuple[float, float, float, float] | None = None  # a room's floor (x0, y0, x1, y1): what is *in* it

    def holds(self, x: float, y: float) -> bool:
        return self.area is not None and self.area[0] <= x <= self.area[2] and self.area[1] <= y <= self.area[3]


class WorldChecks(Protocol):
    """The only way the policy asks the world anything: of the steps planned, before it says "OK". Each
    question changes nothing (the simulator's World answers them)."""

    def check(self, action: str, args: tuple[str, ...], /) -> object:
        """Raises ValueError, saying why, if the world would refuse to start `action(*args)`."""

    def within_bounds(self, x: float, y: float, /) -> bool:
        """Whether the robot would be on the map at (x, y)."""

    def path_clear(self, a: tuple[float, float], b: tuple[float, float], radius: float, /) -> bool:
        """Whether a circle of `radius` can slide from a to b without touching a wall."""


@dataclass(frozen=True)
class Scene:
    """What the conversation policy reads of the world, the robot and its tasks, taken once per utterance."""

    at: Situation  # what planning reads
    labels: Mapping[str, str]  # symbol -> how the robot names it ("the Beta desk")
    where: Mapping[str, str]  # object -> the place it is on now
    spots: tuple[Spot, ...]
    robot: tuple[float, float]  # where the robot stands (x, y)
    world: WorldChecks  # what the world would say of steps planned
    pending: tuple[Task, ...] = ()  # the task under way, then those waiting
    paused: bool = False
    foods: Mapping[str, str] = field(default_factory=lambda: MappingProxyType({}))  # kind of food -> symbol
    taught: frozenset[str] = frozenset()  # the scripts the person taught, by name (the rest are built in)
    time: float = 0.0  # the world's clock (seconds): how recent a stop is

    @property
    def current(self) -> Task | None:
        return self.pending[0] if self.pending else None

    def holds(self, fact: tuple[str, ...]) -> bool:
        return fact in self.at.facts


# -- commands: what the policy asks the session to do, in order -------------------------------------------
@dataclass(frozen=True)
class Reply:
    text: str


@dataclass(frozen=True)
class Emit:
    """An event for the log other than a reply ("sequence": the parts of a sequence, as planned)."""

    kind: str
    text: str


@dataclass(frozen=True)
class Note:
    """A note for `:why` on the reading acted on."""

    text: str


@dataclass(frozen=True)
class Submit:
    planned: Planned
    description: str
    said: Instruction


@dataclass(frozen=True)
class Replace:
    """A correction: `old` is cancelled and the new task takes its place."""

    old: Task
    planned: Planned
    description: str
    said: Instruction


@dataclass(frozen=True)
class Cancel:
    task: Task


@dataclass(frozen=True)
class CancelAll:
    pass


@dataclass(frozen=True)
class Pause:
    """Halt what runs and wait for what to do instead; halted even if nothing ran when `anyway`."""

    anyway: bool


@dataclass(frozen=True)
class Resume:
    """Go on with the paused task, replying `done`, or `otherwise` when nothing was paused."""

    done: str
    otherwise: str


@dataclass(frozen=True)
class Stopped:
    """What "stop" dropped (the parts under way or waiting) and when: what "keep going" may go on with."""

    parts: tuple[Part, ...]
    time: float


@dataclass(frozen=True)
class Related:
    """A place picked by how it lay from the robot, and the pose it was picked from (x, y, heading): what
    "No, on your right." and "the second one" correct."""

    relation: Relation
    pose: tuple[float, float, float]
    chosen: str


@dataclass(frozen=True)
class Unhalt:
    pass


@dataclass(frozen=True)
class GoOn:
    """The halted task goes on, without a word more: what was said was taken and changed only tasks waiting."""


@dataclass(frozen=True)
class Ask:
    """The question waiting for its answer from now on (None: none)."""

    question: Problem | None


@dataclass(frozen=True)
class Record:
    """The parts of the last task from now on: the first `keep` parts, then the tasks submitted (or replaced)
    by this decision, in order."""

    keep: int


@dataclass(frozen=True)
class Learn:
    """Keep a script learnt (or forget one) and save it; `reply`, with what saving says."""

    script: Script | None
    forget: str | None
    reply: str


@dataclass(frozen=True)
class Teaching:
    """The lesson from now on (None: nothing is being taught); `taught`: what a lesson just ended names."""

    lesson: Lesson | None
    taught: Instruction | None = None


@dataclass(frozen=True)
class Rehear:
    """Understand `text` again, now that what was learnt has changed the words (a lesson ended by its use)."""

    text: str


@dataclass(frozen=True)
class Ended:
    """A lesson just ended (`phrase`: what it teaches): an ending said after it is answered that it is learnt."""

    phrase: str


@dataclass(frozen=True)
class Confirming:
    """A yes-or-no question asked before replacing what the robot knows: what a yes does, what a no says."""

    then: tuple[Command, ...]
    otherwise: str


@dataclass(frozen=True)
class Confirm:
    """The yes-or-no question waiting for its answer from now on (None: none)."""

    confirming: Confirming | None


@dataclass(frozen=True)
class Shown:
    """Teaching while doing: the steps shown from now on are the first `keep`, then the tasks submitted (or
    replaced) by this decision, in order; the last of them is the last task asked for (what a correction
    reaches)."""

    keep: int


@dataclass(frozen=True)
class Undo:
    """A task that puts back what steps taken back did (`planned`'s goal, planned when it starts): done
    before what comes after it, but no part of what was asked."""

    planned: Planned
    description: str


@dataclass(frozen=True)
class LearnMeal:
    """'Meal number four is soda, grapes and milk.': a new goal state named in words, saved."""

    number: str
    foods: tuple[str, ...]  # symbols


Command = (Reply | Emit | Note | Submit | Replace | Cancel | CancelAll | Stopped | Related | Pause | Resume | Unhalt
           | GoOn | Ask | Record | Learn | LearnMeal | Teaching | Confirm | Shown | Undo | Rehear | Ended)


_MOTIONS = ("turn", "drive", "driveHeading", "face")  # what "the other way" may reverse


def after(conversation: Conversation, keep: int, submitted: list[Part]) -> Conversation:
    """The conversation once a Record is applied."""
    motions = [p.said for p in submitted if p.said.action in _MOTIONS]
    return replace(conversation, parts=conversation.parts[:keep] + tuple(submitted), taught=None, ended=None,
                   stopped=(), motion=motions[-1] if motions else conversation.motion)


def shown_after(conversation: Conversation, keep: int, submitted: list[Part]) -> Conversation:
    """The conversation once a Shown is applied."""
    shown = conversation.shown[:keep] + tuple(submitted)
    return replace(conversation, shown=shown, parts=shown[-1:])


def with_lesson(conversation: Conversation, lesson: Lesson | None) -> Conversation:
    """The conversation once a Teaching is applied: the steps shown belong to the lesson they were shown for."""
    same = lesson is not None and conversation.lesson is not None
    return replace(conversation, lesson=lesson, shown=conversation.shown if same else ())
