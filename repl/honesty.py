"""The honest acknowledgement, checked: "OK." is said only when something changed -- a goal taken (even one that
holds already), a task cancelled or replaced (a correction applied), a stop or a halt done, a lesson begun or
taken a step further, something learnt or forgotten. `doinstead fuzz` and the tests drive the real Session
through `said_honestly`, which says what was wrong, or None.

What counts as a change is read off the session itself, never off the reading: the goal manager's events
during the line and the state a line can change (the tasks pending, the pause, the lesson, what is known)."""
from __future__ import annotations

from repl.session import Session

ACK = "OK."
# The goal manager's and the knowledge's events that are a change of goals or actions.
CHANGES = frozenset({"goal", "queued", "plan", "undo-goal", "cancelled", "halted", "learned", "forgot", "achieved"})


def _state(s: Session) -> tuple[object, ...]:
    """What a line can change besides what is reported as an event."""
    return (tuple(id(t) for t in s.goals.pending()), s.goals.paused, s.talk.lesson, s.talk.shown, s.talk.halted,
            tuple(sorted(s.scripts)), tuple(sorted(s.known.store.meals.items())))


def said_honestly(s: Session, text: str) -> tuple[list[str], str | None]:
    """Say `text` to the session; its replies, and what was dishonest about them (None: nothing)."""
    before, start = _state(s), len(s.log)
    replies = s.say(text)
    events = {e.kind for e in s.log[start:]}
    if ACK not in replies or events & CHANGES or _state(s) != before:
        return replies, None
    why = s.readings[-1].notes if s.readings else []
    return replies, f"'OK.' with nothing changed for {text[:80]!r} (world {s.world_name}; {'; '.join(why) or 'no notes'})"
