"""What the robot's primitives need and change, and the goal each instructed action stands for."""
from __future__ import annotations

from planner.actions import ActionSchema
from sim2d.catalog import GRID_MOVE, MOTIONS, TOOL_USES, ToolUse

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


def tool_schema(use: ToolUse) -> ActionSchema:
    """Working on a thing with a tool in hand, within reach at its place; what a tool did cannot be undone."""
    return ActionSchema(
        use.action,
        params=(("w", use.workpiece), ("t", use.tool), ("p", "place")),
        pre=("at robot ?p", "on ?w ?p", "holding robot ?t"),
        add=(use.goal_fact,),
        reversible=False,
        call=("w", "t"),
    )


PRIMITIVES.update({use.action: tool_schema(use) for use in TOOL_USES})

# An instructed action means reaching a state (paper §3.2: the goal is a state, the plan comes
# from the planner). Each template is bound with the instruction's arguments in order.
GOALS: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    # action: (parameters, facts that must hold)
    "goTo": (("?to",), ("at robot ?to",)),
    "approach": (("?to",), ("at robot ?to",)),
    "graspObject": (("?o",), ("holding robot ?o",)),
    "retrieveFrom": (("?o", "?p"), ("holding robot ?o",)),
    "placeObject": (("?o", "?p"), ("on ?o ?p", "handempty robot")),
    "raiseArm": ((), ("arm-up robot",)),
    # The tool stays in hand afterwards, so which tool was used can be seen in the state.
    **{use.action: (("?w", "?t"), (use.goal_fact, "holding robot ?t")) for use in TOOL_USES},
}

# Instructed actions whose goal is facts that must NOT hold: lowering the arm is the arm no longer up.
GOALS_ABSENT: dict[str, tuple[tuple[str, ...], tuple[str, ...]]] = {
    "lowerArm": ((), ("arm-up robot",)),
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
    GRID_MOVE: "move {0} {1}",
    **{use.action: use.goal_phrase for use in TOOL_USES},
    "deliver": "deliver {0}",
    # the plate's own (planner/plate_goals.py): a meal said with the plate is put on it once it is cleared
    "clearPlate": "clear {0}", "putBack": "put {0} back", "undo": "undo what I did", "sendPlate": "send {0} on",
    "raiseArm": "raise the arm",
    "lowerArm": "lower the arm",
    **{m.action: m.goal_phrase for m in MOTIONS},
}


def schemas_for(primitives: list[str]) -> list[ActionSchema]:
    """The planner's schemas for the primitives a world offers: each one's main schema and its variants."""
    return [s for p in primitives if p in PRIMITIVES for s in (PRIMITIVES[p], *VARIANTS.get(p, ()))]
