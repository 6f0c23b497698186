"""The question the robot asked and still waits on: what it waits for when input ends, and what it asks again when
talk ("Thanks.") comes instead of the answer."""
from __future__ import annotations

from nlu.understand import ASK_INSTEAD
from planner.dialogue import Conversation


def open_question(talk: Conversation, paused: bool) -> str | None:
    """The question waiting for its answer, as the robot asked it; None when it asked nothing or stopped waiting.
    A halt asks "What should I do instead?" only while the task stays halted (`paused`)."""
    if talk.question is not None and talk.question.reply.rstrip().endswith("?"):
        return _last_sentence(talk.question.reply)
    if talk.halted and paused:
        return ASK_INSTEAD
    return None


def _last_sentence(text: str) -> str:
    """"I don't know which one. Which desk do you mean: ...?" -> the question itself."""
    cut = max(text.rfind(". ", 0, len(text) - 1), text.rfind("! ", 0, len(text) - 1))
    return text[cut + 2:] if cut >= 0 else text
