"""A taught script's places tied to its things: the place a step names that was its parameter's thing's own
(where it lay when teaching began, or where it belongs) stands for that thing's own place when it is used."""
from __future__ import annotations

from typing import Callable, Mapping, Sequence

from nlu.lexicon import Entity
from nlu.semantics import Arg
from planner.scripts import Call, Script, tie, tied


def tie_places(script: Script, values: tuple[str, ...], place: Callable[[str], str | None],
               homes: Mapping[str, str], doorways: Mapping[str, str] | None = None) -> Script:
    """`script` with each constant place that was a parameter's thing's own replaced by that tie: where the
    thing lay when teaching began (?x_place: "swap the red box and the green box" puts each where the other
    lay), else where it belongs (?x_home: "put it back in the soda bin"), else the doorway of the room it is or
    stands in (?x_doorway: "check on the kitchen" through the kitchen doorway). `values`: what each parameter was
    in the lesson. A place the phrase names is a parameter already, and stays one."""
    ties: dict[str, str] = {}
    for var, thing in zip(script.params, values):
        ways = (("doorway", (doorways or {}).get(thing)), ("home", homes.get(thing)), ("place", place(thing)))
        for kind, own in ways:  # the later wins: a lesson's place first
            if own and own not in values:
                ties[own] = tie(var, kind)
    if not ties:
        return script
    steps = script.steps
    # going to where a thing lies right before taking it is going to wherever it lies then (planner/tasking.py)
    kept = {i for i, s in enumerate(steps[:-1]) if s.name in ("goTo", "approach") and steps[i + 1].name == "graspObject"}
    return Script(script.name, script.params, tuple(
        s if i in kept else Call(s.name, tuple(ties.get(a, a) for a in s.args)) for i, s in enumerate(steps)))


def tie_words(arg: str) -> str | None:
    """A tied place said back: "its home", "its place"; None for any other argument."""
    found = tied(arg)
    return None if found is None else f"its {found[1]}"


def of_its_kind(args: Sequence[Arg], symbols: tuple[str | None, ...], calls: Sequence[Call],
                entities: Sequence[Entity]) -> tuple[str | None, ...]:
    """The name's things, where one said as "a block" or "a desk" (no one thing) is the first thing of that kind
    the steps use: "sort a block" taught with the green block stands for whatever block it is used with."""
    kinds = {e.symbol: (e.kind, *e.synonyms) for e in entities}
    used = {a for c in calls for a in c.args}
    out = list(symbols)
    for k, arg in enumerate(args):
        # "a block" may have been read as any one block: one the steps never use is not the one meant
        if out[k] not in used and not arg.ref.definite and arg.ref.head and not arg.ref.pronoun:
            out[k] = next((a for c in calls for a in c.args
                           if arg.ref.head in kinds.get(a, ()) and a not in out), out[k])
    return tuple(out)
