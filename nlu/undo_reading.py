""""Undo that", in every world (paper §3.6; issue 26): what the last task did is undone, as a correction of it to
do nothing -- the planner's undo goal puts back what it changed that nothing now wants. While a task is under way,
it is that task that is undone. In a lesson, "undo that" edits the lesson instead (nlu/lesson_edits.py)."""
from __future__ import annotations

import re
from typing import Callable

from nlu.context import Context
from nlu.lexicon import Lexicon
from nlu.plate_clearing import reading_of, said_whole
from nlu.semantics import Instruction, Problem, Reading

Read = Callable[[str], Reading]

_UNDO = (r"undo(?: (?:that|it|this|that one|that last one|what you (?:just )?did|what you (?:just )?done|the last "
         r"(?:one|thing|task|step|move|bit)|your last (?:one|thing|task|move|step|action)|that last (?:thing|task|move|"
         r"step|bit)|all that|everything you just did))?(?: (?:again|for me))?"
         r"|take (?:that|it) back|put (?:it|that|everything|things|it all) back (?:the way|how|as) (?:it|they) (?:was|were)"
         r"|(?:go|set it|get it) back to how it was|can you undo(?: that| it)?|(?:could|would) you undo(?: that| it)?")


def _words(text: str) -> str:
    return " ".join(re.findall(r"[a-z0-9']+", text.lower().replace("’", "'")))


def read_undo(text: str, lexicon: Lexicon, ctx: Context, read: Read) -> Reading | None:
    """The undoing `text` asks for, or None when it asks none (or a lesson is being taught: its edit)."""
    if ctx.teaching or not said_whole(_UNDO, _words(text)):
        return None
    if not ctx.parts:
        return Reading(said=text, problem=Problem("There is nothing to undo: I have not done anything yet."))
    at = ctx.under_way if ctx.under_way is not None and ctx.under_way < len(ctx.parts) else len(ctx.parts) - 1
    return reading_of(text, Instruction("undo", (), verb="undo"), ctx, at)
