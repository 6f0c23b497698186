"""What an instruction asks of this world: a goal state for the planner, or the steps of a script or a move."""
from __future__ import annotations

from typing import TYPE_CHECKING

from nlu import Instruction, Reading
from nlu.words import DIRECTIONS, MOTION_ACTIONS
from planner.motion import motion_plan
from planner import Task
from planner.actions import bind
from planner.library import GOALS
from planner.scripts import Call, expand
from planner.strips import Goal, GroundAction

if TYPE_CHECKING:
    from repl.session import Session


class Tasking:
    """Turns a resolved instruction into (goal, fixed steps or None, how many of them undo)."""

    def __init__(self, session: Session) -> None:
        self.s = session
        self._after: tuple[int, int] | None = None

    def plan_for(
        self, reading: Reading, ins: Instruction, corrected: Task | None, after: Goal | None = None
    ) -> tuple[Goal | None, list[GroundAction] | None, int]:
        """`after`: the goal of the task this one will wait for, which decides where a relative move begins."""
        self._after = _cell_of(after.holds) if after is not None else None
        moves = self._move_plan(ins, corrected) or motion_plan(ins, reading.corrects, corrected, self.s.pose())
        steps, undo = moves if moves is not None else (self._script_plan(reading, ins, corrected), 0)
        goal = self.goal_for(ins, corrected)
        if goal is None and ins.action in self.s.scripts:
            goal = Goal()  # a script with no goal state: done when its steps are
        return goal, steps, undo

    def goal_for(self, ins: Instruction, corrected: Task | None = None) -> Goal | None:
        if ins.action in MOTION_ACTIONS:
            return Goal()  # done when its steps are: where it ends is read off the body
        if ins.action == "move":
            x, y = self._move_target(ins, corrected)
            return Goal(frozenset({("cell", "robot", str(x), str(y))}))
        if ins.action == "deliver":
            return self._meal_goal(ins)
        if ins.action not in GOALS:
            return None
        params, templates = GOALS[ins.action]
        binding = {p: a.symbol or "" for p, a in zip(params, ins.args)}
        return Goal(frozenset(f for t in templates for f in bind(t, binding)))

    def _meal_goal(self, ins: Instruction) -> Goal | None:
        """A meal is its foods on the plate; "with fries instead of grapes" swaps items (paper §4.2.1)."""
        meal = next((e for e in self.s.entities if e.symbol == ins.args[0].symbol), None)
        plate = next((p.name for p in self.s.world.spec.places if p.kind == "plate"), None)
        if meal is None or plate is None:
            return None
        foods = list(meal.parts)
        for new, old in ins.swaps:
            foods = [new if f == old else f for f in foods]
        facts = tuple(("on", f, plate) for f in foods)
        return Goal(frozenset(facts), order=facts)

    def _start_cell(self, corrected: Task | None) -> tuple[int, int] | None:
        """Where the corrected move began, if it was a move that had begun."""
        return _cell_of(corrected.start_facts if corrected is not None else None)

    def _move_target(self, ins: Instruction, corrected: Task | None) -> tuple[int, int]:
        """A relative move counts from where the robot stood before the move it corrects (paper §5)."""
        start = self._start_cell(corrected) or self._after or self.s.world.grid_position() or (0, 0)
        dx, dy = DIRECTIONS[ins.args[0].symbol or "up"]
        n = float(ins.args[1].symbol or 1)  # squares; a distance in metres may be a fraction ("50 cm")
        return round(start[0] + dx * n), round(start[1] + dy * n)

    def _move_plan(self, ins: Instruction, corrected: Task | None) -> tuple[list[GroundAction], int] | None:
        """Moves are relative, so their plan is made from where the robot is: first undo the part of a
        corrected move already made, then make the new move (paper §5). Returns the steps and how many undo."""
        if ins.action != "move" or "move" not in self.s.world.primitives():
            return None
        grid = self.s.world.spec.grid or 1.0
        x, y = (c / grid for c in self.s.world.robot_pose[:2])
        if self._after is not None and corrected is None:  # queued: it begins where the task before it ends
            x, y = self._after
        undo: list[GroundAction] = []
        start = self._start_cell(corrected)
        target = self._move_target(ins, corrected)
        if corrected is not None and corrected.goal == Goal(frozenset({("cell", "robot", str(target[0]), str(target[1]))})):
            start = None  # the same move again (going on after a halt): straight on to where it was going
        if start is not None:
            undo = _axis_moves(x, y, *start)
            x, y = start
        return undo + _axis_moves(x, y, *target), len(undo)

    def _script_plan(self, reading: Reading, ins: Instruction, corrected: Task | None) -> list[GroundAction] | None:
        """An action with a script runs the script's primitives. A correction of a running script changes
        the step found by searching its steps in reverse chronological order (paper §4.1.3)."""
        if ins.action not in self.s.scripts:
            return None
        call = Call(ins.action, tuple(a.symbol or "" for a in ins.args))
        steps = [self._ground(e.call) for e in expand(call, self.s.scripts, set(self.s.world.primitives()))]
        old = reading.corrects
        if corrected is None or old is None or not corrected.fixed or old.action != ins.action:
            return steps
        changed = {a.symbol for a, b in zip(old.args, ins.args) if a.symbol != b.symbol}
        done = corrected.plan[: corrected.index + 1]
        k = next((i for i in range(len(done) - 1, -1, -1) if changed & set(done[i].call_args)), None)
        if k is None:
            return steps
        reading.notes.append(f"changes step {k + 1} of {old.action}: {done[k]} → {steps[k]}")
        unchanged = [str(x) for x in steps[:k]] == [str(x) for x in corrected.plan[:k]]
        return steps[k:] if unchanged else steps

    def _ground(self, call: Call) -> GroundAction:
        """The planner's model of a primitive call, for its effects and whether they can be undone."""
        here = self.s.facts()
        domain = self.s.goals.domain
        matches = domain.matching(call.name, call.args, here) if domain is not None else \
            [a for a in self.s.goals.actions if a.name == call.name and a.call_args == call.args]
        fitting = [a for a in matches if a.pre <= here]
        return (fitting or matches or [GroundAction(call.name, call.args)])[0]


def _cell_of(facts: frozenset | None) -> tuple[int, int] | None:
    cell = next((f for f in facts or () if f[:2] == ("cell", "robot")), None)
    return (int(cell[2]), int(cell[3])) if cell else None


def _axis_moves(x: float, y: float, tx: int, ty: int) -> list[GroundAction]:
    """Moves along the axes from (x, y) to the cell (tx, ty); a fraction undoes a move cut short."""
    out = []
    for delta, positive, negative in ((tx - x, "right", "left"), (ty - y, "up", "down")):
        if abs(delta) > 0.05:
            distance = f"{abs(delta):.2f}".rstrip("0").rstrip(".")
            out.append(GroundAction("move", (positive if delta > 0 else negative, distance)))
    return out
