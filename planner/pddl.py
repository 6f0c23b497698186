"""The robot's task as PDDL: a domain from the lifted action schemas and a problem from the observed facts
and the goal, for other planners (Fast Downward, pyperplan's own PDDL front end) to solve.

A delete with a free variable ('at robot ?any:place': wherever the robot was) becomes a universal effect,
`(forall (?any - place) (not (at robot ?any)))`; with `strips=True` it is listed out over the world's
objects instead, which makes the domain name them as constants but keeps it plain STRIPS with typing.
Negative goals (`Goal.absent`, what an undo must make false) are `(not ...)` in the goal, which needs
`:negative-preconditions`. The goal's order (a meal's foods) is not PDDL: the problem file says so.

The planner type `object` is PDDL's root type, so it is written `thing`; other names that are not PDDL
names (the map world's grid numbers) are renamed, and `PddlTask.names` maps them back.
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path

from planner.actions import ActionSchema, bind
from planner.belt import Belt, room
from planner.pddl_belt import NEXT_PLATE, as_ours, kept_on_plate, belt_objects, belt_schemas, next_plate_action, static_facts
from planner.strips import Fact, Goal, GroundAction

# Planner types whose names PDDL keeps for itself.
_TYPE_NAMES = {"object": "thing"}
_RESERVED = {"object", "either", "and", "or", "not", "forall", "exists", "when", "imply", "define", "domain",
             "problem", "increase", "decrease", "total-cost", "number"}
_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_-]*\Z")


class PddlError(ValueError):
    """The task cannot be written as PDDL (types PDDL cannot express, a goal no action reaches)."""


@dataclass
class PddlTask:
    """A domain and a problem, with what a planner's plan needs to be read back."""

    domain: str
    problem: str
    names: dict[str, str] = field(default_factory=dict)  # PDDL name, lower case -> the planner's name
    actions: dict[str, ActionSchema] = field(default_factory=dict)  # PDDL action name, lower case -> schema
    belt: Belt | None = None  # the plate's room counted and nextPlate() (planner/pddl_belt.py)

    def write(self, directory: str | Path) -> tuple[Path, Path]:
        """domain.pddl and problem.pddl in the directory (made if needed); returns their paths."""
        out = Path(directory)
        out.mkdir(parents=True, exist_ok=True)
        domain, problem = out / "domain.pddl", out / "problem.pddl"
        domain.write_text(self.domain, encoding="utf-8")
        problem.write_text(self.problem, encoding="utf-8")
        return domain, problem

    def read_plan(self, steps: list[tuple[str, ...]], objects: dict[str, list[str]],
                  state: frozenset[Fact] | None = None) -> list[GroundAction]:
        """A plan as a planner prints it ('(goto beta_desk)' split into words) as the robot's ground actions;
        with `state`, each step is checked to be applicable in turn."""
        out = []
        for words in steps:
            schema = self.actions.get(words[0].lower())
            if self.belt is not None and words[0].lower() == NEXT_PLATE.lower():
                schema = ActionSchema(NEXT_PLATE, params=tuple((f"a{i}", "slot") for i in range(len(words) - 1)))
            if schema is None:
                raise PddlError(f"the plan names an action the domain does not have: {words[0]}")
            values = tuple(self.names.get(w.lower(), w) for w in words[1:])
            if len(values) != len(schema.params):
                raise PddlError(f"{words[0]} takes {len(schema.params)} arguments, the plan gives {len(values)}")
            step = instantiate(schema, values, objects)
            if self.belt is not None:
                step = as_ours(step, state, self.belt)
            if state is not None:
                if not step.applicable(state):
                    raise PddlError(f"the plan's step {step} cannot be taken: it needs {sorted(step.pre - state)}")
                state = step.apply(state)
            out.append(step)
        return out


def instantiate(schema: ActionSchema, values: tuple[str, ...], objects: dict[str, list[str]]) -> GroundAction:
    """The ground action of a schema for these parameter values: what `ActionSchema.ground` makes for them."""
    binding = {f"?{v}": x for (v, _), x in zip(schema.params, values)}

    def facts(templates: tuple[str, ...]) -> frozenset[Fact]:
        return frozenset(f for t in templates for f in bind(t, binding, objects))

    return GroundAction(schema.name, tuple(values), facts(schema.pre), facts(schema.add), facts(schema.delete),
                        schema.reversible, None if schema.call is None else tuple(binding[f"?{v}"] for v in schema.call))


