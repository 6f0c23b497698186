"""What an instruction asks of this world, planned once: its goal state, its steps (a script's or a move's, or
the planner's) and the undo steps a correction needs first (paper §3.3-3.6, §4.1.3, §5).

`plan_instruction` is the one planning function the session calls per instruction. It reads a `Situation`
taken once, and returns a frozen `Planned` (or a `Refusal`) whose course (planner/course.py: the undo first,
then the task's own steps) the goal manager follows as it is; only if the world has moved on before the task
starts does the goal manager plan that course again, by the same `plan_course`."""
from __future__ import annotations

from dataclasses import dataclass, field
from types import MappingProxyType
from typing import Literal, Mapping

from nlu.semantics import Instruction
from sim2d.catalog import DIRECTIONS, GRID_STEPS, MOTION_ACTIONS
from planner.course import Planned, Planner, plan_course
from planner.library import GOAL_PHRASES, GOALS, GOALS_ABSENT
from planner.actions import bind
from planner.motion import motion_plan
from planner.scripts import Call, Script, expand
from planner.script_binding import kind_in, replaced, with_more_things, with_swaps, with_unused_bound
from planner.script_course import untie
from planner.belt import on_plate, plate_number
from planner.plate_goals import plate_goal
from planner.strips import Fact, Goal, GroundAction
from planner.task import Task
from planner.undo import Corrected

__all__ = ["Planned", "Planner", "Refusal", "Request", "Situation", "goal_for", "plan_instruction"]


@dataclass(frozen=True)
class Situation:
    """What planning reads of the world and of what the robot knows, taken once per utterance."""

    facts: frozenset[Fact]
    pose: tuple[float, float, float]  # x, y (metres) and the heading in radians, unwrapped
    primitives: frozenset[str]
    grid: float | None = None  # a map world's square, in metres
    scripts: Mapping[str, Script] = field(default_factory=lambda: MappingProxyType({}))
    meals: Mapping[str, tuple[str, ...]] = field(default_factory=lambda: MappingProxyType({}))  # meal -> foods
    plate: str | None = None
    homes: Mapping[str, str] = field(default_factory=lambda: MappingProxyType({}))  # thing -> where it belongs
    # how a place relates to a thing (repl/world_language.py): "doorway" -> {thing: its room's doorway}, "other"
    relations: Mapping[str, Mapping[str, str]] = field(default_factory=lambda: MappingProxyType({}))


@dataclass(frozen=True)
class Request:
    """One instruction to plan, and where it stands in the conversation."""

    ins: Instruction
    corrects: Instruction | None = None  # what the person said before, that this corrects
    corrected: Task | None = None  # the task that instruction became, when this replaces it
    after: Goal | None = None  # the goal of the task this one will wait for: where a relative move begins
    now: bool = True  # planned now, from the situation; a later part of a sequence is planned when it starts


@dataclass(frozen=True)
class Refusal:
    """Why an instruction cannot be planned: no way to do it is known, or its goal cannot be reached."""

    kind: Literal["unknown", "unreachable"]


def plan_instruction(at: Situation, req: Request, planner: Planner) -> Planned | Refusal:
    """The goal of `req.ins`, its steps and the undo steps a correction needs, from the situation `at`."""
    ins = req.ins
    corrected = req.corrected.standing() if req.corrected is not None else None
    notes: list[str] = []
    moves = _move_plan(at, req, corrected) or motion_plan(ins, req.corrects, corrected, at.pose)
    given, given_undo = moves if moves is not None else (_script_plan(at, req, corrected, notes, planner), 0)
    goal = goal_for(at, ins, corrected, _cell_of(req.after.holds) if req.after is not None else None, req.after)
    if goal is None and ins.action in at.scripts:
        goal = Goal()  # a script with no goal state: done when its steps are
    if goal is None:
        return Refusal("unknown")
    steps = tuple(given) if given is not None else None
    undoes = corrected if corrected is not None and corrected.began else None
    course = plan_course(at.facts, goal, steps, given_undo, undoes, planner) if req.now else None
    if course is not None and course.steps is None:
        return Refusal("unreachable")
    return Planned(goal, steps, given_undo, course, at.facts, undoes, tuple(notes))


