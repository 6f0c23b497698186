"""STRIPS tasks built in code and solved by pyperplan, with negative goals compiled away."""
from __future__ import annotations

import logging
from collections import deque
from dataclasses import dataclass
from typing import Any, Callable

from pyperplan.heuristics.lm_cut import LmCutHeuristic
from pyperplan.heuristics.relaxation import hFFHeuristic
from pyperplan.search.a_star import astar_search, greedy_best_first_search
from pyperplan.task import Operator, Task

Fact = tuple[str, ...]

# pyperplan logs every search to the root logger; keep the root quiet.
logging.getLogger().setLevel(logging.WARNING)


def fact_str(f: Fact) -> str:
    return "(" + " ".join(f) + ")"


def parse_fact(text: str) -> Fact:
    """'(at robot alpha_desk)' -> ('at', 'robot', 'alpha_desk')."""
    return tuple(text.strip().strip("()").split())


@dataclass(frozen=True)
class GroundAction:
    """A primitive with all arguments bound: what it needs, adds and deletes."""

    name: str
    args: tuple[str, ...]
    pre: frozenset[Fact] = frozenset()
    add: frozenset[Fact] = frozenset()
    delete: frozenset[Fact] = frozenset()
    reversible: bool = True
    call: tuple[str, ...] | None = None  # the primitive's own arguments, when the schema needs more

    @property
    def call_args(self) -> tuple[str, ...]:
        return self.args if self.call is None else self.call

    def __str__(self) -> str:
        return f"{self.name}({','.join(self.call_args)})"

    def applicable(self, state: frozenset[Fact]) -> bool:
        return self.pre <= state

    def apply(self, state: frozenset[Fact]) -> frozenset[Fact]:
        return (state - self.delete) | self.add


@dataclass(frozen=True)
class Goal:
    """Facts that must hold and facts that must not."""

    holds: frozenset[Fact] = frozenset()
    absent: frozenset[Fact] = frozenset()
    # An order to reach the facts in ("soda, fries and chicken": the soda first); planning follows it.
    order: tuple[Fact, ...] = ()

    def satisfied(self, state: frozenset[Fact]) -> bool:
        return self.holds <= state and not (self.absent & state)

    def __str__(self) -> str:
        parts = [fact_str(f) for f in sorted(self.holds)]
        parts += [f"not {fact_str(f)}" for f in sorted(self.absent)]
        return " and ".join(parts) if parts else "(nothing)"


def _negated(f: Fact) -> Fact:
    return ("not-" + f[0], *f[1:])


def reachable(state: frozenset[Fact], actions: list[GroundAction]) -> frozenset[Fact]:
    """Every fact some plan could make true, ignoring deletes: a cheap test for hopeless goals."""
    reached = set(state)
    changed = True
    while changed:
        changed = False
        for a in actions:
            if a.pre <= reached and not a.add <= reached:
                reached |= a.add
                changed = True
    return frozenset(reached)


def relevant(state: frozenset[Fact], goals: frozenset[Fact], actions: list[GroundAction]) -> list[GroundAction]:
    """Only actions that can happen from this state (relaxed reachability) and that could help towards
    the goals (backward relevance): pyperplan's search slows with every operator it is given."""
    reached = reachable(state, actions)
    possible = [a for a in actions if a.pre <= reached]
    wanted = set(goals)
    keep: set[int] = set()
    changed = True
    while changed:
        changed = False
        for i, a in enumerate(possible):
            if i not in keep and (a.add & wanted or a.delete & wanted):
                keep.add(i)
                wanted |= a.pre
                changed = True
    return [a for i, a in enumerate(possible) if i in keep]


# Up to this many operators the plan is optimal: breadth-first while the states stay few (most problems, once
# grounded over what they involve: a food to the plate is a few thousand states), else A* with LM-cut, whose
# heuristic costs a millisecond a state in Python; beyond, greedy best-first with hFF.
OPTIMAL_UP_TO = 150
BFS_STATES = 20_000
_TOO_BIG: Any = object()


class Stopped(Exception):
    """Planning was stopped from outside (the person said something else meanwhile)."""


Check = Callable[[], bool]  # whether to stop planning now; asked every few hundred states


class _Stoppable:
    """A pyperplan heuristic that stops the search when asked: the search calls it once per state."""

    def __init__(self, heuristic: Any, check: Check) -> None:
        self.heuristic, self.check = heuristic, check

    def __call__(self, node: Any) -> Any:
        if self.check():
            raise Stopped
        return self.heuristic(node)