def merged_goal(goal: Goal, undo: Goal | None) -> Goal:
    """A task's goal together with the undo a correction left it (what must be undone first): one goal
    for a planner that is given one. The order of the task's goal is kept."""
    if undo is None:
        return goal
    holds = goal.holds | undo.holds
    return Goal(holds, (goal.absent | undo.absent) - holds, goal.order)


class Names:
    """Planner names -> PDDL names, one-to-one and case-insensitively distinct."""

    def __init__(self) -> None:
        self.to_pddl: dict[str, str] = {}
        self.taken: set[str] = set()

    def __call__(self, name: str) -> str:
        if name in self.to_pddl:
            return self.to_pddl[name]
        pddl = name
        if not _NAME.match(pddl) or pddl.lower() in _RESERVED or pddl.lower() in self.taken:
            pddl = re.sub(r"[^A-Za-z0-9_-]", "_", pddl)
            if not pddl[:1].isalpha():
                pddl = "n" + pddl  # '3' -> 'n3', '-1' -> 'n-1'
            base, k = pddl, 2
            while pddl.lower() in self.taken or pddl.lower() in _RESERVED:
                pddl, k = f"{base}_{k}", k + 1
        self.to_pddl[name] = pddl
        self.taken.add(pddl.lower())
        return pddl

    def back(self) -> dict[str, str]:
        return {p.lower(): n for n, p in self.to_pddl.items()}


def type_tree(objects: dict[str, list[str]]) -> tuple[dict[str, str | None], dict[str, str]]:
    """PDDL types from the planner's types, which are sets of names (a tool is an object too): each type's
    parent is the smallest type that contains it, and each name is declared with the smallest type it is in.
    Returns (type -> parent type, None for PDDL's root `object`; name -> type), in planner names. The sets
    must nest or be apart: PDDL gives each object one type."""
    order = list(objects)
    members = {t: set(v) for t, v in objects.items()}
    for i, a in enumerate(order):
        for b in order[i + 1:]:
            common = members[a] & members[b]
            if common and not (members[a] <= members[b] or members[b] <= members[a]):
                raise PddlError(f"the types {a} and {b} overlap without one containing the other "
                                f"({sorted(common)[0]} is in both): PDDL gives each object one type")

    def contains(outer: str, inner: str) -> bool:
        # equal sets: the type listed first contains the other
        return members[inner] <= members[outer] and (members[inner] < members[outer] or order.index(outer) < order.index(inner))

    parent: dict[str, str | None] = {}
    for t in order:
        if not members[t]:
            parent[t] = None  # no objects of it: it can hang anywhere
            continue
        above = [s for s in order if s != t and members[s] and contains(s, t)]
        # the smallest containing type is the one every other containing type contains
        parent[t] = next((s for s in above if all(o == s or contains(o, s) for o in above)), None)
    of: dict[str, str] = {}
    for t in order:
        for name in objects[t]:
            if name not in of or contains(of[name], t):
                of[name] = t
    return parent, of


def _fact(f: Fact, name: Names, var: dict[str, str] | None = None) -> str:
    words = [f[0]] + [(var or {}).get(w) or name(w) for w in f[1:]]
    return "(" + " ".join(words) + ")"


def _template(t: str, name: Names) -> tuple[str, ...]:
    """'at robot ?to' -> ('at', 'robot', '?to'), constants renamed, variables kept."""
    words = t.split()
    return (words[0], *(w if w.startswith("?") else name(w) for w in words[1:]))


def _pddl_type(t: str | None) -> str:
    return "object" if t is None else _TYPE_NAMES.get(t, t)


@dataclass(frozen=True)
class _Declarations:
    """What the domain and the problem both declare, read from the schemas, the facts and the types."""

    domain_name: str
    parent: dict[str, str | None]  # planner type -> the type containing it (None: PDDL's root `object`)
    type_of: dict[str, str]  # name -> the smallest type it is in
    arity: dict[str, int]  # predicate -> its number of arguments
    constants: dict[str, str | None]  # names the domain declares -> their type
    actions: tuple[tuple[str, ActionSchema], ...]  # each schema with its own PDDL action name


