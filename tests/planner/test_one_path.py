"""One path for a correction (issue 22, item 3): the undo a correction needs is planned once, with the
instruction, and the goal manager carries out exactly that; only when the world has moved on before the task
starts is it planned again, from there, by the same function; a task's specification cannot change."""
from __future__ import annotations

import dataclasses

import pytest

import planner.goal_manager
import planner.tasking
from planner.course import Course, Planned, plan_course
from planner.goal_manager import GoalManager
from planner.strips import Goal, GroundAction
from planner.task import Task
from repl.session import Session

MEAL_ONE = {"cereal", "milk", "peaches"}


def counted(monkeypatch: pytest.MonkeyPatch) -> list[tuple[frozenset, Course]]:
    """Every call of the planning function of a course, from planning an instruction or from the goal manager:
    the state it planned from and what it returned."""
    calls: list[tuple[frozenset, Course]] = []

    def counting(state, *args, **kwargs):  # type: ignore[no-untyped-def]
        found = plan_course(state, *args, **kwargs)
        calls.append((state, found))
        return found

    monkeypatch.setattr(planner.tasking, "plan_course", counting)
    monkeypatch.setattr(planner.goal_manager, "plan_course", counting)
    return calls


def started_after(s: Session, start: int) -> list[str]:
    return [e.text for e in s.log[start:] if e.kind == "started"]


def on_plate(s: Session) -> set[str]:
    return {f[1] for f in s.facts() if f[0] == "on" and f[2] == "plate"}


def test_a_correction_is_planned_once_and_carried_out_as_planned(monkeypatch: pytest.MonkeyPatch) -> None:
    s = Session("kitchen")
    assert s.say("Deliver meal number three.") == ["OK."]
    s.advance(12.0)  # the soda is on the plate
    calls = counted(monkeypatch)
    start = len(s.log)
    assert s.say("Actually, deliver meal number one.") == ["OK.", "First I'll put the soda back."]
    assert len(calls) == 1  # when it was said; starting the task planned nothing again
    (state, course), = calls
    assert str(course.undo_goal) == "(on soda soda_bin) and not (on soda plate)" and course.steps is not None
    task = s.goals.current
    assert task is not None and task.plan == list(course.steps) and task.undo == course.undo == 4
    assert task.undo_goal == course.undo_goal and task.start_facts == state
    assert s.run_until_idle(240.0)
    assert len(calls) == 1
    assert started_after(s, start) == [str(step) for step in course.steps]  # exactly the steps planned
    assert on_plate(s) == MEAL_ONE and s.holds(("on", "soda", "soda_bin"))


def test_a_correction_the_world_has_moved_on_from_is_planned_again_from_there(monkeypatch: pytest.MonkeyPatch) -> None:
    """Planned while the soda was on the plate; by the time it starts the robot holds the fries too. It is
    planned again from that state, and undoes both, and nothing else (the chicken was never touched)."""
    s = Session("kitchen")
    s.say("Deliver meal number three.")
    s.advance(12.0)
    calls = counted(monkeypatch)
    replace = s.goals.replace

    def late(*args, **kwargs):  # type: ignore[no-untyped-def]
        s.advance(4.0)  # the old task goes on meanwhile: the robot takes the fries
        return replace(*args, **kwargs)

    monkeypatch.setattr(s.goals, "replace", late)
    replies = s.say("Actually, deliver meal number one.")
    assert replies[0] == "OK."
    assert len(calls) == 2  # when it was said, and again when it started, from the state then
    (said_state, said), (start_state, started) = calls
    assert said_state != start_state and s.goals.current is not None
    assert s.goals.current.start_facts == start_state
    assert str(said.undo_goal) == "(on soda soda_bin) and not (on soda plate)"
    assert str(started.undo_goal) == ("(on fries fries_bin) and (on soda soda_bin) and not (holding robot fries)"
                                      " and not (on soda plate)")
    assert s.goals.current.plan == list(started.steps or ())
    assert s.run_until_idle(240.0)
    assert on_plate(s) == MEAL_ONE
    assert s.holds(("on", "soda", "soda_bin")) and s.holds(("on", "fries", "fries_bin"))
    assert s.holds(("on", "chicken", "chicken_bin"))


