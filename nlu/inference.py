"""Beyond the paper (§6): what a correction implies that its words do not say, and what the world says of
an instruction's words: the place a thing is taken from follows the thing; a tool is for some uses only."""
from __future__ import annotations

from dataclasses import replace
from typing import Callable

from nlu.lexicon import Entity, Lexicon
from nlu.reference import Discourse
from nlu.semantics import Arg, Instruction, Problem, Reading, Ref
from sim2d.catalog import TOOL_USES, ToolUse

# The tool uses by action, from the catalog: each is said as a verb and a gerund ("hit", "hitting").
_USES: dict[str, ToolUse] = {u.action: u for u in TOOL_USES}


def fit_for(action: str, lexicon: Lexicon) -> tuple[str, ...]:
    """The tools for this use: "another tool" than the hammer, to hit with, is the mallet."""
    return tuple(e.symbol for e in lexicon.entities if action in e.affords)


def _unfit_tool(ins: Instruction, lexicon: Lexicon) -> Entity | None:
    """The tool of a tool use that is not for that use, if the world says what its tools are for."""
    if ins.action not in _USES:
        return None
    symbols = {a.symbol for a in ins.args if a.sem_type == "tool"}
    tool = next((e for e in lexicon.entities if e.symbol in symbols), None)
    return tool if tool is not None and tool.affords and ins.action not in tool.affords else None


def refuse_unfit_tool(ins: Instruction, lexicon: Lexicon) -> Instruction | Problem:
    """'Hit the bolt with the screwdriver.': the verb was said, so the robot says what the tool is for."""
    tool = _unfit_tool(ins, lexicon)
    if tool is None:
        return ins
    uses = [_USES[a].verb for a in tool.affords if a in _USES]
    listed = ", ".join(uses[:-1]) + " or " + uses[-1] if len(uses) > 1 else uses[0]
    name = tool.label or tool.symbol
    return Problem(f"{name[:1].upper()}{name[1:]} is not for {_USES[ins.action].gerund}; I can {listed} with it.",
                   refused=ins)


def switch_to_the_tools_use(ins: Instruction, lexicon: Lexicon, reading: Reading) -> Instruction:
    """Beyond the paper (§6): "Hit the bolt with the hammer." "Actually, use the screwdriver." The verb was
    not said again, and a screwdriver is not for hitting: the robot does what it is for, its usual use."""
    tool = _unfit_tool(ins, lexicon)
    if tool is None:
        return ins
    new = tool.affords[0]
    name = tool.label or tool.symbol
    reading.notes.append(f"{name} is for {_USES[new].gerund}, not {_USES[ins.action].gerund}: {ins.action} → {new}")
    worked = {a.symbol for a in ins.args if a.sem_type == "workpiece"}
    piece = next((e.label or e.symbol for e in lexicon.entities if e.symbol in worked), "it")
    reading.remarks.append(f"{name[:1].upper()}{name[1:]} is not for {_USES[ins.action].gerund}, so I will "
                           f"{_USES[new].verb} {piece} with it.")
    return replace(ins, action=new, verb=_USES[new].verb)


def place_follows_object(ins: Instruction | Problem, changed: int, lexicon: Lexicon,
                         where: Callable[[str], str | None], discourse: Discourse) -> Instruction | Problem:
    """Beyond the paper (§6): "Retrieve the block from the Alpha desk." "No, the other one." The other block is
    on the Beta desk; the person means that block, so the place it is taken from follows it."""
    if isinstance(ins, Problem) or ins.action != "retrieveFrom" or ins.args[changed].sem_type != "object":
        return ins
    place_at = next((j for j, a in enumerate(ins.args) if a.role == "from" and a.sem_type == "location"), None)
    there = where(ins.args[changed].symbol or "")
    if place_at is None or there is None or there == ins.args[place_at].symbol:
        return ins
    e = next((x for x in lexicon.entities if x.symbol == there), None)
    if e is None:
        return ins
    discourse.mention(e)
    return ins.with_arg(place_at, replace(ins.args[place_at], ref=Ref(e.label or e.symbol), symbol=there))


def ask_for_tool(ins: Instruction, lexicon: Lexicon) -> Problem:
    """'What should I use?' for a tool use said without its tool, waiting on the tool's slot: "the spanner", the
    answer, fills it (and picks among the tools fit for the use)."""
    asked = replace(ins, args=(*ins.args, Arg("tool", Ref(""), "with")))
    return Problem("What should I use?", pending=(asked, len(ins.args)), candidates=fit_for(ins.action, lexicon))
