"""A lesson's step of going back ("then head back", "come back again"): to where the robot was before the step
just said, read off the steps so far; said plainly as the going there, so it is taken, done and kept like any."""
from __future__ import annotations

from nlu import Context, Lexicon
from nlu.continuation import goes_back
from planner.teaching import Lesson, replay


def back_to(lesson: Lesson, text: str, lexicon: Lexicon) -> str | None:
    """The going back `text` says, as "go to the Alpha desk.", or None when it says no going back, or the steps
    so far went to fewer than two places (where the lesson began is no place it can name)."""
    if not goes_back(text):
        return None
    steps = replay(lesson.said, lexicon, Context(where=lesson.place), lenient=True)
    if not isinstance(steps, list):
        return None
    places = {e.symbol: e.label for e in lexicon.entities if e.sem_type == "location"}
    trail: list[str] = []
    for step in steps:
        ins = step.ins
        if ins is None:
            continue
        at = [a.symbol for a in ins.args if a.symbol in places]
        if not at and ins.action == "graspObject" and ins.args and ins.args[0].symbol:
            at = [lesson.place(ins.args[0].symbol) or ""]
        if at and at[-1] and (not trail or trail[-1] != at[-1]):
            trail.append(at[-1])
    if len(trail) < 2:
        return None
    return f"go to {places[trail[-2]] or 'the ' + trail[-2].replace('_', ' ')}."
