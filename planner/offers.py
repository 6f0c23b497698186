"""The second reader's offer (nlu/second_reader.py) put as a question: "Do you want me to put the coke on the
counter?"; a yes says the line it read again, a no asks what to do instead. What the line said that fills no
slot is named first, so the person knows what was and was not understood."""
from __future__ import annotations

from typing import Mapping

from nlu.semantics import Reading
from nlu.understand import ASK_INSTEAD
from planner.dialogue import Command, Confirm, Confirming, Note, Rehear, Reply
from planner.phrasing import describe


def offered(reading: Reading, labels: Mapping[str, str]) -> tuple[Command, ...] | None:
    if reading.proposal is None or reading.proposed is None or reading.problem is None:
        return None
    left = [w for w in reading.unknown]
    unread = f"I did not understand {_listed(left)}. " if left else ""
    # a move is offered in the words it was read from ("go north 3 steps"), the rest as the robot says tasks
    shown = reading.proposed if reading.proposal.action == "move" else describe(reading.proposal, labels)
    asked = f"{unread}Do you want me to {shown}?"
    return (Confirm(Confirming((Rehear(reading.proposed),), ASK_INSTEAD)), Note(f"asked: {asked}"), Reply(asked))


def _listed(words: list[str]) -> str:
    quoted = [f"'{w}'" for w in words]
    return quoted[0] if len(quoted) == 1 else ", ".join(quoted[:-1]) + " or " + quoted[-1]
