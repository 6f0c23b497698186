"""Which planner solves the goal manager's problems: the built-in one, or Fast Downward when asked for."""
from __future__ import annotations

from typing import Callable

from planner.domain import Domain
from planner.strips import Check, Fact, Goal, GroundAction

Solver = Callable[[frozenset[Fact], Goal, Check | None], list[GroundAction] | None]
PLANNERS = ("pyperplan", "fd")


def solver_named(planner: str, domain: Domain) -> Solver | None:
    """None for the built-in planner (pyperplan, grounded per problem); a Fast Downward call for "fd"."""
    if planner == "pyperplan":
        return None
    if planner != "fd":
        raise ValueError(f"unknown planner {planner!r} (planners: {', '.join(PLANNERS)})")
    from planner.fd import FDError, available, solve_with_fd  # only when asked for: it looks for a binary

    if not available():
        raise FDError("Fast Downward is not installed: pip install -e '.[fd]'")
    objects = {t: list(n) for t, n in domain.objects}
    return lambda state, goal, check: solve_with_fd(state, goal, [], schemas=list(domain.schemas), objects=objects,
                                                    check=check, belt=domain.belt)