def goal_for(at: Situation, ins: Instruction, corrected: Corrected | None = None,
             after: tuple[int, int] | None = None, before: Goal | None = None) -> Goal | None:
    """The goal state an instruction asks for; None when nothing known reaches it."""
    if ins.action in MOTION_ACTIONS:
        return Goal()  # done when its steps are: where it ends is read off the body
    if ins.action == "move":
        x, y = _move_target(at, ins, corrected, after)
        return Goal(frozenset({("cell", "robot", str(x), str(y))}))
    cleared = plate_goal(at, ins)  # "clear the plate", "put the grapes back", "make room for meal three"
    if cleared is not None:
        return cleared
    if ins.action == "deliver":
        return _meal_goal(at, ins, corrected, before)
    if ins.action in GOALS_ABSENT:  # "lower your arm": what must no longer hold
        _, absent = GOALS_ABSENT[ins.action]
        return Goal(absent=frozenset(f for t in absent for f in bind(t, {})))
    if ins.action not in GOALS:
        return None
    params, templates = GOALS[ins.action]
    binding = {p: a.symbol or "" for p, a in zip(params, ins.args)}
    return Goal(frozenset(f for t in templates for f in bind(t, binding)))


def _meal_goal(at: Situation, ins: Instruction, corrected: Corrected | None = None,
               before: Goal | None = None) -> Goal | None:
    """A meal is its foods on the plate; "with fries instead of grapes" swaps items (paper §4.2.1). A new
    meal (not a correction) when something is on the plate at the arm goes on the next plate the belt
    brings, and so does one done after a task that puts things on a plate (`before`: "deliver meal one and
    meal three", or meal three asked for while meal one is under way); a correction changes the plate at the
    arm (§3.6)."""
    foods = list(at.meals.get(ins.args[0].symbol or "", ()))
    if not foods or at.plate is None:
        return None
    for new, old in ins.swaps:  # a swap with no new food ("skip the milk") leaves the old one out
        foods = [new if f == old else f for f in foods]
    foods = [f for f in foods if f]
    if not foods:
        return None
    facts = tuple(("on", f, at.plate) for f in foods)
    k = plate_number(at.facts)
    ahead = before is not None and any(f[0] == "on" and f[2] == at.plate for f in before.holds)
    if ahead and before is not None:  # the plate the task before it leaves at the arm
        k = plate_number(before.holds) or k
    if corrected is None and k is not None and (ahead or on_plate(at.facts, at.plate)):
        return Goal(frozenset(facts) | {("at-arm", f"{at.plate}_{k + 1}")}, order=(("at-arm", f"{at.plate}_{k + 1}"), *facts))
    return Goal(frozenset(facts), order=facts)


def _move_target(at: Situation, ins: Instruction, corrected: Corrected | None,
                 after: tuple[int, int] | None) -> tuple[int, int]:
    """A relative move counts from where the robot stood before the move it corrects (paper §5)."""
    start = _cell_of(corrected.start_facts if corrected is not None else None) or after or _cell_of(at.facts) \
        or (0, 0)
    dx, dy = DIRECTIONS[ins.args[0].symbol or "up"]
    n = float(ins.args[1].symbol or 1)  # squares; a distance in metres may be a fraction ("50 cm")
    return round(start[0] + dx * n), round(start[1] + dy * n)


def _move_plan(at: Situation, req: Request, corrected: Corrected | None) -> tuple[list[GroundAction], int] | None:
    """Moves are relative, so their plan is made from where the robot is: first undo the part of a
    corrected move already made, then make the new move (paper §5). Returns the steps and how many undo."""
    ins = req.ins
    if ins.action != "move" or "move" not in at.primitives:
        return None
    grid = at.grid or 1.0
    x, y = at.pose[0] / grid, at.pose[1] / grid
    after = _cell_of(req.after.holds) if req.after is not None else None
    if after is not None and corrected is None:  # queued: it begins where the task before it ends
        x, y = after
    undo: list[GroundAction] = []
    start = _cell_of(corrected.start_facts if corrected is not None else None)
    target = _move_target(at, ins, corrected, after)
    if corrected is not None and corrected.goal == Goal(frozenset({("cell", "robot", str(target[0]), str(target[1]))})):
        start = None  # the same move again (going on after a halt): straight on to where it was going
    if start is not None:
        undo = _axis_moves(x, y, *start)
        x, y = start
    return undo + _axis_moves(x, y, *target), len(undo)


