"""Answers to the robot's own questions: "Which block do you mean: the red block or the blue block?" answered by
a description ("the blue one") or by order ("the second", "the last one")."""
from __future__ import annotations

import re
from dataclasses import replace

from nlu import words as W
from nlu.context import Context
from nlu.grounding import resolve_instruction
from nlu.lexicon import Lexicon
from nlu.reference import resolve
from nlu.semantics import Arg, Instruction, Problem
from sim2d.catalog import SMALL_NUMBERS

# Words that pick by order from a list just offered: the index (from 0; -1 is the last).
_ORDER = {**{w: n - 1 for w, n in W.ORDINALS.items()}, "last": -1, "latter": -1, "former": 0, "final": -1,
          "1st": 0, "2nd": 1, "3rd": 2, "4th": 3}
_BY_ORDER = re.compile(rf"^(?:(?:no|yes|ok|okay|um|uh|oh|i mean|i meant|sorry)[, ]+)*(?:the |that )?(?:very )?"
                       rf"(?:number |option )?({'|'.join(map(re.escape, [*_ORDER, *SMALL_NUMBERS]))}|[1-9])"
                       rf"(?: one| block| thing| option| of (?:them|those))?(?:[, ]+please)?[.!]*$")
# Words around an answer that say nothing of the choice: "The second one, dear.", "ooh, the last one, I think".
_AROUND = re.compile(r"^(?:(?:ooh|oh|hmm|um|uh|er|erm|well|ah|so|ok|okay|yes|yeah|no|i mean|i meant|sorry|i'd say|i'll take)"
                     r"[,.!]*\s+)*|(?:[,.!]*\s+(?:dear|please|pls|i think|i guess|i suppose|thanks|thank you|sorry|"
                     r"obviously|of course|probably|maybe|i believe|mate|lol|then|surely|love|honey))*[,.!?]*$")
_NUMBERS = {**{w: n - 1 for w, n in SMALL_NUMBERS.items()}, **{str(n): n - 1 for n in range(1, 10)}}


def _answered(text: str) -> str:
    """The answer without the words around it that say nothing of the choice."""
    return _AROUND.sub("", text.strip().lower().replace("’", "'")).strip()


def by_order(text: str, question: Problem | None, lexicon: Lexicon) -> str | None:
    """'the second' while "Which ... : A, B or C?" waits: how the robot names the second of those it offered
    ("the blue block"); None when `text` picks nothing by order or no such question waits."""
    m = _BY_ORDER.match(_answered(text))
    if m is None or question is None or not question.candidates or question.pending is None:
        return None
    word = m.group(1)
    k = _ORDER.get(word, _NUMBERS.get(word))
    if k is None or (word in _NUMBERS and not re.search(r"\b(?:number|option)\b", text.lower()) and word != "one"):
        return None  # "two" alone is an amount, not a choice
    if word == "one" and not re.search(r"\b(?:number|option)\b", text.lower()):
        return None  # "the one" is no order
    if not -len(question.candidates) <= k < len(question.candidates):
        return None
    symbol = question.candidates[k]
    return next((e.label for e in lexicon.entities if e.symbol == symbol and e.label), None)


def picks_by_order(text: str) -> bool:
    """'the second one', said when no choice was offered: it picks from nothing."""
    m = _BY_ORDER.match(_answered(text))
    return m is not None and m.group(1) in _ORDER


def answer(question: Problem, part: Arg, lexicon: Lexicon, ctx: Context) -> Instruction | Problem:
    """The answer to "Which block do you mean: ...?" picks among the things the question named."""
    assert question.pending is not None
    ins, i = question.pending
    slot = ins.args[i]
    found = resolve(part.ref, slot.sem_type, lexicon.entities, ctx.discourse, head=slot.ref.head,
                    among=question.candidates)
    if isinstance(found, Problem) and part.ref.head:  # "milk" for "Which bin ...?": the milk bin, by its name
        named = replace(part.ref, head=None, mods=(*part.ref.mods, *part.ref.head.split()))
        by_name = resolve(named, slot.sem_type, lexicon.entities, ctx.discourse, head=slot.ref.head,
                          among=question.candidates)
        found = by_name if not isinstance(by_name, Problem) else found
    if isinstance(found, Problem):
        # Not one of those named: the person may have changed their mind ("Actually, the arch one").
        found = resolve(part.ref, slot.sem_type, lexicon.entities, ctx.discourse, head=slot.ref.head)
    if isinstance(found, Problem):
        return replace(found, pending=question.pending, corrects=question.corrects,
                       candidates=found.candidates or question.candidates)
    return resolve_instruction(ins, lexicon, ctx, {}, keep={i: found.symbol})
