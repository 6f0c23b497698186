"""A conversation said to a fresh session line by line, the world run until idle after each: the helper the
tests of taught verbs share."""
from __future__ import annotations

from repl.session import Session

STEPS = 400  # simulated seconds each line may run


def talk(world: str, *lines: str) -> tuple[Session, list[str]]:
    """The session after `lines`, and every reply said, in order."""
    session = Session(world)
    replies: list[str] = []
    for line in lines:
        replies += session.say(line)
        session.run_until_idle(STEPS)
    return session, replies


def said_meanwhile(world: str, lines: list[str], wait: float = 1.0) -> tuple[list[str], frozenset]:
    """Each line said `wait` simulated seconds after the one before (a correction arrives mid-action), then the
    world run until idle: the replies to the last line, and the facts at the end."""
    s = Session(world)
    replies: list[str] = []
    for i, line in enumerate(lines):
        if i:
            s.advance(wait)
        replies = s.say(line)
    s.run_until_idle(120)
    return replies, s.facts()


def replies_each(world: str, lines: list[str], limit: float = 200) -> tuple[Session, list[list[str]]]:
    """The session after `lines`, each said once the one before has run until idle, and each line's replies."""
    session = Session(world)
    replies = []
    for line in lines:
        replies.append(session.say(line))
        session.run_until_idle(limit)
    return session, replies
