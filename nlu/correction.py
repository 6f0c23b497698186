"""Corrections across utterances: confirmation by shared structure, and substitution by type and head noun."""
from __future__ import annotations

from nlu.semantics import Arg, Instruct, Instruction
from sim2d.catalog import GRID_MOVE, MOTION_ACTIONS

# Direction and distance always travel together in a move; they are not "shared structure" on their own.
_NOT_STRUCTURE = ("direction", "distance", "angle", "heading", "sense")
# Ways of getting somewhere are one structure: "Turn right ninety degrees." ... "No, face north."
_MOTION = frozenset(MOTION_ACTIONS) | {GRID_MOVE, "goTo"}


def shares_structure(old: Instruction, new: Instruction) -> bool:
    """A flagged correction corrects an instruction only if they share the action or an argument type (§3.3)."""
    if old.action == new.action or {old.action, new.action} <= _MOTION:
        return True
    old_types = {a.sem_type for a in old.args} - set(_NOT_STRUCTURE)
    return bool(old_types & {a.sem_type for a in new.args})


def is_correction(utt: Instruct, old: Instruction | None) -> bool:
    """Flagged by an editing term (or an inline "instead of") and confirmed by structure."""
    if old is None or not utt.flagged_correction:
        return False
    return shares_structure(old, utt.instruction)


def slots_to_try(old: Instruction, part: Arg) -> list[int]:
    """Which of the old instruction's slots a partial correction may replace, most recent first (§4.1.3):
    an ellipsis keeps its preposition ("from the blue table" replaces the from-slot); a placeholder
    ("use the Beta desk") may replace any slot, its type deciding."""
    order = list(range(len(old.args) - 1, -1, -1))
    if part.role is not None:
        same_role = [i for i in order if old.args[i].role == part.role]
        if same_role:
            return same_role
    return [i for i in order if old.args[i].sem_type not in _NOT_STRUCTURE]


def tool_kept(old: Instruction | None, new: Instruction) -> Instruction | None:
    """'I meant turn it, not loosen it' after 'loosen the bolt with the screwdriver': a correction of the verb
    that names no tool keeps the one the corrected step was said with; None when there is none to keep."""
    tool = next((a for a in (old.args if old is not None else ()) if a.sem_type == "tool" and a.symbol), None)
    if old is None or tool is None or any(a.sem_type == "tool" for a in new.args):
        return None
    if not new.args:  # "Not loosen. Tighten.": the verb alone, said of the same thing with the same tool
        return Instruction(new.action, old.args, new.verb, new.swaps)
    return Instruction(new.action, (*new.args, tool), new.verb, new.swaps)


def inherit_heads(old: Instruction, new: Instruction) -> dict[int, str]:
    """'one' in a corrected instruction stands for the head noun of the same-typed slot it corrects."""
    heads: dict[int, str] = {}
    for i, arg in enumerate(new.args):
        if arg.ref.head is None and arg.ref.pronoun == "one":
            match = next((a for a in old.args if a.sem_type == arg.sem_type and a.ref.head), None)
            if match is not None and match.ref.head is not None:
                heads[i] = match.ref.head
    return heads