def _breadth_first(task: Task, limit: int, check: Check | None = None) -> list[Operator] | None:
    """The shortest plan by breadth-first search over states; _TOO_BIG after `limit` states (search it otherwise)."""
    start = task.initial_state
    if task.goal_reached(start):
        return []
    came: dict[frozenset[str], tuple[frozenset[str], Operator] | None] = {start: None}
    frontier = deque([start])
    while frontier:
        state = frontier.popleft()
        for op in task.operators:
            if not op.applicable(state):
                continue
            succ = op.apply(state)
            if succ in came:
                continue
            came[succ] = (state, op)
            if task.goal_reached(succ):
                steps: list[Operator] = []
                back: frozenset[str] | None = succ
                while back is not None and came[back] is not None:
                    prev, used = came[back]  # type: ignore[misc]
                    steps.append(used)
                    back = prev
                return steps[::-1]
            if len(came) > limit:
                return _TOO_BIG
            if check is not None and len(came) % 64 == 0 and check():
                raise Stopped
            frontier.append(succ)
    return None


def plan(state: frozenset[Fact], goal: Goal, actions: list[GroundAction],
         check: Check | None = None) -> list[GroundAction] | None:
    """A plan from state to goal — optimal when the task is small — or None if there is none.
    A goal with an order is planned fact by fact, each part from the state the last one leaves.
    `check`: asked now and then during the search; when it says so, Stopped is raised."""
    if goal.order:
        return in_order(state, goal, lambda s, g: _plan(s, g, actions, check))
    return _plan(state, goal, actions, check)


def in_order(state: frozenset[Fact], goal: Goal,
             solve: Callable[[frozenset[Fact], Goal], list[GroundAction] | None]) -> list[GroundAction] | None:
    """Plan a goal with an order fact by fact with `solve`, each part from the state the last one leaves;
    the last part holds the whole goal."""
    steps: list[GroundAction] = []
    for i in range(1, len(goal.order) + 1):
        last = i == len(goal.order)
        part = Goal(frozenset(goal.order[:i]) | (goal.holds if last else frozenset()),
                    goal.absent if last else frozenset())
        found = solve(state, part)
        if found is None:
            return None
        for a in found:
            state = a.apply(state)
        steps += found
    return steps


def _plan(state: frozenset[Fact], goal: Goal, actions: list[GroundAction],
          check: Check | None = None) -> list[GroundAction] | None:
    if check is not None and check():
        raise Stopped
    if goal.satisfied(state):
        return []
    # pyperplan rejects negative goals: each negated fact gets a complementary "not-" fact.
    negs = goal.absent
    init = frozenset(state | {_negated(f) for f in negs if f not in state})
    compiled = [
        GroundAction(
            fact_str((a.name, *a.args)),
            (),
            a.pre,
            a.add | {_negated(f) for f in a.delete & negs},
            a.delete | {_negated(f) for f in a.add & negs},
        )
        for a in actions
    ]
    goals = frozenset(goal.holds | {_negated(f) for f in negs})
    if not goals <= reachable(init, compiled):
        return None
    by_name = {c.name: a for c, a in zip(compiled, actions)}
    compiled = relevant(init, goals, compiled)
    # pyperplan's heuristics print facts, so they must be strings.
    S = lambda fs: frozenset(fact_str(f) for f in fs)  # noqa: E731
    operators = [Operator(c.name, S(c.pre), S(c.add), S(c.delete)) for c in compiled]
    facts = S(goals)
    for o in operators:
        facts |= o.preconditions | o.add_effects | o.del_effects
    # Facts no operator tests or changes (where the other 79 foods lie) only make every search state bigger.
    task = Task("doinstead", facts, S(init) & facts, S(goals), operators)
    found = _breadth_first(task, BFS_STATES, check) if len(operators) <= OPTIMAL_UP_TO else None
    stoppable = (lambda h: _Stoppable(h, check)) if check is not None else (lambda h: h)  # noqa: E731
    if found is _TOO_BIG:
        found = astar_search(task, stoppable(LmCutHeuristic(task)))
    elif len(operators) > OPTIMAL_UP_TO:
        found = greedy_best_first_search(task, stoppable(hFFHeuristic(task)))
    if found is None:
        return None
    return [by_name[o.name] for o in found]
