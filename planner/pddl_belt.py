"""The belt in PDDL: the plate's room and nextPlate() as lifted actions, so another planner (Fast Downward)
solves the same kitchen tasks as doinstead's, and refuses the same meals that do not fit.

doinstead counts the plate's room by grounding one put-on (and one take-off) per count it can start from
(planner/belt.py). In PDDL the counts are objects `n0`..`nH` of type `count` with `(succ n0 n1)`...; putting a
thing on a place that is `(bounded ...)` takes one (`(room plate n2)` -> `(room plate n1)`), and on any other
place (`(unbounded ...)`) counts nothing. nextPlate() is one action with conditional effects: every food on
the plate goes, and each one's bin that is `(stocked ...)` brings out another (`(home food bin)`). Plates along
the belt are objects of type `slot` (`plate_1`, `plate_2`, ... in `(follows plate_1 plate_2)`).

Facts only PDDL needs (succ, follows, home, bounded, unbounded) are static: they are added to the problem's
init, and stripped again when a plan is read back, so a plan read back is doinstead's own ground actions.
"""
from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

from planner.actions import ActionSchema
from planner.belt import Belt, next_plate, room
from planner.strips import Fact, Goal, GroundAction

COUNT, SLOT = "count", "slot"
STATIC = ("succ", "follows", "home", "bounded", "unbounded")
NEXT_PLATE = "nextPlate"


def _taking(s: ActionSchema) -> str | None:
    """'take' for a schema that puts a thing on a place (adds `on ?o ?p`), 'give' for one that takes it off
    (deletes it), None otherwise: which way it counts the place's room."""
    on = [t for t in (*s.add, *s.delete) if t.split()[0] == "on" and len(t.split()) == 3]
    if not on or not any(v == on[0].split()[2][1:] and t == "place" for v, t in s.params):
        return None
    return "take" if on[0] in s.add else "give"


def belt_schemas(schemas: list[ActionSchema]) -> list[ActionSchema]:
    """Each schema that puts on or takes off a place, twice: for a place without a room count, and for the
    bounded plate, counting its room; the rest as they are."""
    out: list[ActionSchema] = []
    for s in schemas:
        way = _taking(s)
        if way is None:
            out.append(s)
            continue
        p = next(t for t in (*s.add, *s.delete) if t.split()[0] == "on").split()[2]
        call = s.call if s.call is not None else tuple(v for v, _ in s.params)
        out.append(replace(s, pre=(*s.pre, f"unbounded {p}"), call=call))
        before, after = ("?n", "?m")
        order = f"succ {after} {before}" if way == "take" else f"succ {before} {after}"
        out.append(replace(s, params=(*s.params, ("n", COUNT), ("m", COUNT)), call=call,
                           pre=(*s.pre, f"bounded {p}", f"room {p} {before}", order),
                           add=(*s.add, f"room {p} {after}"), delete=(*s.delete, f"room {p} {before}")))
    return out


def kept_on_plate(goal: Goal, state: frozenset[Fact], belt: Belt, sent: bool) -> Goal:
    """The goal as doinstead plans it: what is on the plate stays there unless the goal names it (doinstead
    grounds only what a goal involves, so it makes room on the plate only where the person asks for it:
    'take the soda off'), or the plate is sent on. Without this, a planner given the bare goal clears the
    plate of the last meal to make room, where doinstead refuses and says why."""
    if sent:
        return goal
    named = {w for f in goal.holds | goal.absent for w in f[1:]}
    kept = {f for f in state if f[0] == "on" and f[2] == belt.plate and f[1] not in named}
    return Goal(goal.holds | kept, goal.absent, goal.order) if kept else goal


def slots(belt: Belt, state: frozenset[Fact], goal_facts: frozenset[Fact]) -> list[str]:
    """The plates along the belt the task can reach: from the first to one past the last the state or the
    goal names."""
    numbers = [int(f[1].rsplit("_", 1)[1]) for f in state | goal_facts if f[0] == "at-arm"]
    return [f"{belt.plate}_{k}" for k in range(1, max(numbers, default=0) + 2)]


def belt_objects(objects: dict[str, list[str]], belt: Belt, state: frozenset[Fact],
                 goal_facts: frozenset[Fact]) -> dict[str, list[str]]:
    return {**objects, COUNT: [room(k) for k in range(belt.holds + 1)], SLOT: slots(belt, state, goal_facts)}


def static_facts(belt: Belt, objects: dict[str, list[str]], state: frozenset[Fact],
                 goal_facts: frozenset[Fact]) -> frozenset[Fact]:
    """What the PDDL actions need besides what the robot observes: how counts follow each other, how plates
    follow along the belt, each food's bin, and which places have a room count."""
    facts: set[Fact] = {("succ", room(k), room(k + 1)) for k in range(belt.holds)}
    plates = slots(belt, state, goal_facts)
    facts |= {("follows", a, b) for a, b in zip(plates, plates[1:])}
    facts |= {("home", food, bin_) for food, bin_ in belt.homes}
    facts |= {("bounded" if p == belt.plate else "unbounded", p) for p in objects.get("place", [])}
    return frozenset(facts)


def next_plate_action(belt: Belt, thing: str, name: Callable[[str], str]) -> list[str]:
    """nextPlate() as a PDDL action: the plate at the arm and all on it go, each stocked bin brings out
    another of its food, and an empty plate with all its room comes. `thing`: PDDL's name of the foods' type."""
    plate, full = name(belt.plate), name(room(belt.holds))
    return [f"  (:action {NEXT_PLATE}",
            f"    :parameters (?k - {SLOT} ?j - {SLOT} ?r - {COUNT})",
            f"    :precondition (and (handempty robot) (at-arm ?k) (follows ?k ?j) (room {plate} ?r))",
            f"    :effect (and (not (at-arm ?k)) (at-arm ?j) (not (room {plate} ?r)) (room {plate} {full})",
            f"      (forall (?f - {thing}) (when (on ?f {plate}) (not (on ?f {plate}))))",
            f"      (forall (?f - {thing} ?b - place) (when (and (on ?f {plate}) (home ?f ?b) (stocked ?b)) (on ?f ?b)))))"]


def as_ours(step: GroundAction, state: frozenset[Fact] | None, belt: Belt) -> GroundAction:
    """A step read back from a PDDL plan as doinstead grounds it: nextPlate() from the state it starts in,
    a counting put-on with its count before (not the one after), and no static facts."""
    if step.name == NEXT_PLATE:
        if state is None:
            raise ValueError("nextPlate() is read back only from the state it starts in")
        ours = next_plate(state, belt)
        assert ours is not None
        return ours
    counting = any(f[0] == "bounded" for f in step.pre)
    args = step.args[:-1] if counting else step.args
    return replace(step, args=args, pre=frozenset(f for f in step.pre if f[0] not in STATIC))

