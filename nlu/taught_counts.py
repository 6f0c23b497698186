"""A taught task asked for more than once (issue 23): "bunny hop twice", "do the bunny hop three times", "do 2 bunny
hops", "sweep the hallway twice, please". A verb taught with no things has no slot for a count, so the count is how
many times the task is done: the line is said again as the task that many times, one after the other ("bunny hop,
then bunny hop"). A count a lesson's name took as a thing ("hop north 3 times") is left to it."""
from __future__ import annotations

from nlu import words as W
from nlu.lexicon import Lexicon
from nlu.step_forms import lesson_words

_TIMES = {"once": 1, "twice": 2, "thrice": 3}
_MOST = 5  # more than this is no errand a person asks for so ("do it 40 times"): left as said
_POLITE = ("please", "pls", "thanks", "now", ",", "for", "me")


def _count(word: str) -> int | None:
    if word.isdigit():
        return int(word)
    n = W.NUMBERS.get(word)
    return int(n) if n is not None else None


def _bare(words: list[str], lexicon: Lexicon) -> list[str] | None:
    """`words` when they say a taught verb of no things, maybe after a light verb and an article; else None."""
    for phrase, verb in lexicon.taught.items():
        p = phrase.split()
        if verb.arity:
            continue
        for lead in (0, 1, 2):
            rest = words[lead:]
            if rest == p and all(w in (*W.LIGHT_VERBS, *W.LIGHT_ARTICLES) for w in words[:lead]):
                return p
    return None


def repeated_use(text: str, lexicon: Lexicon) -> str | None:
    """The line as the taught task said that many times ("bunny hop, then bunny hop"), or None when it says no
    count of a taught task of no things."""
    if not lexicon.taught:
        return None
    words = [w for w in lesson_words(text) if w not in ("?", "!", ".")]
    while words and words[-1] in _POLITE:
        words = words[:-1]
    times, task = None, None
    if words[-1:] and words[-1] in _TIMES:  # "bunny hop twice"
        times, task = _TIMES[words[-1]], words[:-1]
    elif len(words) > 2 and words[-1] == "times" and _count(words[-2]) is not None:  # "... three times"
        times, task = _count(words[-2]), words[:-2]
    else:  # "do 2 bunny hops": the count before the name, the name's last word as a plural
        at = next((i for i, w in enumerate(words) if _count(w) is not None), None)
        if at is not None and at <= 1 and words[-1].endswith("s") and len(words) > at + 1:
            times, task = _count(words[at]), [*words[:at], *words[at + 1:-1], words[-1][:-1]]
    if times is None or task is None or not 1 < times <= _MOST:
        return None
    name = _bare(task, lexicon)
    return ", then ".join([" ".join(name)] * times) if name is not None else None
