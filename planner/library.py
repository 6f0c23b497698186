"""What the robot's primitives need and change, and the goal each instructed action stands for."""
from __future__ import annotations

from planner.actions import ActionSchema

# Keyed by primitive name; a world offers some of these and the session plans with those.
PRIMITIVES: dict[str, ActionSchema] = {
    "goTo": ActionSchema(
        "goTo",
        params=(("to", "place"),),
        add=("at robot ?to",),
        delete=("at robot ?any:place",),
    ),
}

# An instructed action means reaching a state (paper §3.2: the goal is a state, the plan comes
# from the planner). Each template is bound with the instruction's arguments in order.
GOALS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    # action: (parameters, facts that must hold)
    "goTo": (("?to",), ("at robot ?to",)),
}

# How the robot says what a goal is for ("be at the Beta desk").
GOAL_PHRASES: dict[str, str] = {
    "goTo": "go to {0}",
}
