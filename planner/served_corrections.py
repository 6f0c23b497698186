"""A correction that rejects a meal the belt has already carried on ("no, meal two instead of meal one" once meal
one went out on plate 1 and meal three is at the arm): what went out is served and cannot be changed (§3.6 leaves
it be), and the meal the person did not reject stays too. The meal said is served as a new one, on the next plate,
and the robot says why it does not change the plate at the arm."""
from __future__ import annotations

from dataclasses import replace

from nlu.semantics import Arg, Reading
from planner.dialogue import Scene
from planner.service_answers import carried_on
from sim2d.catalog import SMALL_NUMBER_WORDS


def past_the_arm(reading: Reading, scene: Scene) -> Reading | None:
    """The reading as a new meal, when it corrects one meal but rejects another that has gone on; else None."""
    rejected: Arg | None = getattr(reading.utterance, "rejected", None)
    ins, old = reading.resolved, reading.corrects
    if rejected is None or rejected.sem_type != "meal" or ins is None or old is None or ins.action != "deliver":
        return None
    meals = scene.at.meals
    meal = rejected.symbol or next((f"meal_{SMALL_NUMBER_WORDS.get(int(m), m) if m.isdigit() else m}"
                                    for m in reversed(rejected.ref.mods) if f"meal_{m}" in meals
                                    or m.isdigit() and f"meal_{SMALL_NUMBER_WORDS.get(int(m), m)}" in meals), None)
    if meal is None or meal not in meals or any(a.symbol == meal for a in old.args):
        return None
    went = [n for n, foods in carried_on(scene.at.facts).items() if sorted(foods) == sorted(meals[meal])]
    if not went:
        return None
    def name(symbol: str) -> str:
        return scene.labels.get(symbol, symbol.replace("_", " "))

    said = f"{name(meal)} went out already, on plate {went[-1]}, so I'll serve {name(ins.args[0].symbol or '')} " \
           f"on the next plate and keep {name(old.args[0].symbol or '')}." if old.args else ""
    return replace(reading, corrects=None, part=None, steps=[], remarks=[*reading.remarks, said[:1].upper() + said[1:]])
