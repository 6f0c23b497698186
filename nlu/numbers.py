"""Numbers said in words ("twenty five", "one hundred and eighty", "a hundred") read as digits by text2num."""
from __future__ import annotations

from functools import lru_cache

from text_to_num import text2num

from nlu.decimals import fold, is_number
from sim2d.catalog import NUMBER_WORDS, SCALES

# "a hundred" is one hundred; text2num wants the "one".
_MULTIPLIERS = SCALES
_LONGEST = 8  # words in the longest number phrase worth trying ("nine hundred and ninety nine thousand ...")
# NUMBER_WORDS, the catalog's words numbers are made of, are read here so that a misspelt one can be read
# ("fourty") and a right one is never taken for another word ("five" is not "fine").
__all__ = ["NUMBER_WORDS", "as_digits"]


@lru_cache(maxsize=4096)
def _value(words: tuple[str, ...]) -> int | None:
    if not words or words[0] == "and" or words[-1] == "and":
        return None
    try:
        return int(text2num(" ".join(words), "en"))
    except (ValueError, TypeError):
        return None


def as_digits(words: list[str], keep: frozenset[int] = frozenset()) -> tuple[list[str], list[int]]:
    """The words with each number phrase as digits ('twenty five' -> '25'), and for each word out the index of
    the word in that it starts at. A lone "one" stays a word: it is also the anaphor ("the red one") and the
    grammar tells the two apart. Words at the indices in `keep` stay words (the "seven" of "seven up")."""
    out: list[str] = []
    origin: list[int] = []
    i = 0
    while i < len(words):
        origin.append(i)
        if i in keep:
            out.append(words[i])
            i += 1
            continue
        end = next((k for k in range(i, min(i + _LONGEST, len(words))) if k in keep), i + _LONGEST)
        span = ["one" if k == 0 and w == "a" else w for k, w in enumerate(words[i : end])]
        if span[0] == "one" and words[i] == "a" and not (len(span) > 1 and span[1] in _MULTIPLIERS):
            out.append(words[i])
            i += 1
            continue
        n = next((j for j in range(len(span), 0, -1) if _value(tuple(span[:j])) is not None), 0)
        if n == 0 or (n == 1 and words[i] == "one") or is_number(words[i]):
            out.append(words[i])
            i += 1
            continue
        value = _value(tuple(span[:n]))
        out.append(str(value))
        i += n
    return fold(out, origin)  # "seven point five", "seven and a half": one number, 7.5
