"""What the robot's primitives need and change, and the goal each instructed action stands for."""
from __future__ import annotations

from planner.actions import ActionSchema

# Keyed by primitive name; a world offers some of these and the session plans with those.
PRIMITIVES: dict[str, ActionSchema] = {
    "goTo": ActionSchema(
        "goTo",
        params=(("to", "place"),),
        add=("at robot ?to",),
        delete=("at robot ?any:place", "near robot ?any:object"),
    ),
    "graspObject": ActionSchema(
        "graspObject",
        params=(("o", "object"), ("p", "place")),
        pre=("at robot ?p", "on ?o ?p", "handempty robot"),
        add=("holding robot ?o",),
        delete=("on ?o ?p", "handempty robot"),
        call=("o",),
    ),
    "placeObject": ActionSchema(
        "placeObject",
        params=(("o", "object"), ("p", "place")),
        pre=("at robot ?p", "holding robot ?o"),
        add=("on ?o ?p", "handempty robot"),
        delete=("holding robot ?o",),
    ),
    "raiseArm": ActionSchema("raiseArm", add=("arm-up robot",)),
    "lowerArm": ActionSchema("lowerArm", delete=("arm-up robot",)),
    # Creeping up to the desk changes nothing the planner reasons about.
    "driveUntilObstacle": ActionSchema("driveUntilObstacle"),
}

# Other ways a primitive can be used, planned beside its main schema: picking up what lies on the floor
# near the robot (a dropped object). The world says `near` only for such objects, within a grasp's reach.
VARIANTS: dict[str, tuple[ActionSchema, ...]] = {
    "graspObject": (ActionSchema(
        "graspObject",
        params=(("o", "object"),),
        pre=("on-floor ?o", "near robot ?o", "handempty robot"),
        add=("holding robot ?o",),
        delete=("on-floor ?o", "near robot ?o", "handempty robot"),
    ),),
}

# Working on a thing with a tool in hand; what a tool did cannot be undone.
for _verb, _past in (("turnWith", "turned"), ("hitWith", "hit"), ("tightenWith", "tightened"), ("loosenWith", "loosened")):
    PRIMITIVES[_verb] = ActionSchema(
        _verb,
        params=(("w", "workpiece"), ("t", "tool"), ("p", "place")),
        pre=("at robot ?p", "on ?w ?p", "holding robot ?t"),
        add=(f"{_past} ?w ?t",),
        reversible=False,
        call=("w", "t"),
    )

# An instructed action means reaching a state (paper §3.2: the goal is a state, the plan comes
# from the planner). Each template is bound with the instruction's arguments in order.
GOALS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    # action: (parameters, facts that must hold)
    "goTo": (("?to",), ("at robot ?to",)),
    "approach": (("?to",), ("at robot ?to",)),
    "graspObject": (("?o",), ("holding robot ?o",)),
    "retrieveFrom": (("?o", "?p"), ("holding robot ?o",)),
    "placeObject": (("?o", "?p"), ("on ?o ?p", "handempty robot")),
    # The tool stays in hand afterwards, so which tool was used can be seen in the state.
    "turnWith": (("?w", "?t"), ("turned ?w ?t", "holding robot ?t")),
    "hitWith": (("?w", "?t"), ("hit ?w ?t", "holding robot ?t")),
    "tightenWith": (("?w", "?t"), ("tightened ?w ?t", "holding robot ?t")),
    "loosenWith": (("?w", "?t"), ("loosened ?w ?t", "holding robot ?t")),
}

# Actions the robot knows only as scripts (paper §4.1.2): without one it does not know how, and their
# GOALS entries only check what the script achieved.
NEEDS_SCRIPT = {"retrieveFrom", "approach"}

# How the robot says what it is asked to do ("go to the Beta desk").
GOAL_PHRASES: dict[str, str] = {
    "goTo": "go to {0}",
    "approach": "approach {0}",
    "graspObject": "pick up {0}",
    "retrieveFrom": "retrieve {0} from {1}",
    "placeObject": "put {0} on {1}",
    "move": "move {0} {1}",
    "turnWith": "turn {0} with {1}",
    "hitWith": "hit {0} with {1}",
    "tightenWith": "tighten {0} with {1}",
    "loosenWith": "loosen {0} with {1}",
    "deliver": "deliver {0}",
    "turn": "turn {0} {1}",
    "drive": "move {0} {1}",
    "face": "face {0}",
    "driveHeading": "go {0} {1}",
    "goThrough": "go through {0}",
    "takePicture": "take a picture",
}


def schemas_for(primitives: list[str]) -> list[ActionSchema]:
    """The planner's schemas for the primitives a world offers: each one's main schema and its variants."""
    return [s for p in primitives if p in PRIMITIVES for s in (PRIMITIVES[p], *VARIANTS.get(p, ()))]
