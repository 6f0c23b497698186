"""The goal manager: the current goal, its plan and how far execution has got; adopt, queue, replace, cancel."""
from __future__ import annotations

import threading
from collections import deque
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from typing import Any, Callable, Protocol

from planner.domain import Domain
from planner.monitor import Locate, Mismatch, Name, cap, compare, explain, objects_of, watched
from planner.strips import Check, Fact, Goal, GroundAction, fact_str, plan
from planner.undo import undo_for


class Actuator(Protocol):
    """What the goal manager needs of a world: run one primitive at a time, interruptibly."""

    @property
    def status(self) -> str: ...  # "idle", "running", "succeeded", "failed"

    @property
    def failure(self) -> str | None: ...

    def start(self, action: str, args: tuple[str, ...]) -> None: ...

    def halt(self) -> None: ...


Emit = Callable[[str, str], None]
Solver = Callable[[frozenset[Fact], Goal, "Check | None"], "list[GroundAction] | None"]


@dataclass
class Task:
    """A goal the person asked for, with the plan chosen for it and the position reached."""

    goal: Goal
    description: str  # "go to the Beta desk"
    plan: list[GroundAction] = field(default_factory=list)  # the plan being carried out
    index: int = 0
    replans: int = 0
    given: list[GroundAction] | None = None  # steps given with the task (a script, a relative move): not planned
    undo: int = 0  # how many of the first steps of the plan undo what a cancelled task did
    start_facts: frozenset[Fact] | None = None  # the state when execution began
    start_pose: tuple[float, ...] | None = None  # where the robot stood then (x, y, heading): relative motion
    said: Any = None  # the instruction it was asked for by (an nlu Instruction): what "don't ..." names
    undo_goal: Goal | None = None  # what must be undone, from a cancelled task, until it has been
    prepared: Prepared | None = None  # the Planned it was asked with (planner/tasking.py): its first plan, made already

    @property
    def fixed(self) -> bool:
        return self.given is not None

    @property
    def step(self) -> GroundAction | None:
        return self.plan[self.index] if self.index < len(self.plan) else None


