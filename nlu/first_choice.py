"""Going back to the first choice: "no, the first one was right", "go back to what I said before", "revert that",
"disregard the amendment". The last correction is undone (paper §3.6): what it replaced is said again as a
correction of what it put in its place. nlu keeps, in the discourse, each replacement the session made."""
from __future__ import annotations

import re

from nlu.context import Context
from nlu.semantics import Instruct, Instruction, Reading

_FIRST = r"(?:first|original|originally|initial|initially|before|b4|earlier|to begin with|in the first place|at the start)"
# Each a way of saying "what I said first, not the correction": matched anywhere in the line, lower case.
_BACK = tuple(re.compile(p) for p in (
    # "disregard the amendment", "undo the correction", "ignore my change", "scrap the new one"
    r"\b(?:revert|undo|disregard|ignore|cancel|scrap|drop|forget|reverse|take back) (?:that |the |my |your |this )?"
    r"(?:last )?(?:change|changes|correction|amendment|edit|new one|second one|update)\b",
    r"^(?:\w+ )*?revert(?: that| it| back| this)?(?: to (?:the |my |what )?.*)?$",  # "revert", "revert to the original destination"
    rf"\b(?:was|is|were|had it) (?:right|correct|fine|ok|okay|good|what i wanted|better)\b.*\b{_FIRST}\b",
    rf"\b{_FIRST}\b(?: \w+){{0,2}} (?:was|is|were) (?:right|correct|fine|ok|okay|good|what i wanted|better)\b",
    rf"\b(?:go|get|come|switch|change|revert|return|going|switching|head) back to (?:what|how|the one|my|the way)\b.*",
    rf"\bback to (?:the |my )?(?:original|first|initial|old|previous)\b",
    rf"\bback to\b.*\b(?:like|as) (?:i said|i had it|i asked|before|b4|at first)\b",
    rf"\b(?:stick|keep|go|stay) with (?:my|the|what i said) ?(?:very )?{_FIRST}\b",
    rf"\b(?:stick|keep|go|stay) with (?:what i said|my) (?:first|original|at first|before)\b",
    rf"\b(?:the one|what|as|like) i (?:said|asked for|told you|wanted|had) {_FIRST}\b",
    rf"\b(?:do|use|keep) what i (?:said|asked|told you)(?: you)? {_FIRST}\b",
    rf"\b(?:my|the) {_FIRST} (?:idea|choice|plan|answer|one|thing|instruction|command)\b(?: was| is)? (?:right|correct|fine|better|after all)\b",
))
# A line that goes back in space, not in what was said: "go back to where you were before".
_PLACE_BACK = re.compile(r"\bback to where\b|\bback where\b|\b(?:go|come|head|drive) back\s*$")


def goes_back_to_first(text: str) -> bool:
    """Whether `text` asks for what was said before the last correction."""
    said = " ".join(re.findall(r"[a-z0-9']+", text.lower().replace("’", "'")))
    return not _PLACE_BACK.search(said) and any(p.search(said) for p in _BACK)


def read_first_choice(text: str, ctx: Context) -> Reading | None:
    """'No, the first one was right': a correction of what the last correction put in place, by what it
    replaced; None when the line says no such thing, or what the last correction made is no longer the task."""
    if not ctx.discourse.replaced or ctx.teaching or not goes_back_to_first(text):
        return None
    old, new = ctx.discourse.replaced[-1]
    at = next((i for i in ctx.search_order() if ctx.parts[i] == new), None)
    if at is None:
        return None
    reading = Reading(said=text, utterance=Instruct(text=text, edit_terms=("no",), instruction=old), resolved=old,
                      corrects=new, part=at)
    reading.notes.append(f"back to what the last correction replaced: {old} for {new}")
    if at < len(ctx.parts) - 1:  # a part of a sequence: those after it as they were
        reading.steps = [old, *ctx.parts[at + 1:]]
    return reading


# "No, scratch that, the hammer was right.": the thing said to be right is the correction ("no, the hammer").
_NAMED_RIGHT = re.compile(r"(?:^|[,.;!] |^(?:\w+ ){0,3})(?P<x>(?:the|that|my) (?!first|original|one\b)[a-z' ]{2,40}?) "
                          r"(?:was|is|were|had it) (?:right|correct|fine|ok|okay|good|what i wanted|the right one)"
                          r"(?: after all| all along)?[.!]*$")


def named_as_right(text: str, ctx: Context) -> str | None:
    """'..., the hammer was right' while a correction stands: the line it means, 'no, the hammer'; else None."""
    if not ctx.discourse.replaced or ctx.teaching:
        return None
    m = _NAMED_RIGHT.search(text.lower().replace("’", "'").strip())
    return f"no, {m['x']}" if m else None


__all__ = ["goes_back_to_first", "named_as_right", "read_first_choice", "Instruction"]
