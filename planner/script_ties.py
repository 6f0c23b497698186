"""A taught script's places tied to its things: the place a step names that was its parameter's thing's own
(where it lay when teaching began, or where it belongs) stands for that thing's own place when it is used."""
from __future__ import annotations

from typing import Callable, Mapping

from planner.scripts import Call, Script, tie, tied


def tie_places(script: Script, values: tuple[str, ...], place: Callable[[str], str | None],
               homes: Mapping[str, str]) -> Script:
    """`script` with each constant place that was a parameter's thing's own replaced by that tie: where the
    thing lay when teaching began (?x_place: "swap the red box and the green box" puts each where the other
    lay), else where it belongs (?x_home: "put it back in the soda bin"). `values`: what each parameter was
    in the lesson. A place the phrase names is a parameter already, and stays one."""
    ties: dict[str, str] = {}
    for var, thing in zip(script.params, values):
        for kind, own in (("home", homes.get(thing)), ("place", place(thing))):  # a lesson's place first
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
