"""`:pddl DIR` and `doinstead pddl`: the session's current task written as PDDL domain and problem files."""
from __future__ import annotations

import sys
from pathlib import Path
from typing import TYPE_CHECKING

from planner.belt import RECORD
from planner.actions import ground_all
from planner.library import schemas_for
from planner.pddl import PddlError, PddlTask, export, merged_goal, unreachable
from planner.strips import Goal, GroundAction, plan
from repl.world_language import objects_by_type

if TYPE_CHECKING:
    from planner.goal_manager import Task
    from repl.session import Session


def current_task(session: Session) -> Task | None:
    """The task under way, or else the first one waiting."""
    goals = session.goals
    return goals.current if goals.current is not None else (goals.queue[0] if goals.queue else None)


def task_goal(task: Task) -> Goal:
    """What is left of the task for a planner: its goal, with the undo a correction left it while that is
    not done (doinstead plans the undo first, then the goal from the state the undo leaves)."""
    return merged_goal(task.goal, task.undo_goal)


def session_pddl(session: Session, strips: bool = False) -> tuple[PddlTask, Task]:
    """The current task as PDDL, from the facts observed now; PddlError says why it cannot be written."""
    task = current_task(session)
    if task is None:
        raise PddlError("there is no task to write: say an instruction first")
    goal = task_goal(task)
    if not (goal.holds or goal.absent):
        raise PddlError(f"'{task.description}' has no goal state to write: it is done when its steps are")
    schemas = schemas_for(session.world.primitives())
    state = frozenset(f for f in session.facts() if f[0] not in RECORD)  # the belt's record plans nothing
    belt = session.goals.domain.belt if session.goals.domain is not None else None
    missing = unreachable(goal, state, schemas, sent=belt is not None)
    if missing:
        raise PddlError(f"no action reaches {' '.join('(' + ' '.join(f) + ')' for f in missing)}: "
                        f"'{task.description}' is made of given steps, not planned")
    description = task.description
    if task.undo_goal is not None:
        description += f", after undoing what the corrected task did ({task.undo_goal})"
    if task.fixed:
        description += "; doinstead does it with given steps (a script), the goal says what they achieve"
    pddl = export(schemas, objects_by_type(session.world.spec), state, goal, world=session.world_name,
                  description=description, strips=strips, belt=belt)
    return pddl, task


def remaining(task: Task) -> list[GroundAction]:
    """doinstead's own plan for what is left of the task (the undo first, when there is one)."""
    return task.plan[task.index:]


def write(session: Session, directory: str, strips: bool = False) -> str:
    """`:pddl DIR`: write domain.pddl and problem.pddl in a directory that exists (a meta-command makes none);
    returns what to tell the person."""
    if not directory.strip():
        return "Usage: :pddl DIR (a directory to write domain.pddl and problem.pddl in)"
    try:
        there = Path(directory).is_dir()
    except (OSError, ValueError):  # a name too long for the system
        there = False
    if not there:
        said = directory if len(directory) <= 80 else directory[:77] + "..."
        return f"Nothing written: there is no directory {said!r}."
    try:
        pddl, task = session_pddl(session, strips)
        domain, problem = pddl.write(directory)
    except (PddlError, OSError, ValueError) as err:
        return f"Nothing written: {err}."
    return f"Wrote {domain} and {problem}: {task.description} (doinstead's plan from here: {_steps(remaining(task))})."


def main(world: str, instruction: str, out: str | Path, strips: bool = False, check: bool = False,
         search: str | None = None) -> int:
    """`doinstead pddl`: say the instruction to a fresh session of the world and write the task it adopted;
    `check`: solve the files with Fast Downward and compare its plan with doinstead's."""
    from repl.session import Session
    from sim2d import WorldError

    try:
        session = Session(world=world)
    except WorldError as err:
        print(f"doinstead: {err}", file=sys.stderr)
        return 2
    replies = session.say(instruction)
    if current_task(session) is None:
        print(f"doinstead: the robot adopted no task: {' '.join(replies) or '(no reply)'}", file=sys.stderr)
        return 1
    try:
        pddl, task = session_pddl(session, strips)
        domain, problem = pddl.write(out)
    except (PddlError, OSError) as err:
        print(f"doinstead: nothing written: {err}", file=sys.stderr)
        return 1
    ours = remaining(task)
    print(f"wrote {domain} and {problem}: {task.description}")
    print(f"doinstead's plan, {_steps(ours)}: {' → '.join(map(str, ours)) or '(nothing to do)'}")
    if task.fixed:  # a script's steps: what doinstead's planner makes of the same goal is the comparison
        actions = ground_all(schemas_for(session.world.primitives()), objects_by_type(session.world.spec))
        planned = plan(session.facts(), task_goal(task), actions)
        if planned is not None:
            print(f"doinstead's planner, for the same goal, {_steps(planned)}: {' → '.join(map(str, planned))}")
    if not check:
        return 0
    from planner import fd

    try:
        found = fd.solve_pddl(pddl, objects_by_type(session.world.spec), session.facts(), search or fd.OPTIMAL)
    except (fd.FDError, PddlError) as err:
        print(f"doinstead: {err}", file=sys.stderr)
        return 1
    if found is None:
        print("Fast Downward: no plan")
        return 1
    print(f"Fast Downward's plan, {_steps(found)}: {' → '.join(map(str, found)) or '(nothing to do)'}")
    return 0


def _steps(steps: list[GroundAction]) -> str:
    return f"{len(steps)} step" + ("" if len(steps) == 1 else "s")
