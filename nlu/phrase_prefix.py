"""Which phrase of a table opens a list of words: asked of every utterance against tables of hundreds of
phrases (the lessons' openings and endings), so each table's phrases are split and indexed once a process."""
from __future__ import annotations

from functools import cache


def opening_length(words: list[str], phrases: tuple[str, ...]) -> int:
    """How many words the longest of `phrases` that opens `words` has (0: none does)."""
    if not words:
        return 0
    found = [len(p) for p in _by_first_word(phrases).get(words[0], ()) if words[: len(p)] == p]
    return max(found, default=0)


@cache
def _by_first_word(phrases: tuple[str, ...]) -> dict[str, list[list[str]]]:
    """Each phrase's words, by its first word (a phrase of no words opens nothing)."""
    index: dict[str, list[list[str]]] = {}
    for p in phrases:
        words = p.split()
        if words:
            index.setdefault(words[0], []).append(words)
    return index
