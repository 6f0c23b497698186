"""Whether an utterance, said while the one before it is still being planned, asks to stop or change it.

The REPL plans off its event loop; a long plan is stopped by a correction or a "stop" said meanwhile, and
anything else waits its turn. The utterance is read with the lexicon's own tagging (misspellings repaired,
"i mean" one token), not parsed: it is understood only once the planning it may stop has ended."""
from __future__ import annotations

from nlu.confirm import ASK_CORRECTION_BELOW
from nlu.lexicon import Lexicon
from nlu.words import EDIT_KINDS, editing_kinds

# Said first or last, these make a correction or a cancellation: editing and cancel terms, "not the Beta
# desk ...", "don't ...", "I said ...".
_AT_AN_END = frozenset(editing_kinds("term", "instead", "cancel", "rejects"))
_ANYWHERE = frozenset({"V_STOP", "INSTEAD"})
_AROUND = frozenset({"FILLER", "COMMA", "SKIP"})  # "uh, hmm, actually ...", "could you please stop"


def interrupts(text: str, lexicon: Lexicon) -> bool:
    """An editing, cancel, contrast or "don't" term at the start or the end, "instead", or a word for
    stopping anywhere."""
    return _stops_or_corrects(_kinds(text, lexicon))


def _kinds(text: str, lexicon: Lexicon) -> list[str]:
    return [t.kind for t in lexicon.tag(text) if t.kind not in _AROUND]


def _stops_or_corrects(kinds: list[str]) -> bool:
    return bool(kinds) and (kinds[0] in _AT_AN_END or kinds[-1] in _AT_AN_END or any(k in _ANYWHERE for k in kinds))


def heard_interrupts(text: str, confidence: float | None, lexicon: Lexicon) -> bool:
    """Whether an utterance heard while a plan is made stops the planning: as a typed one would (above), and
    only if it would be acted on without asking (nlu/confirm.py): a stop (a word for stopping, or editing
    terms alone: "wait!", "no, no") always, a correction when heard surely enough. A correction that would
    be asked about leaves the plan be: "no" to the question would otherwise have lost it."""
    kinds = _kinds(text, lexicon)
    if not _stops_or_corrects(kinds):
        return False
    stop = "V_STOP" in kinds or all(k in EDIT_KINDS for k in kinds)
    return stop or confidence is None or confidence >= ASK_CORRECTION_BELOW
