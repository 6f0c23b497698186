"""A taught script's places tied to its things: the place a step names that was its parameter's thing's own
(where it lay when teaching began, or where it belongs) stands for that thing's own place when it is used."""
from __future__ import annotations

from typing import Callable, Mapping, Sequence

from nlu.lexicon import Entity
from nlu.semantics import Arg
from planner.scripts import TIES, Call, Script, tie, tied


def tie_places(script: Script, values: tuple[str, ...], place: Callable[[str], str | None],
               homes: Mapping[str, str], relations: Mapping[str, Mapping[str, str]] | None = None,
               lying: Callable[[str], tuple[str, ...]] = lambda place: ()) -> Script:
    """`script` with each constant place that was a parameter's thing's own replaced by that tie: where the
    thing lay when teaching began (?x_place: "swap the red box and the green box" puts each where the other
    lay), else where it belongs (?x_home: "put it back in the soda bin"), else how the world relates a place to it
    (`relations`: ?x_doorway, the doorway of the room it is or stands in, "check on the kitchen" through the
    kitchen doorway; ?x_other, the other place of its kind, "prep the Beta desk" from the Alpha desk). `values`:
    what each parameter was in the lesson. A place the phrase names is a parameter already, and stays one; the
    one thing that lay on it when teaching began (`lying`: what did) is what lies on it (?x_on)."""
    ties: dict[str, str] = {}
    for var, thing in zip(script.params, values):
        ways = (*((kind, table.get(thing)) for kind, table in (relations or {}).items() if kind in TIES),
                ("home", homes.get(thing)), ("place", place(thing)))
        for kind, own in ways:  # the later wins: a lesson's place first
            if own and own not in values and (kind != "other" or own in _brought_from(script.steps, var)):
                ties[own] = tie(var, kind)
    ties.update(_lying_on(script, values, lying, ties))
    ties.update(_standing_in(script, values, (relations or {}).get("room", {}), ties))
    if not ties:
        return script
    steps = script.steps
    # going to where a thing lies right before taking it is going to wherever it lies then (planner/tasking.py);
    # but going to the other place is going there: what is taken is what lies there then (planner/script_course.py)
    kept = {i for i, s in enumerate(steps[:-1]) if s.name in ("goTo", "approach") and steps[i + 1].name == "graspObject"
            and not any((tied(ties.get(a, "")) or ("", ""))[1] == "other" for a in s.args)}
    return Script(script.name, script.params, tuple(
        s if i in kept else Call(s.name, tuple(_tied_in(s, a, ties) for a in s.args)) for i, s in enumerate(steps)))


def _tied_in(step: Call, arg: str, ties: Mapping[str, str]) -> str:
    """`arg` of `step` as tied; but a thing put on the very place it lay was put on that place as said ("shelve
    the blue block means: pick it up, put it on the Beta desk", taught where it lay there): where it lies when
    used would make the step do nothing."""
    got = ties.get(arg, arg)
    if step.name == "placeObject" and step.args[1:2] == (arg,) and got == tie(step.args[0], "place"):
        return arg
    return got


def _lying_on(script: Script, values: tuple[str, ...], lying: Callable[[str], tuple[str, ...]],
              taken: Mapping[str, str]) -> dict[str, str]:
    """The thing of the steps that lay alone, when teaching began, on a place the lesson's name said, tied to
    that place (?y_on): "tidy the Alpha desk" took the red block because it was the block on the Alpha desk.
    Where several lay on it, which one the steps took is not told by that relation, and none is tied."""
    out: dict[str, str] = {}
    things = {a for s in script.steps for a in s.args if not a.startswith("?")}
    for var, value in zip(script.params, values):
        there = lying(value) if value else ()
        # a thing the steps put on that place is brought there ("gather the blocks on the Beta desk"), not taken off
        brought = {s.args[0] for s in script.steps if s.name == "placeObject" and s.args[1:2] == (var,)}
        if len(there) == 1 and there[0] in things - brought and there[0] not in values and there[0] not in taken:
            out[there[0]] = tie(var, "on", there[0])
    return out


def _standing_in(script: Script, values: tuple[str, ...], rooms: Mapping[str, str],
                 taken: Mapping[str, str]) -> dict[str, str]:
    """Each place of the steps standing in a room the lesson's name said, tied to that room (?y_in_P): "check
    the kitchen" went to the kitchen table, the table of whatever room it is used with."""
    places = {a for s in script.steps for a in s.args if not a.startswith("?")}
    return {p: tie(var, "in", p) for var, value in zip(script.params, values) for p in sorted(places)
            if value and rooms.get(p) == value and p not in values and p not in taken}


def _brought_from(steps: tuple[Call, ...], var: str) -> set[str]:
    """The places a thing was taken from to be put on the parameter `var`: only a place things are brought from
    is "the other desk" of the one they are brought to ("go to the Beta desk" after checking the Alpha desk is
    the Beta desk, whichever desk is checked)."""
    taken: dict[str, str] = {}
    at: str | None = None
    out: set[str] = set()
    for s in steps:
        if s.name in ("goTo", "approach") and s.args:
            at = s.args[0]
        elif s.name == "retrieveFrom" and len(s.args) > 1:
            taken[s.args[0]] = s.args[1]
        elif s.name == "graspObject" and s.args and at:
            taken[s.args[0]] = at
        elif s.name == "placeObject" and len(s.args) > 1 and s.args[1] == var and s.args[0] in taken:
            out.add(taken[s.args[0]])
    return out


def tie_words(arg: str) -> str | None:
    """A tied argument said back: "its home", "its place", "the other one", "what lies on it"; None for any
    other argument."""
    found = tied(arg)
    if found is None:
        return None
    return {"other": "the other one", "on": "what lies on it", "in": f"the {_kind_word(arg)} in it"}.get(
        found[1], f"its {found[1]}")


def _kind_word(arg: str) -> str:
    """The lesson's own place of a tie "in" said by its last word: ?x_in_kitchen_table -> "table"."""
    return arg.rpartition("_")[2]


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