def _script_plan(at: Situation, req: Request, corrected: Corrected | None, notes: list[str],
                 planner: Planner) -> list[GroundAction] | None:
    """An action with a script runs the script's primitives. A correction of a running script changes
    the step found by searching its steps in reverse chronological order (paper §4.1.3)."""
    ins, old = req.ins, req.corrects
    if ins.action not in at.scripts:
        return None
    call = Call(ins.action, tuple(a.symbol or "" for a in ins.args))
    scripts = dict(at.scripts)
    if planner.domain is not None and ins.action not in GOALS and ins.action not in GOAL_PHRASES:
        # a verb taught: "show off the blue block", taught as "show off a block" with the red block
        scripts[ins.action] = with_unused_bound(scripts[ins.action], call.args, kind_in(planner.domain.objects))
    if len(call.args) > len(scripts[ins.action].params) and planner.domain is not None:
        # "do a handoff with the blue block": what the name did not have stands for a constant of its kind
        scripts[ins.action] = with_more_things(scripts[ins.action], call.args, kind_in(planner.domain.objects))
    if ins.swaps and planner.domain is not None:  # "pliers instead of wrench", "but use the milk this time"
        kind = kind_in(planner.domain.objects)
        swapped = replaced(scripts[ins.action], tuple(s for s in ins.swaps if s not in (old.swaps if old else ())), kind)
        scripts[ins.action] = with_swaps(scripts[ins.action], ins.swaps, kind)
    else:
        swapped = ()
    calls = untie([e.call for e in expand(call, scripts, set(at.primitives))], at.facts, at.homes, at.relations)
    calls = _to_where_things_are(calls, at.facts)
    steps = [_ground(at, c, planner) for c in calls]
    if corrected is None or old is None or not corrected.fixed or old.action != ins.action:
        return steps
    changed = {a.symbol for a, b in zip(old.args, ins.args) if a.symbol != b.symbol} | set(swapped)
    done = corrected.plan[: corrected.index + 1]
    k = next((i for i in range(len(done) - 1, -1, -1) if changed & set(done[i].call_args)), None)
    if k is None or k >= len(steps) or done[k].name != steps[k].name:
        return steps  # the plan had steps the script has not (a tool taken first): planned whole again
    notes.append(f"changes step {k + 1} of {old.action}: {done[k]} → {steps[k]}")
    unchanged = [str(x) for x in steps[:k]] == [str(x) for x in corrected.plan[:k]]
    return steps[k:] if unchanged else steps


def _to_where_things_are(calls: list[Call], facts: frozenset[Fact]) -> list[Call]:
    """A script's going to a thing's place before it takes the thing goes where the thing is now: a lesson went to
    where its own thing lay ("tidy the peaches" went to the peaches bin), and used with another thing, that thing
    lies elsewhere."""
    on = {f[1]: f[2] for f in facts if f[0] == "on" and len(f) == 3}
    out = list(calls)
    for i, c in enumerate(out):
        if c.name == "placeObject" and len(c.args) == 2:
            on[c.args[0]] = c.args[1]
        before = out[i - 1] if i else None
        if c.name == "graspObject" and c.args and before is not None and before.name == "goTo" \
                and c.args[0] in on and on[c.args[0]] != before.args[0]:
            out[i - 1] = Call("goTo", (on[c.args[0]],))
    return out


def _ground(at: Situation, call: Call, planner: Planner) -> GroundAction:
    """The planner's model of a primitive call, for its effects and whether they can be undone."""
    domain = planner.domain
    matches = domain.matching(call.name, call.args, at.facts) if domain is not None else \
        [a for a in planner.actions if a.name == call.name and a.call_args == call.args]
    fitting = [a for a in matches if a.pre <= at.facts]
    return (fitting or matches or [GroundAction(call.name, call.args)])[0]


def _cell_of(facts: frozenset[Fact] | None) -> tuple[int, int] | None:
    cell = next((f for f in facts or () if f[:2] == ("cell", "robot")), None)
    return (int(cell[2]), int(cell[3])) if cell else None


def _step_word(dx: int, dy: int) -> str:
    """The catalog's word for a grid step by (dx, dy)."""
    return next(s.word for s in GRID_STEPS if (s.dx, s.dy) == (dx, dy))


# Each axis's words, the step that way first and the step back second: x (right, left), then y (up, down).
_AXES = ((_step_word(1, 0), _step_word(-1, 0)), (_step_word(0, 1), _step_word(0, -1)))


def _axis_moves(x: float, y: float, tx: int, ty: int) -> list[GroundAction]:
    """Moves along the axes from (x, y) to the cell (tx, ty), x first; a fraction undoes a move cut short."""
    out = []
    for delta, (positive, negative) in zip((tx - x, ty - y), _AXES):
        if abs(delta) > 0.05:
            distance = f"{abs(delta):.2f}".rstrip("0").rstrip(".")
            out.append(GroundAction("move", (positive if delta > 0 else negative, distance)))
    return out
