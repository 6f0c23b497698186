"""Fast Downward as a second planner: the task written as PDDL to a temporary directory, FD run as a process,
its plan read back into the robot's ground actions.

FD comes from the optional extra `fd` (`pip install -e '.[fd]'`: the `up-fast-downward` wheel, which ships
FD's driver, translator and a built search binary), or from the FAST_DOWNWARD environment variable: the path
of a `fast-downward.py` driver or of an executable that takes the driver's arguments.
"""
from __future__ import annotations

import importlib.util
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from planner.actions import ActionSchema
from planner.belt import Belt
from planner.pddl import Names, PddlTask, export
from planner.strips import Check, Fact, Goal, GroundAction, Stopped, in_order

# Optimal (A* with LM-cut), as doinstead's own planner is on small tasks; "lama-first" is FD's fast satisficing one.
OPTIMAL = "astar(lmcut())"
SATISFICING = "lama-first"
# LM-cut does not take conditional effects (nextPlate(): what is on the plate goes, its bin brings another):
# A* with h^max is optimal as well and does.
OPTIMAL_CONDITIONAL = "astar(hmax())"

# FD's exit codes for "there is no plan" (translate or search proved it) — not failures.
_UNSOLVABLE = {10, 11, 12}


class FDError(RuntimeError):
    """Fast Downward is not installed, failed, or ran out of time."""


def driver() -> list[str] | None:
    """The command that runs Fast Downward's driver, or None when FD is not installed. The wheel is found
    without importing it (its package imports unified_planning, which the driver does not need)."""
    given = os.environ.get("FAST_DOWNWARD")
    if given:
        return [sys.executable, given] if given.endswith(".py") else [given]
    spec = importlib.util.find_spec("up_fast_downward")
    if spec is not None and spec.submodule_search_locations:
        for root in spec.submodule_search_locations:
            script = Path(root) / "downward" / "fast-downward.py"
            if script.is_file():
                return [sys.executable, str(script)]
    found = shutil.which("fast-downward") or shutil.which("fast-downward.py")
    return [found] if found else None


def available() -> bool:
    return driver() is not None


def run(domain: Path, problem: Path, search: str = OPTIMAL, timeout: float | None = 300.0, check: Check | None = None,
        workdir: Path | None = None) -> list[tuple[str, ...]] | None:
    """Run FD on PDDL files: the plan's steps as words ('goto', 'beta_desk'), or None when FD proves there is
    none. `search`: an alias ('lama-first', 'seq-opt-lmcut') or a search string ('astar(lmcut())')."""
    command = driver()
    if command is None:
        raise FDError("Fast Downward is not installed (pip install 'doinstead[fd]', or set FAST_DOWNWARD)")
    work = Path(workdir) if workdir is not None else domain.parent
    plan_file = work / "sas_plan"
    plan_file.unlink(missing_ok=True)
    how = ["--alias", search] if "(" not in search else []
    args = [*command, *how, "--plan-file", str(plan_file), str(domain), str(problem)]
    if not how:
        args += ["--search", search]
    done = _finish(args, work, timeout, check)
    if done.returncode in _UNSOLVABLE:
        return None
    if done.returncode != 0 or not plan_file.is_file():
        tail = (done.stderr or done.stdout).strip().splitlines()[-5:]
        raise FDError(f"Fast Downward failed (exit {done.returncode}): " + " | ".join(tail))
    return read_plan_file(plan_file)


def _finish(args: list[str], work: Path, timeout: float | None, check: Check | None) -> subprocess.CompletedProcess[str]:
    """Run FD to its end, or until `check` says to stop (Stopped), or the timeout (FDError)."""
    # A session of its own: FD's driver runs the translator and the search as its children, which hold the
    # pipes open, so stopping it means killing the whole group.
    with subprocess.Popen(args, cwd=work, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                          start_new_session=True) as proc:
        start = time.monotonic()
        while True:
            try:
                out, err = proc.communicate(timeout=0.05 if check is not None else timeout)
                return subprocess.CompletedProcess(args, proc.returncode, out, err)
            except subprocess.TimeoutExpired:
                stop = check is not None and check()
                late = timeout is not None and time.monotonic() - start > timeout
                if stop or late or check is None:
                    _kill_group(proc)
                    proc.communicate()
                    if stop:
                        raise Stopped from None
                    raise FDError(f"Fast Downward found no plan in {timeout:g} s") from None


def _kill_group(proc: subprocess.Popen[str]) -> None:
    try:
        os.killpg(proc.pid, signal.SIGKILL)
    except ProcessLookupError:  # it ended meanwhile
        pass


def read_plan_file(path: Path) -> list[tuple[str, ...]]:
    """'(goto beta_desk)' lines, comments (the cost) left out."""
    steps = []
    for line in path.read_text(encoding="utf-8").splitlines():
        line = line.split(";", 1)[0].strip()
        if line:
            steps.append(tuple(line.strip("()").split()))
    return steps


