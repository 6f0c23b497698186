"""How the robot says, in plain words, what it undoes first and where things are: the facts stay in the trace."""
from __future__ import annotations

from typing import Callable

from nlu.semantics import Instruction
from planner.strips import Fact, Goal, fact_str

Name = Callable[[str], str]


def plural(noun_phrase: str) -> bool:
    """Whether a thing's name is plural ("the fries", "the pliers"), as English marks it: a last word ending
    in -s but not -ss, -us or -is ("the glass", "the cactus" are one)."""
    last = noun_phrase.split()[-1].lower() if noun_phrase.split() else ""
    return last.endswith("s") and not last.endswith(("ss", "us", "is"))


def be(noun_phrase: str) -> str:
    """'The fries are', 'the soda is'."""
    return f"{noun_phrase} {'are' if plural(noun_phrase) else 'is'}"


def listed(items: list[str]) -> str:
    return items[0] if len(items) == 1 else ", ".join(items[:-1]) + " and " + items[-1]


def undo_said(goal: Goal, name: Name, first: bool = True) -> str:
    """'First I'll put the red block back.': what an undo goal undoes, as things put back where they were
    (what the robot holds or set down that the new goal does not want); anything else by its facts. Not
    `first` when the undo is all there is to do ("undo that"): 'I'll put the red block back.'"""
    back: list[str] = []
    other: list[Fact] = []
    for f in sorted(goal.absent):
        thing = f[2] if f[0] == "holding" else f[1] if f[0] == "on" else None
        if thing is None:
            other.append(f)
        elif name(thing) not in back:
            back.append(name(thing))
    parts = [f"put {listed(back)} back"] if back else []
    parts += [f"undo {fact_str(f)}" for f in other]
    return f"{'First I' if first else 'I'}'ll {' and '.join(parts)}."


# "Undo that" after a task that changed only where the robot is (its pose is never undone, planner/undo.py).
NOTHING_UNDONE = "There was nothing to undo: that changed only where I am. Tell me where to go."


def nothing_undone(said: Instruction | None, undo: Goal | None) -> bool:
    """Whether an "undo that" found nothing the last task changed to put back."""
    return said is not None and said.action == "undo" and (undo is None or not (undo.holds or undo.absent))