def test_what_a_task_was_asked_for_cannot_be_changed() -> None:
    s = Session("office")
    assert s.say("Go to the Beta desk.") == ["OK."]
    task = s.goals.current
    assert task is not None and task.description == "go to the Beta desk" and task.said is not None
    with pytest.raises(dataclasses.FrozenInstanceError):
        task.spec.goal = Goal()  # type: ignore[misc]
    with pytest.raises(dataclasses.FrozenInstanceError):
        task.spec.planned.course = None  # type: ignore[misc]
    with pytest.raises(AttributeError):
        task.description = "go to the Alpha desk"  # type: ignore[misc]
    with pytest.raises(dataclasses.FrozenInstanceError):
        task.progress = task.progress  # type: ignore[misc]
    s.advance(2.0)
    assert task.status == "under way" and task.index >= 0
    assert s.say("Actually, the Alpha desk.") == ["OK."]
    assert task.status == "cancelled" and task.description == "go to the Beta desk"
    assert s.goals.current is not None and s.goals.current.status == "under way"
    assert s.run_until_idle(60.0) and s.goals.current is None


class Instant:
    """A world whose primitives finish at once, as their model says: the goal manager's actuator."""

    def __init__(self, facts: set, actions: list[GroundAction]) -> None:
        self.facts, self.actions, self.status, self.failure = facts, actions, "idle", None

    def start(self, name: str, args: tuple[str, ...]) -> None:
        step = next(a for a in self.actions if a.name == name and a.call_args == args)
        self.facts -= step.delete
        self.facts |= step.add
        self.status = "succeeded"

    def halt(self) -> None:
        self.status = "idle"


def lamp_world() -> tuple[GoalManager, Instant, list[tuple[str, str]]]:
    """Lighting the lamp uses the last fuse; switching it off blows it. Opening the door needs the light."""
    def act(name: str, pre: set, add: set, delete: set) -> GroundAction:
        return GroundAction(name, (), frozenset(pre), frozenset(add), frozenset(delete))

    lit, off, fuse, door = ("lit", "lamp"), ("off", "lamp"), ("fuse", "box"), ("open", "door")
    actions = [act("light", {off, fuse}, {lit}, {off}), act("switchOff", {lit}, {off}, {lit, fuse}),
               act("openDoor", {lit}, {door}, set())]
    world = Instant({off, fuse}, actions)
    said: list[tuple[str, str]] = []
    gm = GoalManager(actions, world, lambda: frozenset(world.facts), lambda kind, text: said.append((kind, text)))
    return gm, world, said


def test_an_undo_after_which_the_goal_cannot_be_reached_is_given_up_and_said() -> None:
    gm, world, said = lamp_world()
    lit = Goal(frozenset({("lit", "lamp")}))
    old = gm.submit(Planned.goal_only(lit), "light the lamp")
    gm.tick()
    assert gm.idle() and old.status == "achieved"
    door = Goal(frozenset({("open", "door")}))
    course = plan_course(frozenset(world.facts), door, None, 0, old.standing(), gm)
    # Undoing the light (off, not lit) is possible, but blows the fuse: the door could not be opened after it.
    assert course.given_up == Goal(frozenset({("off", "lamp")}), frozenset({("lit", "lamp")}))
    assert course.undo_goal is None and [str(s) for s in course.steps or ()] == ["openDoor()"]
    planned = Planned(door, None, 0, course, frozenset(world.facts), old.standing())
    new = gm.replace(old, planned, "open the door")
    assert ("reply", "I cannot undo (off lamp) and not (lit lamp).") in said
    gm.tick()
    assert new.status == "achieved" and ("open", "door") in world.facts


def test_a_task_started_later_than_it_was_planned_is_planned_from_where_it_starts() -> None:
    """A goal planned in one state and started in another: its own plan is made again from the state it
    starts in, and the plan it was asked with is not followed."""
    gm, world, _ = lamp_world()
    door = Goal(frozenset({("open", "door")}))
    stale = Course((GroundAction("openDoor", ()),))  # right only once the lamp is lit
    task = gm.submit(Planned(door, None, 0, stale, frozenset({("lit", "lamp")})), "open the door")
    assert isinstance(task, Task) and [str(s) for s in task.plan] == ["light()", "openDoor()"]
    for _ in range(3):
        gm.tick()
    assert task.status == "achieved" and ("open", "door") in world.facts
