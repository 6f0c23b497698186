"""The question the robot asked and still waits on: what it waits for when input ends, and what it asks again when
talk ("Thanks.") comes instead of the answer; and, once it waits on none, the halted task going on."""
from __future__ import annotations

from nlu.understand import ASK_INSTEAD
from planner.dialogue import Ask, Cancel, CancelAll, Command, Confirm, Conversation, GoOn, Pause, Replace, Resume, Scene, \
    Submit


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


def going_on(commands: tuple[Command, ...], scene: Scene) -> tuple[Command, ...]:
    """A correction taken ("OK.") while the robot stands halted that changed only tasks waiting ("Wait." ...
    "Actually, the Beta desk." of the task queued last): the halted one goes on. Left halted with no question
    asked, the robot would stand without a word for ever (found by `doinstead soak`)."""
    current = scene.current
    if not scene.paused or current is None or not any(isinstance(c, (Submit, Replace, Cancel)) for c in commands):
        return commands
    if any(isinstance(c, (Confirm, Pause, CancelAll, Resume)) or isinstance(c, Ask) and c.question for c in commands):
        return commands  # asked again, halted again, or stopped: it goes on waiting, or has nothing to go on with
    if any(isinstance(c, Replace) and c.old is current or isinstance(c, Cancel) and c.task is current for c in commands):
        return commands  # the halted task itself was replaced or dropped
    return (*commands, GoOn())