def export(schemas: list[ActionSchema], objects: dict[str, list[str]], state: frozenset[Fact], goal: Goal, *,
           world: str = "world", description: str = "", strips: bool = False, belt: Belt | None = None) -> PddlTask:
    """The domain of the schemas and the problem of reaching `goal` from `state`, over `objects` (the
    planner's types: place, object, tool, ...). `strips`: free variables of deletes listed out, no forall.
    `belt`: the plate's room is counted, and the plate can be sent on when the goal asks for the next one
    (as doinstead plans it: planner/domain.py)."""
    sent = belt is not None and any(f[0] == "at-arm" for f in goal.holds)
    if belt is not None:
        goal = kept_on_plate(goal, state, belt, sent)
        objects = belt_objects(objects, belt, state, goal.holds | goal.absent)
        state = state | static_facts(belt, objects, state, goal.holds | goal.absent)
        schemas = belt_schemas(schemas)
    parent, type_of = type_tree(objects)
    arity = _arities(schemas, state | goal.holds | goal.absent)
    constants = _constants(schemas, objects, type_of, strips)
    if belt is not None and sent:  # what nextPlate() names
        for pred, n in (("at-arm", 1), ("stocked", 1), ("home", 2), ("follows", 2), ("on", 2), ("room", 2)):
            arity.setdefault(pred, n)
        constants.update({belt.plate: type_of.get(belt.plate), room(belt.holds): type_of.get(room(belt.holds))})
    declared = _Declarations("doinstead-" + re.sub(r"[^a-z0-9-]", "-", world.lower()), parent, type_of,
                             arity, constants, _action_names(schemas))
    # One renaming for both files, made in the order names are first written: the domain's, then the problem's.
    name = Names()
    extra = next_plate_action(belt, _pddl_type("object"), name) if belt is not None and sent else []
    domain = _domain(declared, objects, world, strips, name, extra)
    problem = _problem(declared, state, goal, description, name)
    return PddlTask(domain, problem, name.back(), {n.lower(): s for n, s in declared.actions}, belt)


def _arities(schemas: list[ActionSchema], facts: frozenset[Fact]) -> dict[str, int]:
    """Predicates and their arities, from the schemas and the facts."""
    arity: dict[str, int] = {}

    def note(pred: str, n: int) -> None:
        if arity.setdefault(pred, n) != n:
            raise PddlError(f"the predicate {pred} is used with {arity[pred]} and with {n} arguments")

    for s in schemas:
        for t in (*s.pre, *s.add, *s.delete):
            words = t.split()
            note(words[0], len(words) - 1)
    for f in facts:
        note(f[0], len(f) - 1)
    for pred in arity:
        if not _NAME.match(pred):
            raise PddlError(f"the predicate {pred} is not a PDDL name")
    return arity


def _constants(schemas: list[ActionSchema], objects: dict[str, list[str]], type_of: dict[str, str],
               strips: bool) -> dict[str, str | None]:
    """The names schemas write literally ('robot'), and with `strips` what free variables range over."""
    constants: dict[str, str | None] = {}
    for s in schemas:
        for t in (*s.pre, *s.add, *s.delete):
            for w in t.split()[1:]:
                if w.startswith("?") and ":" in w and strips:
                    for x in objects.get(w.split(":", 1)[1], []):
                        constants[x] = type_of.get(x)
                elif not w.startswith("?"):
                    constants.setdefault(w, type_of.get(w))
    return constants


def _action_names(schemas: list[ActionSchema]) -> tuple[tuple[str, ActionSchema], ...]:
    """Each schema's PDDL name: a primitive's variants (picking up from the floor) need names of their own."""
    taken: set[str] = set()
    named = []
    for s in schemas:
        n, k = s.name, 2
        while n.lower() in taken:
            n, k = f"{s.name}-{k}", k + 1
        taken.add(n.lower())
        named.append((n, s))
    return tuple(named)


def _domain(declared: _Declarations, objects: dict[str, list[str]], world: str, strips: bool, name: Names,
            extra: list[str]) -> str:
    schemas = [s for _, s in declared.actions]
    requirements = [":strips", ":typing"]
    if extra or not strips and any(":" in w for s in schemas for t in s.delete for w in t.split() if w.startswith("?")):
        requirements.append(":conditional-effects")  # PDDL files a forall in an effect under it
    d: list[str] = [
        f"; The robot's actions in the {world} world, written by doinstead from its action schemas "
        "(planner/library.py).",
        "; A delete of 'every object of a type' (wherever the robot was) is "
        + ("listed out over the world's objects." if strips else "a forall."),
        f"(define (domain {declared.domain_name})",
        f"  (:requirements {' '.join(requirements)})",
        "  (:types " + "\n           ".join(_type_lines(declared.parent)) + ")",
    ]
    if declared.constants:
        d.append("  (:constants " + _typed(declared.constants, name) + ")")
    preds = " ".join("(" + " ".join([q, *(f"?a{i}" for i in range(n))]) + ")" for q, n in sorted(declared.arity.items()))
    d.append(f"  (:predicates {preds})")
    for n, s in declared.actions:
        d += _action(n, s, objects, strips, name)
    d += extra
    d.append(")")
    return "\n".join(d) + "\n"


