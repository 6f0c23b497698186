"""Whether an utterance, said while the one before it is still being planned, asks to stop or change it.

The REPL plans off its event loop; a long plan is stopped by a correction or a "stop" said meanwhile, and
anything else waits its turn. This is read off the words alone, from the tables every layer uses, because
the utterance is understood only once the planning it may stop has ended."""
from __future__ import annotations

import re

from nlu import words as W

_OPENERS = (*W.EDITING_TERMS, *W.EVERYDAY_EDITING_TERMS, *W.CANCEL_TERMS, *W.DONT_WORDS, *W.SAID_TERMS)
_STOPS = tuple(word for word, (kind, _) in W.VERBS.items() if kind == "V_STOP")


def _words(text: str) -> list[str]:
    return re.findall(r"[a-z']+", text.lower().replace("’", "'"))


def _has(words: list[str], phrase: str, at: int | None = None) -> bool:
    want = phrase.split()
    n = len(want)
    spots = range(len(words) - n + 1) if at is None else [at if at >= 0 else len(words) - n]
    return any(0 <= i <= len(words) - n and words[i:i + n] == want for i in spots)


def interrupts(text: str) -> bool:
    """An editing term or cancel term at the start or the end, "instead", or a word for stopping."""
    words = _words(text)
    if not words:
        return False
    if any(_has(words, t, 0) or _has(words, t, -1) for t in _OPENERS):
        return True
    return any(_has(words, w) for w in (W.INSTEAD, *_STOPS))
