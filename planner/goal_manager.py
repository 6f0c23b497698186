"""The goal manager: the current goal, its plan and how far execution has got; adopt, queue, replace, cancel."""
from __future__ import annotations

import threading
from collections import deque
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Callable, Protocol

from nlu.semantics import Instruction
from planner.carried import again_as_is, carried, dropped
from planner.course import Course, Planned, plan_course
from planner.domain import Domain
from planner.monitor import Locate, Mismatch, Name, cap, compare, explain, help_request, watched
from planner.strips import Check, Fact, Goal, GroundAction, fact_str, plan
from planner.undo_words import NOTHING_UNDONE, nothing_undone, undo_said
from planner.belt import why_unreachable
from planner.task import Status, Task

__all__ = ["Actuator", "GoalManager", "Task"]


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
        self._carried: frozenset[Fact] = frozenset()  # held when the task began: a slip is told (planner/carried.py)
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
        kept: the same question comes again (a replan from a state seen before, the parts of a course)."""
        key = (state, goal)
        if key not in self._plans:
            if len(self._plans) >= 16:
                del self._plans[next(iter(self._plans))]
            if self.domain is not None and not self.domain.fits(state, goal):
                self._plans[key] = None  # more than the plate holds: no plan, without searching for one
            else:
                self._plans[key] = self.solver(state, goal, self._check) if self.solver is not None else \
                    plan(state, goal, self.domain.ground(state, goal) if self.domain is not None else self.actions,
                         self._check)
        found = self._plans[key]
        return None if found is None else list(found)

    def submit(self, planned: Planned, description: str, said: Instruction | None = None) -> Task:
        """A new instruction: started now when idle, otherwise done after what is under way."""
        task = Task.of(planned, description, said)
        if self.current is None:
            self._begin(task)
        else:
            self.queue.append(task)
            self.emit("queued", description)
        return task

    def replace(self, old: Task | None, planned: Planned, description: str, said: Instruction | None = None) -> Task:
        """A correction: the corrected task is cancelled (halting if it runs) and the new one takes its place.
        Every correction cancels and replans, even when the behaviour would not change (§3.3). The new task
        starts from what was planned for it, which undoes what the corrected task did, if it began."""
        task = Task.of(planned, description, said)
        if old is not None and old in self.queue:
            self.queue[self.queue.index(old)] = task
            self._end(old, "cancelled")
            self.emit("queued", description)
            return task
        if self.current is not None and (old is None or old is self.current):
            self._drop_current("cancelled")
            self.paused = False
        elif self.current is not None:
            self.queue.appendleft(task)
            return task
        if old is not None and old.start_facts is not None:
            task.progress.corrects = old.standing()
        self._begin(task)
        return task

    def pause(self) -> bool:
        """Halt the running step and wait: the person is about to say what to do instead. Returns whether
        anything was under way."""
        if self.current is None:
            return False
        if self.actuator.status == "running" and self.current.step is not None:
            self.actuator.halt()
            self.emit("halted", str(self.current.step))
        self.paused = True
        self.current.progress.status = "paused"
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
            self._end(task, "cancelled")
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
            self._end(t, "cancelled")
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
                else:
                    self._tell_dropped(task)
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
            self._tell_dropped(task)
            p = task.progress
            p.index += 1
            if p.undo_goal is not None and p.index >= p.undo:
                p.undo_goal = None  # the undo is done; a later replan is for the task's own goal
        self._advance(task)

    def _tell_dropped(self, task: Task) -> None:
        """A thing carried along slipped, and nothing the task does next needs it: say so, and go on."""
        lost = dropped(self._carried, task.plan, task.index, self.observe())
        if lost:
            self._carried -= lost
            for text in explain(Mismatch(lost=lost), self.name, self.locate):
                self.emit("reply", f"{text} I will still {task.description} without it.")
            self.emit("noticed", " ".join(fact_str(f) for f in sorted(lost)))

    def _notice(self, task: Task, mismatch: Mismatch, failure: str | None) -> None:
        """The world is not as the plan has it: say what happened, then try again from what is observed, or
        after MAX_REPLANS tries give up and ask for help."""
        said = explain(mismatch, self.name, self.locate)
        undoing = task.undo_goal is not None and task.index < task.undo
        retry = task.replans < self.MAX_REPLANS and (undoing or not task.fixed)
        if failure is not None and not retry and task.replans < self.MAX_REPLANS and again_as_is(task.step, mismatch):
            # given steps are not planned again, but a grasp that failed where the world is as planned is tried
            # again where it stands: a bounded number of times, then help is asked (below)
            self.emit("reply", f"{cap(failure)}; I will try again.")
            task.progress.replans += 1
            self._advance(task)
            return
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
            task.progress.replans += 1
            self.emit("replan", f"{task.description}: {reason}")
            self._begin(task)
            return
        self.emit("reply", f"I could not {task.description}: {reason}.")
        self._ask_for_help(task, mismatch)
        self._finish(task, "failed")

    def _ask_for_help(self, task: Task, mismatch: Mismatch) -> None:
        """After a fault it could not get past, say where the things the task is about are now; not after a
        plain failure, said already, where nothing was found amiss."""
        if mismatch or task.replans:
            asked = help_request(task.goal, task.plan, self.name, self.locate)
            if asked is not None:
                self.emit("reply", asked)

    def _begin(self, task: Task) -> None:
        """Start a task, or start it again (a replan, a resume): follow its course and its first step."""
        self.current = task
        p = task.progress
        p.status = "under way"
        first = p.start_facts is None
        if first:
            p.start_facts = self.observe()
            p.start_pose = self.pose() if self.pose is not None else None
        course = self._course(task, first)
        self._carried = carried(self.observe())
        if first and p.corrects is not None:
            for fact in sorted(course.irreversible):
                self.emit("reply", f"I cannot undo {fact_str(fact)}; I will go on with what I can.")
        self.emit("goal", f"{task.description}: {task.goal}")
        if course.steps is None:
            # The session checks feasibility before submitting, so this is a world that changed meanwhile.
            belt = self.domain.belt if self.domain is not None else None
            why = why_unreachable(task.goal.holds, p.start_facts, belt.plate, dict(belt.homes), self.name) \
                if belt is not None and p.start_facts is not None else None
            self.emit("reply", f"I cannot {task.description}: {why}." if why else f"I cannot {task.description} from here.")
            if task.replans:
                self._ask_for_help(task, Mismatch())
            self._finish(task, "failed")
            return
        self._adopt(task, course)
        self._advance(task)

    def _course(self, task: Task, first: bool) -> Course:
        """What was planned for the task when it was said, if the world is still as it was planned from; else
        its course planned again from here by the same planning function. A replan goes on with any undo
        not finished."""
        state, planned, p = self.observe(), task.spec.planned, task.progress
        if first and planned.course is not None and planned.fits(state, p.corrects):
            return planned.course
        return plan_course(state, task.goal, task.given, planned.given_undo, p.corrects if first else None, self,
                           undo=None if first else p.undo_goal)

    def _adopt(self, task: Task, course: Course) -> None:
        """Take the course's steps as the task's plan, saying what it undoes first."""
        p = task.progress
        wanted = course.undo_goal or course.given_up
        if wanted is not None:
            self.emit("undo-goal", str(wanted))
        if course.given_up is not None:
            self.emit("reply", f"I cannot undo {course.given_up}.")
        elif course.undo_goal is not None and course.undo_goal.absent and not p.replans:
            self.emit("reply", undo_said(course.undo_goal, self.name, bool(task.goal.holds or task.goal.absent)))
        elif nothing_undone(task.spec.said, course.undo_goal) and not p.replans:
            self.emit("reply", NOTHING_UNDONE)
        assert course.steps is not None
        p.plan, p.index, p.undo, p.undo_goal = list(course.steps), 0, course.undo, course.undo_goal
        if p.undo:
            self.emit("undo", " → ".join(map(str, p.plan[: p.undo])))
        self.emit("plan", " → ".join(map(str, p.plan[p.undo :])) if p.plan else "(nothing to do)")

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
                self._finish(task, "failed")
                return
            self.emit("started", str(step))
            return
        if task.goal.satisfied(self.observe()):
            self.emit("achieved", task.description)
            self._finish(task, "achieved")
        elif task.replans < self.MAX_REPLANS and not task.fixed:
            # The plan ran but the world disagrees with its predicted effects: plan again from what is observed.
            task.progress.replans += 1
            self.emit("replan", task.description)
            self._begin(task)
        else:
            self.emit("reply", f"I could not {task.description}.")
            self._finish(task, "failed")

    def _finish(self, task: Task, status: Status) -> None:
        """The current task has ended (achieved, or given up): on to the next."""
        task.progress.status = status
        self.current = None
        self._next_task()

    def _end(self, task: Task, why: Status) -> None:
        task.progress.status = why
        self.emit(why, task.description)

    def _drop_current(self, why: Status) -> None:
        task = self.current
        assert task is not None
        if self.actuator.status == "running" and task.step is not None:
            self.actuator.halt()
            self.emit("halted", str(task.step))
        self._end(task, why)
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
