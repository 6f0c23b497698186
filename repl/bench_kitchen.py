"""The bench's capacity-bound kitchen: 80 foods in their bins, a plate that holds 4, a belt of 3 plates, and
meals that fit, that fit only on the next plate, and that do not fit. doinstead's plans and refusals against
Fast Downward's on the same PDDL (planner/pddl.py with the belt): ONE FD run on the whole goal, where
doinstead plans a meal's foods in their order."""
from __future__ import annotations

import time
from dataclasses import dataclass

from planner.belt import Belt, room
from planner.domain import Domain
from planner.library import schemas_for
from planner.strips import Fact, Goal, GroundAction, plan

FOODS, HOLDS, PLATES = 80, 4, 3


@dataclass(frozen=True)
class Case:
    """One task of the bench: what it is, from which state, to which goal."""

    what: str
    state: frozenset[Fact]
    goal: Goal


def kitchen(foods: int = FOODS, holds: int = HOLDS) -> tuple[Domain, frozenset[Fact]]:
    """A kitchen of `foods` foods, each on its stocked bin, an empty plate of `holds` places at the arm."""
    names = [f"food{i}" for i in range(foods)]
    bins = [f"bin{i}" for i in range(foods)]
    belt = Belt("plate", holds, tuple(zip(names, bins)))
    domain = Domain.of(schemas_for(["goTo", "graspObject", "placeObject"]), {"place": [*bins, "plate"], "object": names},
                       belt)
    state = frozenset({("handempty", "robot"), ("at-arm", "plate_1"), ("room", "plate", room(holds))}
                      | {("on", f, b) for f, b in zip(names, bins)} | {("stocked", b) for b in bins})
    return domain, state


def meal(foods: list[int], next_one: int | None = None) -> Goal:
    """The foods on the plate, in order; with `next_one`, on the plate the belt brings as that number."""
    order: tuple[Fact, ...] = tuple(("on", f"food{i}", "plate") for i in foods)
    if next_one is not None:
        order = (("at-arm", f"plate_{next_one}"), *order)
    return Goal(frozenset(order), order=order)


def served(domain: Domain, state: frozenset[Fact], goal: Goal) -> frozenset[Fact]:
    """The state once doinstead has served `goal` (its plan run in the planner's model)."""
    steps = plan(state, goal, domain.ground(state, goal)) or []
    for a in steps:
        state = a.apply(state)
    return state


def cases(domain: Domain, state: frozenset[Fact]) -> list[Case]:
    first = meal([0, 1, 2, 3])
    full = served(domain, state, first)
    second = meal([10, 11, 12], next_one=2)
    on_two = served(domain, full, second)
    gone = frozenset(f for f in state if f != ("stocked", "bin5") and f != ("on", "food5", "bin5"))
    return [
        Case("a meal of 3 on the empty plate", state, meal([40, 41, 42])),
        Case("a meal of 4 that fills the plate", state, first),
        Case("a meal of 5: does not fit (refused)", state, meal([20, 21, 22, 23, 24])),
        Case("a new meal of 3, the full plate sent on (plate 2)", full, second),
        Case("a new meal of 4 on the third plate", on_two, meal([30, 31, 32, 33], next_one=3)),
        Case("2 more on a plate with 1 place free (refused)", on_two, meal([50, 51])),
        Case("a meal whose bin is empty (refused)", gone, meal([5, 6])),
        Case("a meal of 3 with a clearing step ('make room for ...': the full plate cleared, not sent on)", full,
             cleared(meal([10, 11, 12]), [0, 1, 2, 3])),
    ]


def cleared(goal: Goal, back: list[int]) -> Goal:
    """`goal` with the foods `back` put back in their bins first (planner/plate_goals.py)."""
    home: tuple[Fact, ...] = tuple(("on", f"food{i}", f"bin{i}") for i in back)
    return Goal(goal.holds | frozenset(home), goal.absent, order=(*home, *goal.order))


def _ours(domain: Domain, case: Case) -> tuple[list[GroundAction] | None, float]:
    start = time.perf_counter()
    # as the goal manager plans (planner/goal_manager.py): a goal that cannot fit is refused without a search
    fit = domain.fits(case.state, case.goal)
    found = plan(case.state, case.goal, domain.ground(case.state, case.goal)) if fit else None
    return found, (time.perf_counter() - start) * 1000


def _said(found: list[GroundAction] | None) -> str:
    return "refused" if found is None else f"{len(found)} steps"


def rows(timeout: float = 20.0) -> list[tuple[str, str]]:
    """One row a task: doinstead's plan or refusal and its time, then FD lama-first's, on the whole goal."""
    from planner import fd

    domain, state = kitchen()
    out = []
    agree, differ, late = 0, 0, 0
    for case in cases(domain, state):
        ours, ms = _ours(domain, case)
        said = f"ours {_said(ours)} in {ms:.2f} ms"
        if not fd.available():
            out.append((f"kitchen of {FOODS} foods, plate of {HOLDS}: {case.what}", said + " (FD not installed)"))
            continue
        whole = Goal(case.goal.holds, case.goal.absent)  # one run on the whole goal: PDDL has no order
        start = time.perf_counter()
        try:
            theirs = fd.solve_with_fd(case.state, whole, [], schemas=list(domain.schemas), timeout=timeout,
                                      objects={t: list(n) for t, n in domain.objects}, belt=domain.belt,
                                      search=fd.SATISFICING)
            verdict = _said(theirs)
            agree += (theirs is None) == (ours is None)
            differ += (theirs is None) != (ours is None)
        except fd.FDError:  # a search that must prove there is no plan can take long: said, not counted
            verdict = f"no answer in {timeout:g} s"
            late += 1
        took = (time.perf_counter() - start) * 1000
        out.append((f"kitchen of {FOODS} foods, plate of {HOLDS}: {case.what}",
                    f"{said}; FD lama-first {verdict} in {took:,.0f} ms"))
    if fd.available():
        out.append(("capacity-bound kitchen, FD against doinstead",
                    f"{agree} of {len(out)} tasks answered alike (plan or no plan), {differ} differently, "
                    f"{late} unanswered in {timeout:g} s"))
    return out


__all__ = ["cases", "kitchen", "meal", "rows"]
