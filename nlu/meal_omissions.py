"""A food of a meal left out, as people say it: "Serve meal one." ... "Skip the milk." / "no fries, thanks" /
"hold the chicken" / "leave the grapes out", and in the same line, "serve meal one without the milk".

The meal is the same meal, without that food: a swap with no new food, (\"\", old), which the planner reads as
the food left off the plate (and a correction of a meal under way puts it back in its bin, as any swap does)."""
from __future__ import annotations

import re
from dataclasses import replace
from typing import Callable

from nlu.context import Context
from nlu.lexicon import Entity, Lexicon
from nlu.semantics import Instruction, Problem, Reading, SwapFoods

# What says a food is not wanted, right before it ("skip the milk", "no fries", "don't put the soda").
_CUES = (r"skip|skipping|leave out|leave off|forget about|forget|drop|no|without|hold|minus|omit|except|except for|"
         r"remove|take off|take out|not|but no|and no|no need for|(?:don't|dont|do not) (?:put|add|include|give|"
         r"serve|need|want|use|bother with)|i (?:don't|dont|do not) want|nothing with")
_DET = r"(?:(?:the|any|a|some|that|those) )?"
# Words that say another food comes in its place: a swap, read as swaps are (nlu/understand.py).
_SWAP = re.compile(r"\b(?:instead|rather|swap|replace|switch|change)\b")
# What may be said around the food left out and adds nothing: "oh, and no fries, thanks".
_AROUND = frozenset("oh and but so please thanks thank you ok okay actually wait dear also too either as well just "
                    "sorry um uh er no i mean then this time today tonight for now me either please pls plz thx ta".split())


def _names(food: Entity) -> list[str]:
    said = {food.kind, *food.synonyms, *food.names, food.label.lower().removeprefix("the ")}
    return sorted((n for n in said if n), key=len, reverse=True)


def _left_out(text: str, lexicon: Lexicon) -> tuple[list[Entity], str] | None:
    """The foods the line says to leave out, and the line without those words; None when it says none."""
    line = " ".join(re.findall(r"[a-z0-9']+", text.lower().replace("’", "'")))
    if _SWAP.search(line) or re.search(r"\b(?:don't|dont|do not) forget\b", line):
        return None
    found: list[tuple[Entity, re.Match[str]]] = []
    for food in (e for e in lexicon.entities if e.sem_type == "food"):
        for name in _names(food):
            n = re.escape(name)
            m = re.search(rf"\b(?:{_CUES}) {_DET}{n}\b(?: (?:out|off|please|thanks))*", line) \
                or re.search(rf"\b(?:leave|keep|hold) {_DET}{n} (?:out|off|back)\b", line)
            if m:
                found.append((food, m))
                break
    if not found:
        return None
    rest = line
    for _, m in sorted(found, key=lambda f: -f[1].start()):  # each food said with its own cue: each left out
        rest = rest[:m.start()] + " " + rest[m.end():]
    return [f for f, m in sorted(found, key=lambda f: f[1].start())], " ".join(rest.split())  # in the order said


def _meal_has(ins: Instruction, food: Entity, lexicon: Lexicon) -> bool:
    meal = next((e for e in lexicon.entities if e.symbol == ins.args[0].symbol), None) if ins.args else None
    swapped_in = {new for new, _ in ins.swaps}
    return meal is not None and (food.symbol in meal.parts or food.symbol in swapped_in) \
        and (food.symbol not in {old for new, old in ins.swaps if not new})


def _without(ins: Instruction, food: Entity) -> Instruction:
    kept = tuple((n, o) for n, o in ins.swaps if n != food.symbol)
    gone = tuple(o for n, o in ins.swaps if n == food.symbol)  # "fries instead of grapes" ... "no fries": no grapes
    return replace(ins, swaps=(*kept, *(("", o) for o in (gone or (food.symbol,)))))


def read_left_out(text: str, lexicon: Lexicon, ctx: Context, read: Callable[[str], Reading]) -> Reading | None:
    """The reading of a line that leaves a food of a meal out: of the meal said in the same line, or else of the
    last meal asked for (a correction of it). None when the line leaves no food of a meal out."""
    if ctx.teaching or ctx.lesson_steps:
        return None
    got = _left_out(text, lexicon)
    if got is None:
        return None
    foods, rest = got
    note = "leaves out " + " and ".join(f.label for f in foods)
    if set(rest.split()) - _AROUND:  # "serve meal one without the milk": the meal said with it
        reading = read(rest)
        ins = reading.resolved
        if reading.problem is not None or ins is None or ins.action != "deliver" or reading.steps \
                or not all(_meal_has(ins, f, lexicon) for f in foods):
            return None
        reading.said, reading.resolved = text, _all_without(ins, foods)
        reading.notes.append(note)
        return reading
    i = next((k for k in range(len(ctx.parts) - 1, -1, -1) if ctx.parts[k].action == "deliver"), None)
    if i is None and any(a.symbol == f.symbol for p in ctx.parts for a in p.args for f in foods):
        return None  # "put the milk and the grapes on the plate" ... "skip the grapes": a part dropped (nlu/negatives)
    if i is None or not all(_meal_has(ctx.parts[i], f, lexicon) for f in foods):
        return _no_such_food(text, foods, ctx.parts[i] if i is not None else None, lexicon)
    old = ctx.parts[i]
    said = SwapFoods(text=text, words=tuple(text.split()), edit_terms=("(leaves a food out)",),
                     meal=old.args[0], swaps=tuple(("", f.kind) for f in foods))
    return Reading(said=text, utterance=said, resolved=_all_without(old, foods), corrects=old, part=i, notes=[note])


# The cues that say nothing but "leave it out" ("hold", "drop", "not", "no" may begin a correction or a grasp).
_ONLY_OMITTING = re.compile(r"^(?:\w+ )*?(?:skip|skipping|leave out|leave off|omit|minus|without|no need for|"
                            r"(?:don't|dont|do not) (?:put|add|include|serve)|i (?:don't|dont|do not) want|nothing with)\b")


def _no_such_food(text: str, foods: list[Entity], meal: Instruction | None, lexicon: Lexicon) -> Reading | None:
    """"Skip the milk." with no meal asked for, or of a meal without milk: said so, never a word called unknown
    nor an "OK." that changes nothing (issue 24). None when the line may mean something else."""
    line = " ".join(re.findall(r"[a-z0-9']+", text.lower().replace("’", "'")))
    named = " and ".join(f.label for f in foods)
    if meal is None:
        if not _ONLY_OMITTING.match(line):
            return None
        having = next((e for e in lexicon.entities if e.parts and foods[0].symbol in e.parts), None)
        example = f" Say the meal with it: 'serve {having.label.removeprefix('the ')} without {named}'." if having else ""
        return Reading(said=text, problem=Problem(f"No meal is asked for yet, so I cannot leave out {named}.{example}"))
    entity = next((e for e in lexicon.entities if meal.args and e.symbol == meal.args[0].symbol), None)
    if entity is None:
        return None
    parts = [next((e.label for e in lexicon.entities if e.symbol == p), p) for p in entity.parts]
    listed = ", ".join(parts[:-1]) + " and " + parts[-1] if len(parts) > 1 else "".join(parts)
    meal_name = entity.label[0].upper() + entity.label[1:] if entity.label else "That meal"
    return Reading(said=text, problem=Problem(f"{meal_name} has no {named.removeprefix('the ')} to leave out: "
                                              f"it is {listed}."))


def _all_without(ins: Instruction, foods: list[Entity]) -> Instruction:
    for food in foods:
        ins = _without(ins, food)
    return ins