def _type_lines(parent: dict[str, str | None]) -> list[str]:
    """'place tool - thing', one line per parent type, PDDL's root first."""
    children: dict[str | None, list[str]] = {}
    for t, up in parent.items():
        children.setdefault(up, []).append(t)
    return [" ".join(_pddl_type(c) for c in children[up]) + " - " + _pddl_type(up)
            for up in [None, *parent] if children.get(up)]


def _action(pddl_name: str, s: ActionSchema, objects: dict[str, list[str]], strips: bool, name: Names) -> list[str]:
    params = " ".join(f"?{v} - {_pddl_type(t)}" for v, t in s.params)
    pre = [" ".join(_template(t, name)) for t in s.pre]
    eff = [" ".join(_template(t, name)) for t in s.add]
    for t in s.delete:
        eff += _delete(t, s, objects, strips, name)
    return [f"  (:action {pddl_name}",
            f"    :parameters ({params})",
            f"    :precondition (and {' '.join(f'({x})' for x in pre)})".replace("(and )", "(and)"),
            f"    :effect (and {' '.join(f'({x})' for x in eff)}))".replace("(and )", "(and)")]


def _delete(t: str, s: ActionSchema, objects: dict[str, list[str]], strips: bool, name: Names) -> list[str]:
    """A delete's effects: one, or with a free variable a forall (`strips`: one per object it ranges over)."""
    atom = _template(t, name)
    free = [w for w in atom[1:] if w.startswith("?") and ":" in w]
    if not free:
        return [f"not ({' '.join(atom)})"]
    if strips:
        binding = {f"?{v}": f"?{v}" for v, _ in s.params}
        return ["not " + _fact(f, name, {w: w for w in f if w.startswith("?")}) for f in bind(t, binding, objects)]
    typed = " ".join(f"{w.split(':')[0]} - {_pddl_type(w.split(':', 1)[1])}" for w in dict.fromkeys(free))
    plain = " ".join(w.split(":")[0] for w in atom)
    return [f"forall ({typed}) (not ({plain}))"]


def _problem(declared: _Declarations, state: frozenset[Fact], goal: Goal, description: str, name: Names) -> str:
    """The problem: every typed name, and any other name the facts use (the robot, grid numbers)."""
    constants = declared.constants
    objects: dict[str, str | None] = {x: t for x, t in declared.type_of.items() if x not in constants}
    for f in sorted(state | goal.holds | goal.absent):
        for w in f[1:]:
            if w not in constants and w not in objects:
                objects[w] = None
    p: list[str] = [f"; {description}" if description else "; The robot's task", "(define (problem doinstead-task)",
                    f"  (:domain {declared.domain_name})"]
    if goal.absent:
        p.append("  (:requirements :negative-preconditions)")
    p.append("  (:objects " + _typed(objects, name) + ")")
    p.append("  ; the facts observed now")
    p.append("  (:init " + "\n         ".join(_fact(f, name) for f in sorted(state)) + ")")
    if goal.order:
        said = ", then ".join(" ".join(f) for f in goal.order)
        p.append(f"  ; doinstead reaches these in order ({said}), each planned from the state the last one leaves;")
        p.append("  ; PDDL has no order of goals, so a planner may reach them in any order.")
    parts = [_fact(f, name) for f in sorted(goal.holds)] + [f"(not {_fact(f, name)})" for f in sorted(goal.absent)]
    p.append("  (:goal (and " + " ".join(parts) + ")))")
    return "\n".join(p) + "\n"


def _typed(names: dict[str, str | None], name: Names) -> str:
    """'a b - place c - thing robot - object', grouped by type in the order first met."""
    groups: dict[str, list[str]] = {}
    for x, t in names.items():
        groups.setdefault(_pddl_type(t), []).append(name(x))
    return "\n    ".join(" ".join(xs) + f" - {t}" for t, xs in groups.items())


def unreachable(goal: Goal, state: frozenset[Fact], schemas: list[ActionSchema], sent: bool = False) -> list[Fact]:
    """Goal facts that do not hold and that no schema adds or deletes (nor nextPlate(), with a belt that can
    send the plate on: `sent`): no PDDL planner can reach them."""
    changed = {t.split()[0] for s in schemas for t in (*s.add, *s.delete)} | ({"at-arm"} if sent else set())
    return sorted(f for f in (goal.holds - state) | (goal.absent & state) if f[0] not in changed)