class GoalManager:
    """Holds the current task and a queue of later ones; drives the actuator one primitive at a time."""

    MAX_REPLANS = 2
    MONITOR_EVERY = 6  # physics steps between looks at what a running step relies on (10 a second)

    def __init__(self, actions: list[GroundAction] | Domain, actuator: Actuator, observe: Callable[[], frozenset[Fact]],
                 emit: Emit, pose: Callable[[], tuple[float, ...]] | None = None, name: Name | None = None,
                 locate: Locate | None = None, solver: Solver | None = None) -> None:
        self.solver = solver  # another planner (Fast Downward) in place of pyperplan: (state, goal) -> plan
        # A Domain grounds each problem over only what it involves; a list is planned over as it is.
        self.domain = actions if isinstance(actions, Domain) else None
        self.actions = [] if isinstance(actions, Domain) else actions
        self.name: Name = name or (lambda s: "the " + s.replace("_", " "))
        self.locate: Locate = locate or (lambda s: "somewhere I cannot say")
        self._watch: frozenset[Fact] = frozenset()  # what the running step and those after it rely on
        self._starting = False  # _next_task's loop is running
        self._ticks = 0
        self.pose = pose
        self.actuator = actuator
        self.observe = observe
        self.emit = emit
        self.current: Task | None = None
        self.queue: deque[Task] = deque()
        self.paused = False  # halted by "Wait." / a correction not understood, until resumed or replaced
        self._plans: dict[tuple[frozenset[Fact], Goal], list[GroundAction] | None] = {}  # plan's last answers
        # Set from another thread to stop the planning of what was just said (strips.Stopped is raised).
        self.interrupt = threading.Event()
        self._check: Check | None = None

    # -- what the session asks for -------------------------------------------------------------
    @contextmanager
    def interruptible(self) -> Iterator[None]:
        """Planning inside may be stopped by `interrupt` (whoever sets it clears it before the next utterance):
        the planning of an instruction as it is said. A task that starts later from the queue is planned to its
        end: it has been accepted already."""
        self._check = self.interrupt.is_set
        try:
            yield
        finally:
            self._check = None

    def plan(self, state: frozenset[Fact], goal: Goal) -> list[GroundAction] | None:
        """A plan from `state` to `goal` over the actions the problem involves. The last few answers are
        kept: the feasibility check and the start of the task that follows it ask the same questions."""
        key = (state, goal)
        if key not in self._plans:
            if len(self._plans) >= 16:
                del self._plans[next(iter(self._plans))]
            self._plans[key] = self.solver(state, goal, self._check) if self.solver is not None else \
                plan(state, goal, self.domain.ground(state, goal) if self.domain is not None else self.actions, self._check)
        found = self._plans[key]
        return None if found is None else list(found)

    def submit(self, planned: Prepared, description: str, said: Any = None) -> Task:
        """A new instruction: started now when idle, otherwise done after what is under way."""
        task = _task(planned, description, said)
        if self.current is None:
            self._begin(task)
        else:
            self.queue.append(task)
            self.emit("queued", description)
        return task

    def replace(self, old: Task | None, planned: Prepared, description: str, said: Any = None) -> Task:
        """A correction: the corrected task is cancelled (halting if it runs) and the new one takes its place.
        Every correction cancels and replans, even when the behaviour would not change (§3.3)."""
        task = _task(planned, description, said)
        if old is not None and old in self.queue:
            self.queue[self.queue.index(old)] = task
            self.emit("cancelled", old.description)
            self.emit("queued", description)
            return task
        if self.current is not None and (old is None or old is self.current):
            self._drop_current("cancelled")
            self.paused = False
        elif self.current is not None:
            self.queue.appendleft(task)
            return task
        if old is not None and old.start_facts is not None:
            self._plan_undo(old, task)
        self._begin(task)
        return task

    def _plan_undo(self, old: Task, task: Task) -> None:
        """What the cancelled task changed that the new one does not want becomes an undo goal (§3.6)."""
        undo = undo_for(old, self.observe(), task.goal)
        assert undo is not None
        for fact in sorted(undo.irreversible):
            self.emit("reply", f"I cannot undo {fact_str(fact)}; I will go on with what I can.")
        if undo.needed:
            task.undo_goal = undo.goal

    def pause(self) -> bool:
        """Halt the running step and wait: the person is about to say what to do instead. Returns whether
        anything was under way."""
        if self.current is None:
            return False
        if self.actuator.status == "running" and self.current.step is not None:
            self.actuator.halt()
            self.emit("halted", str(self.current.step))
        self.paused = True
        return True

    def resume(self) -> bool:
        """Go on with the paused task, planned again from where the robot is now."""
        if not self.paused:
            return False
        self.paused = False
        if self.current is not None:
            self._begin(self.current)  # its start state stays, so a later correction undoes all it did
        return True

    def cancel(self, task: Task) -> bool:
        """Drop one task ("never mind", "don't hit it"), whether it runs or waits. Returns whether it did either."""
        if task in self.queue:
            self.queue.remove(task)
            self.emit("cancelled", task.description)
            return True
        if task is self.current:
            self._drop_current("cancelled")
            self.paused = False
            self._next_task()
            return True
        return False

    def pending(self) -> list[Task]:
        """What is under way and what waits, in order."""
        return ([self.current] if self.current is not None else []) + list(self.queue)

    def cancel_all(self) -> bool:
        """'Stop': halt now and drop every goal. Returns whether anything was under way."""
        self.paused = False
        busy = self.current is not None or bool(self.queue)
        for t in self.queue:
            self.emit("cancelled", t.description)
        self.queue.clear()
        if self.current is not None:
            self._drop_current("cancelled")
        return busy

    def running(self) -> GroundAction | None:
        if self.current is None or self.actuator.status != "running":
            return None
        return self.current.step

    def idle(self) -> bool:
        return self.current is None and not self.queue

    # -- execution -----------------------------------------------------------------------------
    def tick(self) -> None:
        """Called after every physics step: watch the running primitive, notice a finished one and start
        the next. A step that failed, or whose world is not as the plan predicted, is noticed, said and
        planned again from what is observed."""
        task = self.current
        if task is None or self.paused:
            return
        if self.actuator.status == "running":
            self._ticks += 1
            if self._watch and self._ticks % self.MONITOR_EVERY == 0:
                mismatch = compare(self._watch, frozenset(), self.observe())
                if mismatch:
                    self._notice(task, mismatch, None)
            return
        step = task.step
        if self.actuator.status == "failed" and step is not None:
            self.emit("failed", f"{step}: {self.actuator.failure}")
            self._notice(task, compare(self._watch, frozenset(), self.observe()), self.actuator.failure)
            return
        if self.actuator.status == "succeeded" and step is not None:
            self.emit("finished", str(step))
            mismatch = compare(self._watch, step.add, self.observe())
            if mismatch:
                self._notice(task, mismatch, None)
                return
            task.index += 1
            if task.undo_goal is not None and task.index >= task.undo:
                task.undo_goal = None  # the undo is done; a later replan is for the task's own goal
        self._advance(task)

    def _notice(self, task: Task, mismatch: Mismatch, failure: str | None) -> None:
        """The world is not as the plan has it: say what happened, then try again from what is observed, or
        after MAX_REPLANS tries give up and ask for help."""
        said = explain(mismatch, self.name, self.locate)
        undoing = task.undo_goal is not None and task.index < task.undo
        retry = task.replans < self.MAX_REPLANS and (undoing or not task.fixed)
        if not said and failure is not None and retry:
            said = [f"{cap(failure)}; I will try again."]  # what went wrong, even when the world looks as planned
        for text in said:
            self.emit("reply", text)
        if mismatch:
            self.emit("noticed", " ".join(fact_str(f) for f in sorted(mismatch.lost | mismatch.missing)))
        step = task.step
        if self.actuator.status == "running" and step is not None:
            self.actuator.halt()
            self.emit("halted", str(step))
        reason = failure or (said[0].rstrip(".") if said else "the world is not as I expected")
        if retry:
            # Plans are made from a snapshot (a halted robot may still be coasting): plan again from
            # what is observed now, keeping any undo that was not finished.
            task.replans += 1
            self.emit("replan", f"{task.description}: {reason}")
            self._begin(task)
            return
        self.emit("reply", f"I could not {task.description}: {reason}.")
        self._ask_for_help(task, mismatch)
        self.current = None
        self._next_task()

    def _ask_for_help(self, task: Task, mismatch: Mismatch) -> None:
        """After a fault it could not get past, say where the things the task is about are now."""
        objects = objects_of(task.goal, task.plan)
        if not objects or (not mismatch and task.replans == 0):
            return  # nothing to point at, or a plain failure said already: nothing was found amiss
        where = [(obj, self.locate(obj)) for obj in objects]
        said = [f"{cap(self.name(obj))} is {at}." if at is not None else f"I cannot find {self.name(obj)}."
                for obj, at in where]
        self.emit("reply", " ".join([*said, "Can you help me?"]))

    def _begin(self, task: Task) -> None:
        self.current = task
        if task.start_facts is None:
            task.start_facts = self.observe()
            task.start_pose = self.pose() if self.pose is not None else None
        self.emit("goal", f"{task.description}: {task.goal}")
        found = self._prepared(task)
        if found is None:
            found = self._with_undo(task) if task.undo_goal is not None else self._own_plan(task)
        if found is None:
            # The session checks feasibility before submitting, so this is a world that changed meanwhile.
            self.emit("reply", f"I cannot {task.description} from here.")
            if task.replans:
                self._ask_for_help(task, Mismatch())
            self.current = None
            self._next_task()
            return
        task.plan, task.index = found, 0
        if task.undo:
            self.emit("undo", " → ".join(map(str, found[: task.undo])))
        self.emit("plan", " → ".join(map(str, found[task.undo :])) if found else "(nothing to do)")
        self._advance(task)

    def _prepared(self, task: Task) -> list[GroundAction] | None:
        """The plan the task was asked with, when the world is still as it was planned from and it undoes
        what there is to undo; used once: a replan plans afresh."""
        planned, task.prepared = task.prepared, None
        if planned is None or planned.steps is None or planned.undo_goal != task.undo_goal \
                or planned.state != self.observe():
            return None
        if task.undo_goal is not None:
            self.emit("undo-goal", str(task.undo_goal))
            self._say_undo(task)
            task.undo = planned.undo
        return list(planned.steps)

    def _say_undo(self, task: Task) -> None:
        assert task.undo_goal is not None
        if task.undo_goal.absent and not task.replans:
            undone = " and ".join(f"not {fact_str(f)}" for f in sorted(task.undo_goal.absent))
            self.emit("reply", f"First I must undo what I did: {undone}.")

    def _own_plan(self, task: Task) -> list[GroundAction] | None:
        return list(task.given) if task.given is not None else self.plan(self.observe(), task.goal)

    def _with_undo(self, task: Task) -> list[GroundAction] | None:
        """The undo steps first, then the task's own plan from the state the undo leaves."""
        assert task.undo_goal is not None
        state = self.observe()
        undo = self.plan(state, task.undo_goal)
        self.emit("undo-goal", str(task.undo_goal))
        if undo is None:
            self.emit("reply", f"I cannot undo {task.undo_goal}.")
            task.undo_goal, task.undo = None, 0
            return self._own_plan(task)
        self._say_undo(task)
        for step in undo:
            state = step.apply(state)
        rest = list(task.given) if task.given is not None else self.plan(state, task.goal)
        if rest is None:
            return None
        task.undo = len(undo)
        return undo + rest

    def _advance(self, task: Task) -> None:
        step = task.step
        if step is not None:
            self._watch = watched(task.plan, task.index, task.goal, self.observe())
            self._ticks = 0
            try:
                self.actuator.start(step.name, step.call_args)
            except ValueError as err:  # the world refuses the step itself (a hand-edited script, say)
                self.emit("failed", f"{step}: {err}")
                self.emit("reply", f"I could not {task.description}: {err}.")
                self.current = None
                self._next_task()
                return
            self.emit("started", str(step))
            return
        if task.goal.satisfied(self.observe()):
            self.emit("achieved", task.description)
            self.current = None
            self._next_task()
        elif task.replans < self.MAX_REPLANS and not task.fixed:
            # The plan ran but the world disagrees with its predicted effects: plan again from what is observed.
            task.replans += 1
            self.emit("replan", task.description)
            self._begin(task)
        else:
            self.emit("reply", f"I could not {task.description}.")
            self.current = None
            self._next_task()

    def _drop_current(self, why: str) -> None:
        task = self.current
        assert task is not None
        if self.actuator.status == "running" and task.step is not None:
            self.actuator.halt()
            self.emit("halted", str(task.step))
        self.emit(why, task.description)
        self.current = None

    def _next_task(self) -> None:
        """Begin the next waiting task. A loop, not recursion: a task already achieved ends at once and the one
        after it begins, so a long queue of them must not grow the stack."""
        if self._starting:
            return  # the loop below, further up the stack, goes on with the queue
        self._starting = True
        try:
            while self.current is None and self.queue:
                self._begin(self.queue.popleft())
        finally:
            self._starting = False


class Prepared(Protocol):
    """What the goal manager takes a task with: planner/tasking.py's Planned (read only)."""

    @property
    def goal(self) -> Goal: ...

    @property
    def given(self) -> tuple[GroundAction, ...] | None: ...  # fixed steps (a script, a move); None: planned

    @property
    def given_undo(self) -> int: ...

    @property
    def steps(self) -> tuple[GroundAction, ...] | None: ...  # the first plan, undo first; None: plan at start

    @property
    def undo(self) -> int: ...

    @property
    def undo_goal(self) -> Goal | None: ...

    @property
    def state(self) -> frozenset[Fact]: ...  # what `steps` was planned from


def _task(planned: Prepared, description: str, said: Any) -> Task:
    given = list(planned.given) if planned.given is not None else None
    return Task(planned.goal, description, given=given, undo=planned.given_undo if given is not None else 0,
                said=said, prepared=planned)
