"""What is known of lessons as a whole: whether a script can be applied at all, what its parameters are, and
how it is said in words ("retrieve something from somewhere: approach it, pick it up")."""
from __future__ import annotations

from functools import cache
from typing import Mapping

from nlu.taught import VARIANT
from planner.motion_steps import wrong_motion_step
from planner.script_ties import tie_words
from planner.library import GOAL_PHRASES, GOALS, PRIMITIVES, VARIANTS
from planner.scripts import Call, Script, builtin_scripts
from sim2d.catalog import MOTION_PRIMITIVES

# How a parameter of each kind is said in a lesson's head, and in its steps after it.
_HEAD_WORD = {"place": "somewhere"}
_STEP_WORD = {"place": "there"}
# said better: "go to it", not "go to there"; "pick it up", not "pick up it"
_SAID_BETTER = {" to there": " to it", "approach there": "approach it", "pick up it": "pick it up"}


@cache
def builtins() -> Mapping[str, Script]:
    """The scripts the robot was built with (planner/scripts/builtin.txt), read once."""
    return builtin_scripts()


def told(scripts: Mapping[str, Script], taught: frozenset[str], labels: Mapping[str, str]) -> str:
    """'What have I taught you?': each lesson (`taught`: their names) with its steps, in words."""
    lessons = [script for name, script in scripts.items() if name in taught]
    if not lessons:
        return "You have not taught me anything yet."
    return " ".join(f"You taught me to {in_words(s, scripts, labels)}." for s in lessons)


def built_in_arity(name: str) -> int | None:
    """How many things the built-in action `name` takes (a primitive as it is called, a planned goal, a
    built-in script); None when the robot was built without it."""
    if name in PRIMITIVES:
        schema = PRIMITIVES[name]
        return len(schema.call if schema.call is not None else schema.params)
    if name in GOALS:
        return len(GOALS[name][0])
    if name in builtins():
        return len(builtins()[name].params)
    return None


def _callable_arities(name: str) -> set[int] | None:
    """The numbers of arguments a primitive may be called with (a variant's too); None: not a primitive, or
    one whose arguments the planner does not check (a motion)."""
    if name not in PRIMITIVES:
        return None
    schemas = (PRIMITIVES[name], *VARIANTS.get(name, ()))
    return {len(s.call if s.call is not None else s.params) for s in schemas}


def unusable(scripts: Mapping[str, Script]) -> dict[str, str]:
    """The scripts among `scripts` (those taught, with the built-ins beside them) that cannot be applied, each
    with why: named like a built-in but taking another number of things, a step that is nothing the robot
    knows or has the wrong number of things, a step that is such a script."""
    known = {**builtins(), **scripts}
    bad: dict[str, str] = {}
    changed = True
    while changed:  # a script whose step is a script left out is left out too
        changed = False
        for name, script in scripts.items():
            if name in bad:
                continue
            why = _why_unusable(script, known, bad)
            if why is not None:
                bad[name] = why
                changed = True
    return bad


def _why_unusable(script: Script, known: Mapping[str, Script], bad: Mapping[str, str]) -> str | None:
    wanted = built_in_arity(script.name)
    if wanted is not None and wanted != len(script.params):
        return (f"it is named like the built-in {script.name}, which takes {_things(wanted)}, "
                f"and it takes {len(script.params)}")
    for step in script.steps:
        if step.name in bad:
            return f"its step {step} is a lesson left out"
        arities = _callable_arities(step.name)
        if step.name in known and step.name not in PRIMITIVES:
            arities = {len(known[step.name].params)}
        elif arities is None and step.name not in MOTION_PRIMITIVES:
            return f"its step {step} is nothing I know how to do"
        if arities is not None and len(step.args) not in arities:
            return f"its step {step} needs {_things(min(arities))}, not {len(step.args)}"
        wrong = wrong_motion_step(step) if step.name not in known or step.name in MOTION_PRIMITIVES else None
        if wrong is not None:  # "turn(right,180)" from an older version: this one keeps turn(-180)
            return wrong
    return None


def _things(n: int) -> str:
    return "1 thing" if n == 1 else f"{n} things"


def kinds(script: Script, scripts: Mapping[str, Script], depth: int = 0) -> dict[str, str]:
    """The kind of thing each parameter stands for ("object", "place", ...), read off the steps it is passed
    to, down to the primitives' own parameters."""
    out: dict[str, str] = {}
    for step in script.steps:
        for i, arg in enumerate(step.args):
            if arg in script.params and arg not in out:
                kind = _kind_at(step, i, scripts, depth)
                if kind is not None:
                    out[arg] = kind
    return out


def _kind_at(step: Call, i: int, scripts: Mapping[str, Script], depth: int) -> str | None:
    callee = scripts.get(step.name)
    if callee is not None and step.name not in PRIMITIVES:
        if depth > 20 or i >= len(callee.params):
            return None
        return kinds(callee, scripts, depth + 1).get(callee.params[i])
    schema = PRIMITIVES.get(step.name)
    if schema is None:
        return None
    named = schema.call if schema.call is not None else tuple(p for p, _ in schema.params)
    types = dict(schema.params)
    return types.get(named[i]) if i < len(named) else None


def in_words(script: Script, scripts: Mapping[str, Script], labels: Mapping[str, str]) -> str:
    """A lesson said back: 'retrieve something from somewhere: approach it, pick it up'."""
    of = kinds(script, scripts)
    head = head_words(script, scripts)
    steps = [_phrase(s.name, [_STEP_WORD.get(of.get(a, ""), "it") if a in script.params else labels.get(a, tie_words(a) or a)
                              for a in s.args]) for s in script.steps]
    return f"{head}: {', '.join(steps)}"


def head_words(script: Script, scripts: Mapping[str, Script]) -> str:
    """What a lesson is called, its parameters said by kind: 'retrieve something from somewhere' (a parameter
    no step uses is said as the built-in of that name has it)."""
    of = kinds(script, scripts)
    built = builtins().get(script.name)
    if built is not None and len(built.params) == len(script.params):
        as_built = kinds(built, builtins())
        of = {p: of.get(p) or as_built.get(q, "") for p, q in zip(script.params, built.params)}
    return _phrase(script.name, [_HEAD_WORD.get(of.get(p, ""), "something") for p in script.params])


def _phrase(action: str, said: list[str]) -> str:
    template = GOAL_PHRASES.get(action)
    if template is None or template.count("{") != len(said):  # a word the robot was taught: its name, then things
        words = "".join(" " + c.lower() if c.isupper() else c for c in action.removeprefix(VARIANT)).strip()
        return " ".join([words, *said]) if said else words
    text = template.format(*said)
    for said, better in _SAID_BETTER.items():
        text = text.replace(said, better)
    return text