def solve_pddl(task: PddlTask, objects: dict[str, list[str]], state: frozenset[Fact] | None = None,
               search: str = OPTIMAL, timeout: float | None = 300.0, check: Check | None = None,
               ) -> list[GroundAction] | None:
    """Solve an exported task with FD: the plan as the robot's ground actions (checked from `state`)."""
    if search == OPTIMAL and "(when " in task.domain:
        search = OPTIMAL_CONDITIONAL
    with tempfile.TemporaryDirectory(prefix="doinstead-fd-") as tmp:
        domain, problem = task.write(tmp)
        steps = run(domain, problem, search, timeout, check=check)
    return None if steps is None else task.read_plan(steps, objects, state)


def solve_with_fd(state: frozenset[Fact], goal: Goal, actions: list[GroundAction], *,
                  schemas: list[ActionSchema] | None = None, objects: dict[str, list[str]] | None = None,
                  search: str = OPTIMAL, timeout: float | None = 300.0,
                  check: Check | None = None, belt: Belt | None = None) -> list[GroundAction] | None:
    """`planner.strips.plan` with FD: a plan from state to goal of the given ground actions, or None if there
    is none. A goal with an order is planned fact by fact, as `plan` does. With the schemas and objects the
    actions were ground from, FD is given the lifted domain (its own grounding is much faster than reading
    every ground action); without, each ground action is a PDDL action of its own."""
    if goal.order:
        return in_order(state, goal, lambda s, part: solve_with_fd(s, part, actions, schemas=schemas, objects=objects,
                                                                    search=search, timeout=timeout, check=check,
                                                                    belt=belt))
    if goal.satisfied(state):
        return []
    if schemas is not None and objects is not None:
        # the steps read back are equal to the ground actions `ActionSchema.ground` makes of the schemas
        return solve_pddl(export(schemas, objects, state, goal, belt=belt), objects, state, search, timeout, check)
    ground = ground_task(state, goal, actions)
    with tempfile.TemporaryDirectory(prefix="doinstead-fd-") as tmp:
        domain, problem = ground.write(tmp)
        plan = run(domain, problem, search, timeout, check=check)
    if plan is None:
        return None
    return [actions[int(words[0].lower().rsplit("-", 1)[1])] for words in plan]


def ground_task(state: frozenset[Fact], goal: Goal, actions: list[GroundAction]) -> PddlTask:
    """The task as PDDL whose actions are the ground actions themselves, without parameters: action i is
    named 'a-i' after its primitive ('goTo-beta_desk-7'); every name is a constant."""
    name = Names()  # the same renaming of names that are not PDDL's
    arity: dict[str, int] = {}
    for f in {*state, *goal.holds, *goal.absent, *(x for a in actions for x in (*a.pre, *a.add, *a.delete))}:
        arity.setdefault(f[0], len(f) - 1)
    constants = sorted({w for f in {*state, *goal.holds, *goal.absent,
                                    *(x for a in actions for x in (*a.pre, *a.add, *a.delete))} for w in f[1:]})

    def atom(f: Fact) -> str:
        return "(" + " ".join([f[0], *(name(w) for w in f[1:])]) + ")"

    lines = ["; doinstead's ground actions, each an action without parameters", "(define (domain doinstead-ground)",
             "  (:requirements :strips)"]
    if constants:
        lines.append("  (:constants " + " ".join(name(c) for c in constants) + ")")
    lines.append("  (:predicates " + " ".join("(" + " ".join([p, *(f"?a{i}" for i in range(n))]) + ")"
                                              for p, n in sorted(arity.items())) + ")")
    for i, a in enumerate(actions):
        label = "-".join([a.name, *(name(x) for x in a.args)]) + f"-{i}"
        pre = " ".join(atom(f) for f in sorted(a.pre))
        eff = " ".join([*(atom(f) for f in sorted(a.add)), *(f"(not {atom(f)})" for f in sorted(a.delete - a.add))])
        lines.append(f"  (:action {label} :parameters () :precondition (and {pre}) :effect (and {eff}))")
    lines.append(")")
    goal_parts = [atom(f) for f in sorted(goal.holds)] + [f"(not {atom(f)})" for f in sorted(goal.absent)]
    problem = ["(define (problem doinstead-task) (:domain doinstead-ground)"]
    if goal.absent:
        problem.append("  (:requirements :negative-preconditions)")
    problem.append("  (:init " + " ".join(atom(f) for f in sorted(state)) + ")")
    problem.append("  (:goal (and " + " ".join(goal_parts) + ")))")
    return PddlTask("\n".join(lines) + "\n", "\n".join(problem) + "\n", name.back())

