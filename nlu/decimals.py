"""Numbers with a fraction, as people say them: "2.5", "seven point five", "seven and a half", "half a metre",
"a metre and a half", "two and a quarter" -- one number each ("7.5"), so that a length or an angle keeps its
fraction instead of being read as two numbers ("7 5"). The words of a fraction are one table."""
from __future__ import annotations

import re

from nlu import words as W

# "and a half" and its kin: the word -> the part of one it adds
FRACTIONS = {"half": 0.5, "quarter": 0.25}
# The words a number with a fraction is made of: never read as a misspelling of another word ("half" is no "hall").
FRACTION_WORDS = frozenset({*FRACTIONS, "point"})
NUMBER = re.compile(r"\d+(?:\.\d+)?")
_UNIT_WORDS = frozenset({*W.UNITS, *W.DEGREE_WORDS})
# "2,5 metres", as written where a comma is the decimal sign: a comma between digits before a unit
_COMMA_DECIMAL = re.compile(r"(?<![\d,])(\d+),(\d{1,2})(?=\s*(?:%s)\b)" % "|".join(
    sorted((re.escape(u) for u in _UNIT_WORDS), key=len, reverse=True)))


def is_number(word: str) -> bool:
    """A number in digits, whole or with a fraction ("7", "7.5")."""
    return NUMBER.fullmatch(word) is not None


def number_value(word: str) -> int | float:
    """A number's value: whole numbers stay whole ("3 steps"), fractions keep theirs."""
    value = float(word)
    return int(value) if value.is_integer() and "." not in word else value


def with_decimal_points(text: str) -> str:
    """The text with a comma used as the decimal sign written as a point ("2,5 metres": 2.5 metres)."""
    return _COMMA_DECIMAL.sub(r"\1.\2", text)


def _text(value: float) -> str:
    return f"{value:g}"


def _whole(word: str) -> float | None:
    if word in ("a", "an", "one"):
        return 1.0
    return float(word) if is_number(word) else None


def fold(words: list[str], origin: list[int]) -> tuple[list[str], list[int]]:
    """The words (number words already digits) with each number said with its fraction as one number; `origin`
    follows, each number's index being where it started."""
    out: list[str] = []
    at: list[int] = []
    i = 0
    while i < len(words):
        word, nxt = words[i], words[i + 1 : i + 6]
        whole = _whole(word)
        digits = _point_digits(nxt) if is_number(word) else 0
        if digits:  # "seven point five", "2 point 2 5": the digits after the point said one by one
            out.append(f"{word}.{''.join(nxt[1 : 1 + digits])}")
            skip = 1 + digits
        elif whole is not None and nxt[:2] == ["and", "a"] and nxt[2:3] and nxt[2] in FRACTIONS and word != "a":
            out.append(_text(whole + FRACTIONS[nxt[2]]))  # "seven and a half"
            skip = 3
        elif word == "half" and nxt[:1] in (["a"], ["an"]) and nxt[1:2] and nxt[1] in _UNIT_WORDS:
            out.append("0.5")  # "half a metre"
            skip = 1
        elif whole is not None and nxt[:1] and nxt[0] in _UNIT_WORDS and nxt[1:3] == ["and", "a"] and \
                nxt[3:4] and nxt[3] in FRACTIONS:
            out.extend([_text(whole + FRACTIONS[nxt[3]]), nxt[0]])  # "a metre and a half"
            at.append(origin[i])
            skip = 4
        else:
            out.append(word)
            skip = 0
        at.append(origin[i])
        i += 1 + skip
    return out, at


def _point_digits(after: list[str]) -> int:
    """How many single digits follow "point" at the start of `after` (0 when it does not start so)."""
    if not after or after[0] != "point":
        return 0
    if len(after) > 1 and re.fullmatch(r"\d\d+", after[1]):
        return 1  # "seven point twenty five"
    n = 0
    while 1 + n < len(after) and re.fullmatch(r"\d", after[1 + n]):
        n += 1
    return n
