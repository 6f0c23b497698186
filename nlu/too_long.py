"""Lines too long to read, said so at once: before any reading, which takes time a word at a time.

A megabyte pasted at the prompt was read for minutes before the word limit (nlu/repair.py) was reached,
and a number of 4,301 digits is beyond what Python turns into an int (a lark VisitError stopped the robot).
Both are answered here, by counting, before the line is read at all."""
from __future__ import annotations

import re

from nlu.repair import MAX_WORDS

MAX_CHARS = 20 * MAX_WORDS  # characters: longer than any line of MAX_WORDS words a person types
MAX_DIGITS = 9  # a number of more digits is no distance, meal or count the robot can act on
_DIGITS = re.compile(r"\d{%d,}" % (MAX_DIGITS + 1))


def too_long(text: str) -> str | None:
    """What to reply to a line that is too long to read (or holds too long a number); None when it is not."""
    number = _DIGITS.search(text)
    if number is not None:
        digits = len(number.group())
        shown = number.group() if digits <= 20 else f"{number.group()[:12]}... ({digits:,} digits)"
        return f"The number {shown} is too long for me: I can use numbers of up to {MAX_DIGITS} digits."
    if len(text) > MAX_CHARS or len(text.split(None, MAX_WORDS)) > MAX_WORDS:
        return f"That is more than {MAX_WORDS} words; please say it in shorter parts."
    return None
