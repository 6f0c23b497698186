"""How the robot says things back: an instruction, where it is, what it is doing, what a picture shows."""
from __future__ import annotations

from typing import Literal, Mapping

from nlu.semantics import Arg, Instruction
from planner.library import GOAL_PHRASES
from planner.strips import Fact

# "Stop." or "No no no!" with nothing under way, waiting or paused: no stop is done, so no "OK." (issue 24)
NOTHING_TO_STOP = "I wasn't doing anything, so there is nothing to stop. What would you like me to do?"


def describe(ins: Instruction, labels: Mapping[str, str], generic: bool = False) -> str:
    """How the robot says an instruction; generic: things to pick up become "something" (Scenario 2)."""
    said = [
        "something" if (generic and a.sem_type == "object") or a.ref.pronoun == "something"
        else _measure(a) if a.sem_type in ("distance", "angle", "heading", "sense") and ins.action != "move"
        else labels.get(a.symbol or "", a.symbol or a.ref.words)
        for a in ins.args
    ]
    if ins.action not in GOAL_PHRASES and ins.verb:  # a verb taught: its words, then its things, then what it swaps
        return " ".join([ins.verb, *(f"{a.role} {w}" if a.role else w for a, w in zip(ins.args, said)),
                         *(("and " if k else "with ") + labels.get(n, n) + (f" instead of {labels.get(o, o)}" if o else "")
                           for k, (n, o) in enumerate(ins.swaps))])
    template = GOAL_PHRASES.get(ins.action, ins.action)
    if ins.action == "putBack" and len(said) > 1:  # "put the soda and the fries back"
        said, template = [", ".join(said[:-1]) + " and " + said[-1]], GOAL_PHRASES["putBack"]
    if ins.action == "deliver" and len(said) > 1:  # the plate said: "make room for meal three"
        template = "clear {1} and deliver {0}"
    if template.count("{") > len(said):
        template = template.split(" from ")[0]  # "retrieve something" without its place
    if template.count("{") > len(said):  # "turn the bolt" without its tool, in a lesson or a negation
        template = template.split(" with ")[0].split(" on ")[0]
    if template.count("{") > len(said):  # "face {0}" said with no heading ("... to face maybe"): named vaguely
        said = [*said, *["somewhere" if ins.action in ("goTo", "face") else "something"] * (template.count("{") - len(said))]
    text = template.format(*said)
    for new, old in ins.swaps:
        if new:
            text += f" with {labels.get(new, new)} instead of {labels.get(old, old)}"
    gone = [labels.get(old, old) for new, old in ins.swaps if not new]  # no new food: left out ("skip the milk")
    if gone:
        text += " without " + (gone[0] if len(gone) == 1 else ", ".join(gone[:-1]) + " or " + gone[-1])
    return text


def _measure(a: Arg) -> str:
    """How a distance, angle, heading or sense is said back: as the person said it, or what was assumed."""
    if a.ref.words:
        return a.ref.words
    return {"angle": f"{a.symbol} degrees", "distance": "1 metre"}.get(a.sem_type, a.symbol or "")


def answer(about: Literal["where", "what"], doing: str | None, facts: frozenset[Fact], labels: Mapping[str, str],
           robot: tuple[float, float]) -> str:
    """'What are you doing?' (`doing`: the running task's description) / 'Where are you?'."""
    if about == "what":
        return f"I am going to {doing}." if doing else "Nothing."
    at = [labels.get(f[2], f[2]) for f in facts if f[:2] == ("at", "robot")]
    room = [labels.get(f[2], f[2]) for f in facts if f[:2] == ("in", "robot")]
    if at and room and room[0] not in at:
        return f"I am at {at[0]}, in {room[0]}."
    if at:
        return f"I am at {at[0]}."
    if room:
        return f"I am in {room[0]}."
    x, y = robot
    return f"I am at ({x:.1f}, {y:.1f})."


def what_was_seen(seen: tuple[str, ...], labels: Mapping[str, str]) -> str:
    """The picture just taken, in words: what is in view, nearest first."""
    if not seen:
        return "I took a picture; nothing I know is in view."
    names = [labels.get(x, x.replace("_", " ")) for x in seen]
    listed = ", ".join(names[:-1]) + " and " + names[-1] if len(names) > 1 else names[0]
    return f"I took a picture. I see {listed}."
