"""The steps said in one line of a lesson, and where they begin and end: split at commas and at "then", "next",
"after that"; closed by an ending that names the lesson or not ("..., and that's how you tidy up", "..., done")."""
from __future__ import annotations

from nlu import frame_words as F
from nlu import words as W
from nlu.ending_frames import named_end
from nlu.lexicon import Lexicon
from nlu.step_forms import prefix as _prefix

ENDS = (*W.LESSON_ENDS, *F.MORE_ENDS)
STEP_SPLIT = ("then", "and then", "next", "after that", "afterwards", "finally", "lastly", "and finally",
               "second", "secondly", "third", "thirdly", "last", "step two", "step three", "after")


def end_at(words: list[str]) -> int:
    """How many words at the start of `words` are an ending that names the lesson: a phrase of the tables, or
    one put together of their parts ("and so that was how we'd ...", nlu/ending_frames.py)."""
    return max(_prefix(words, ENDS), named_end(words))


def steps_start(rest: list[str]) -> int:
    """Where the steps begin after a lesson's name: at a comma or a word that opens them ("first", "by")."""
    for i in range(1, len(rest)):
        # "by" opens steps said as -ing forms ("by going to the desk"); "stop by the shop" is a name
        if rest[i] == "," or _prefix(rest[i:], W.LESSON_STEP_MARKS) and (rest[i] != "by" or _ing(rest[i + 1:])):
            return i
    return len(rest)


def _ing(words: list[str]) -> bool:
    return bool(words) and words[0].endswith("ing")


def line_steps(words: list[str]) -> tuple[tuple[str, ...], bool, list[str]]:
    """The steps said in one utterance, each as its own words (split at commas and at "then", "next", ...);
    whether an ending closes them ("..., and that's it"), and the name an ending gives them."""
    words = list(words)
    while words and (words[0] == "," or _prefix(words, W.LESSON_STEP_MARKS)):
        words = words[max(1, _prefix(words, W.LESSON_STEP_MARKS)):] if words[0] != "," else words[1:]
    ended, name = False, []
    for i in range(len(words)):
        n = end_at(words[i:])
        if n and i > 0:
            words, name, ended = words[:i], [w for w in words[i + n:] if w != ","], True
            break
        tail = " ".join(w for w in words[i:] if w != ",")
        # a one-word ending only after a comma or "and": "go to the hallway end" is no ending
        if i > 0 and tail in W.LESSON_DONE and (" " in tail or words[i - 1] in (",", "and")):
            words, ended = words[:i], True
            break
    while words and words[-1] in (",", "and", "so"):
        words = words[:-1]
    parts: list[list[str]] = [[]]
    i = 0
    while i < len(words):
        n = _prefix(words[i:], STEP_SPLIT) if i == 0 or words[i - 1] == "," or not parts[-1] else 0
        if words[i] == ",":
            parts.append([])
            i += 1
        elif n and parts[-1]:
            parts.append([])
            i += n
        else:
            parts[-1].append(words[i])
            i += 1
    steps = tuple(" ".join(p) for p in parts if p and " ".join(p) not in ("and", "then"))
    return steps, ended, name


def place_alone(words: list[str], lexicon: Lexicon) -> bool:
    """Whether `words` only name a thing of this world ("bridge", "the lab"), with no word new to the robot."""
    tokens = lexicon.tag(" ".join(w for w in words if w != ","))
    # one phrase: an article only at its start ("plate the soda" is a verb of the kitchen's plate, not a place)
    return bool(tokens) and all(t.kind in ("DET", "ADJ", "NAME", "NOUN", "FOOD", "OTHER") for t in tokens) \
        and all(t.kind != "DET" for t in tokens[1:])
