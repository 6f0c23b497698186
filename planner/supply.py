"""Whether the bins hold enough for every part of what was asked ("serve meal two four times", "meals one and
two and meal two again"): said before "OK." when they do not, since each part after the first is planned only
when it starts, and the robot would find out half way through the service."""
from __future__ import annotations

from collections import Counter
from collections.abc import Callable, Mapping, Sequence

from planner.belt import listed_names, on_plate
from planner.strips import Fact, Goal
from sim2d.catalog import SMALL_NUMBER_WORDS


def short_of(goals: Sequence[Goal], facts: frozenset[Fact], plate: str, homes: Mapping[str, str],
             label: Callable[[str], str]) -> str | None:
    """Why the bins cannot serve every goal in turn ('the grapes bin has only two left'), or None when they can
    (or the world keeps no count). A food on the plate at the arm counts only for the first part, and only
    when it stays there (no new plate)."""
    stock = {f[1]: int(f[2][1:]) for f in facts if f[0] == "stock"}
    if len(goals) < 2 or not stock:
        return None
    here = set(on_plate(facts, plate)) | {f[2] for f in facts if f[:2] == ("holding", "robot")}
    need: Counter[str] = Counter()
    for k, goal in enumerate(goals):
        new = any(f[0] == "at-arm" for f in goal.holds)
        need.update(f[1] for f in goal.holds if f[0] == "on" and f[2] == plate and (k or new or f[1] not in here))
    short = sorted({homes[f] for f, n in need.items() if f in homes and n > stock.get(homes[f], n)})
    if not short:
        return None
    said = []
    for n in sorted({stock[b] for b in short}, reverse=True):  # bins with as many left said together
        bins = [label(b) for b in short if stock[b] == n]
        count = f"only {SMALL_NUMBER_WORDS.get(n, str(n))}" if n else "none"
        said.append(f"{listed_names(bins)} {'has' if len(bins) == 1 else 'have'} {count} left")
    return f"I cannot do all of that: {listed_names(said)}."
