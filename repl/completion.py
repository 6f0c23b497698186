"""Completion that knows where it is: after "go to the" it offers the world's places, after "pick up the" its
things, spelt as the world spells them ("Beta desk"); elsewhere the robot's words and the meta-commands.
What is offered is read from the session each time (its lexicon and entities), so taught meals and another
world are offered at once."""
from __future__ import annotations

import re
from typing import Iterable

from prompt_toolkit.completion import Completer, Completion, WordCompleter
from prompt_toolkit.document import Document

from nlu import Entity
from repl.session import Session

# The lexicon's terminal before a noun phrase -> the kinds of entity the phrase names there.
PLACES = ("location",)
THINGS = ("object", "tool", "food", "workpiece")
SLOTS = {
    "TO": PLACES, "AT": PLACES, "FROM": PLACES, "ON": PLACES, "V_GO": PLACES, "V_MOVE": PLACES,
    "V_APPROACH": PLACES + THINGS,
    "V_PICK": THINGS, "UP": THINGS, "V_GRASP": THINGS, "V_GIVE": THINGS, "ME": THINGS, "V_PUT": THINGS,
    "V_TOOL": THINGS, "V_RETRIEVE": THINGS, "V_USE": THINGS, "WITH": ("tool",), "V_SWAP": THINGS,
    "V_DELIVER": ("meal",),
}
_DET = ("DET",)
_WORD = re.compile(r"\S+")


def spoken(entity: Entity) -> str:
    """How a person names it after "the": its label without the article, capitals kept ("Beta desk")."""
    return entity.label.removeprefix("the ")


def phrase_completions(session: Session, before: str) -> list[Completion]:
    """Names of what fits where the cursor is, completing the words typed since the slot began."""
    starts = [m.start() for m in _WORD.finditer(before)]
    if before and not before[-1].isspace():
        splits = starts[::-1]  # the partial phrase starts at one of the last few words
    else:
        splits = [len(before)]
        splits += starts[::-1]
    for at in splits[:4]:
        head, typed = before[:at], before[at:]
        kinds, article = _slot(session, head)
        if not kinds:
            continue
        found = []
        for e in session.entities:
            if e.sem_type not in kinds:
                continue
            name = spoken(e) if article or e.sem_type == "meal" else e.label
            if name.lower().startswith(typed.lower()) and name.lower() != typed.lower():
                found.append(Completion(name, start_position=-len(typed), display_meta=e.sem_type))
        if found:
            return found
    return []


def _slot(session: Session, head: str) -> tuple[tuple[str, ...], bool]:
    """What kinds of entity the words after `head` name, and whether "the" was said already."""
    tokens = [t for t in session.lexicon.tag(head) if t.kind != "COMMA"]
    if not tokens:
        return (), False
    article = tokens[-1].kind in _DET
    if article:
        tokens = tokens[:-1]
    if not tokens:
        return (), False
    return SLOTS.get(tokens[-1].kind, ()), article


class LiveCompleter(Completer):
    """Places and things where an instruction expects them; otherwise the robot's words and meta-commands."""

    def __init__(self, session: Session, commands: Iterable[str]) -> None:
        self.session = session
        self.commands = list(commands)

    def get_completions(self, document: Document, complete_event):  # type: ignore[no-untyped-def]
        before = document.text_before_cursor
        if not before.lstrip().startswith(":"):
            found = phrase_completions(self.session, before)
            if found:
                yield from found
                return
        words = self.session.lexicon.vocabulary() + [f":{c}" for c in self.commands]
        yield from WordCompleter(words, ignore_case=True, WORD=True).get_completions(document, complete_event)
