"""Going on after a stop: "Stop." ... "Keep going." goes on with what the stop dropped, while it is recent.

A halt ("Wait.") keeps the task paused and "go on" resumes it; a stop drops every goal, so going on asks for
the parts it dropped again: a relative move (a turn, a drive) goes on to where it was going from where it
began, as a correction of it would; anything else is planned again from where the robot is."""
from __future__ import annotations

from nlu.semantics import Reading
from planner.dialogue import Command, Conversation, Note, Reply, Scene
from planner.instructing import Planning, instruct

# Seconds of the world's clock after a stop within which "keep going" still means what was stopped.
RECENT_STOP = 120.0


def go_on_after_stop(scene: Scene, talk: Conversation, planner: Planning) -> tuple[Command, ...] | None:
    """The commands that go on with what the last stop dropped; None when nothing was stopped recently."""
    stopped = [p for p in talk.stopped if p in talk.parts]
    if not stopped or scene.time - talk.stopped_at > RECENT_STOP or scene.pending:
        return None
    first = talk.parts.index(stopped[0])
    said = [p.said for p in stopped]
    told = said[0]
    if told.relative:  # from where it began: the rest of the turn or the drive, not all of it again
        reading = Reading(said="keep going", corrects=told, part=first, steps=said if len(said) > 1 else [])
    else:
        reading = Reading(said="keep going", resolved=told, steps=said if len(said) > 1 else [])
    acted = instruct(reading, said, scene, talk, planner)
    commands = tuple(c for c in acted.commands if not isinstance(c, Note))  # notes of a reading not kept
    if not acted.ok:
        return (*commands, Reply("I cannot go on."))
    names = " and then ".join(p.task.description for p in stopped)
    return tuple(Reply(f"OK, going on with {names}.") if isinstance(c, Reply) and c.text.startswith("OK")
                 else c for c in commands)
