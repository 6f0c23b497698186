"""Edits of the lesson being taught, heard only while a lesson goes on: "scratch that last step", "skip that",
"do that twice", "no, before that, approach the Beta desk" (words.py's LESSON_EDITS)."""
from __future__ import annotations

import re

from nlu import words as W
from nlu.lexicon import split_words
from nlu.semantics import EditLesson

# Words around an edit that carry nothing of it: editing terms, fillers, requests ("oops, undo that please").
_AROUND = frozenset({*(t for t in W.EDITING_TERMS if " " not in t), *W.FILLERS, "please", "ok", "okay", "robot",
                     "just", "oh", "nope", "hmm", "actually", "now", "then", "and", "sorry", "oops", "whoops"})
_KINDS = {" ".join(split_words(p)): kind for kind, phrases in W.LESSON_EDITS.items() for p in phrases}
_NUMBERS = {**W.TIMES_WORDS, **{f"{w} times": n for w, n in W.NUMBERS.items()}}
_TIMES = re.compile(r"^(?:(?:do|repeat) (?:that|it|that step|the last step) )?(?P<n>.+)$")


def lesson_edit(text: str) -> EditLesson | None:
    """The edit of the lesson `text` says, or None when it says something else (a step, say)."""
    words = _trimmed([w for w in split_words(text) if w != ","])
    said = " ".join(words)
    if said in _KINDS:
        return EditLesson(text=text, words=tuple(words), kind=_KINDS[said])
    times = _times(said)
    if times is not None:
        return EditLesson(text=text, words=tuple(words), kind="again", times=times)
    rest = _after_before_that(text)
    if rest:
        return EditLesson(text=text, words=tuple(words), kind="before", rest=rest)
    return None


def _trimmed(words: list[str]) -> list[str]:
    """Without the words around the edit, at either end."""
    while words and words[0] in _AROUND:
        words = words[1:]
    while words and words[-1] in _AROUND - {"then", "and"}:
        words = words[:-1]
    return words


def _times(said: str) -> int | None:
    """'do that twice', 'three times', 'do it 3 times': how often in all, or None."""
    found = _TIMES.match(said)
    if found is None:
        return None
    n = found.group("n")
    digits = re.fullmatch(r"(\d+) times", n)
    if digits:
        return int(digits.group(1)) if 1 < int(digits.group(1)) <= 10 else None
    return _NUMBERS.get(n) if _NUMBERS.get(n, 0) > 1 else None


def _after_before_that(text: str) -> str:
    """The correction after 'before that' (as typed, without the words that point at the step), or ''."""
    typed = re.sub(r"\s+", " ", text.replace(",", " , ")).strip()
    lower = typed.lower()
    words = lower.split(" ")
    start = 0
    while start < len(words) and words[start] in _AROUND | {","}:
        start += 1
    head = " ".join(words[start:])
    pointer = next((p for p in W.BEFORE_THAT if head.startswith(p + " ")), None)
    if pointer is None:
        return ""
    rest = typed.split(" ")[start + len(pointer.split(" ")):]
    while rest and rest[0] in (",", ":"):
        rest = rest[1:]
    joined = " ".join(rest).replace(" ,", ",")
    link = next((k for k in W.BEFORE_THAT_LINKS if joined.lower().startswith(k + " ")), None)
    return joined[len(link) + 1:] if link else joined
