"""An answer to "Which bin do you mean: ...?" that picks a place by what is on it or in it: "the one with the
peaches in it", "the bin that has the soda", "the one where the milk is", "the one containing grapes". Read as the
name of the place offered that holds that thing now (or, when none does, the one named after it: "the peaches
bin" holds peaches when stocked)."""
from __future__ import annotations

import re

from nlu.context import Context
from nlu.lexicon import Entity, Lexicon
from nlu.semantics import Problem

_AROUND = r"(?:(?:oh|um|uh|er|well|ok|okay|yes|yeah|no|sorry|i mean|i meant|so|erm|hmm) )*"
_WHICH = r"(?:the |that |this )?(?:one|\w+)?"
_HAS = (r"(?:with|that has|which has|that's got|that has got|thats got|that got|having|containing|that contains|"
        r"which contains|holding|that holds|which holds|with the|full of|that's full of|where|that is full of)")
_THING = r"(?:the |a |some |those |them |these )?(?P<thing>[a-z' ]+?)"
_TAIL = r"(?: (?:in it|on it|inside|in there|on there|is|are|is in|are in|sits|is kept|lives|goes))?"
_POLITE = r"(?: (?:please|dear|thanks|thank you|i think|mate))*"
_ANSWER = re.compile(rf"^{_AROUND}{_WHICH} {_HAS} {_THING}{_TAIL}{_POLITE}$")


def _things(words: str, lexicon: Lexicon) -> list[Entity]:
    said = set(words.split()) - {"the", "a", "some", "one", "thing", "stuff"}
    return [e for e in lexicon.entities if e.sem_type != "location" and said
            and said <= {e.kind, *e.synonyms, *e.names, *e.descriptors, *e.label.lower().split()}]


def by_content(text: str, question: Problem | None, lexicon: Lexicon, ctx: Context) -> str | None:
    """The label of the place offered that holds the thing the answer names; None when `text` is no such answer,
    no such question waits, or no one place fits."""
    if question is None or not question.candidates or question.pending is None:
        return None
    m = _ANSWER.match(" ".join(re.findall(r"[a-z0-9']+", text.lower().replace("’", "'"))))
    if m is None:
        return None
    things = _things(m["thing"].strip(), lexicon)
    if not things:
        return None
    offered = [e for e in lexicon.entities if e.symbol in question.candidates]
    holds = {e.symbol for e in offered if any(ctx.where(t.symbol) == e.symbol for t in things)}
    if len(holds) != 1:  # none holds it now: the one named after it ("the peaches bin")
        holds = {e.symbol for e in offered if any(t.kind in e.label.lower().split() for t in things)}
    if len(holds) != 1:
        return None
    return next(e.label for e in offered if e.symbol in holds)
