"""A lesson named as a thing is named, not as a verb phrase: "that's called red shuffle", "that's a red run", "and
that's how we do a desk swap", "there you have it, the coffee run", "here's how I do rounds". The words (an article,
a possessive or a light verb before them left out) are the lesson's name, and it takes no things; it is asked for as
"Do the red shuffle.", "Red shuffle, please." (nlu/use_frames.py's light uses)."""
from __future__ import annotations

from nlu import words as W
from nlu.casual_words import LIGHT_VERBS
from nlu.lesson_names import NAME_ARTICLES, as_digits
from nlu.lexicon import Lexicon, getAllLemmas
from nlu.semantics import Instruction
from nlu.taught import action_name

# Said of how a lesson is, not what it is called: "this is super easy", "it's kinda chill", "a fun one".
EVALUATIONS = frozenset((
    "easy", "simple", "fun", "chill", "hard", "tricky", "cool", "important", "quick", "great", "nice", "super",
    "so", "very", "really", "kinda", "pretty", "one", "thing", "bit", "part", "way", "stuff", "good", "lovely",
    "fine", "basic", "new", "old", "little", "short", "neat", "awesome", "boring", "silly", "funny", "handy",
    "useful", "tough", "difficult", "cute", "favourite", "favorite", "lol", "ez", "something", "everything",
    "it", "that", "this", "all", "done", "how", "what", "why", "where", "when", "because", "not", "finished",
    "over", "right", "correct", "wrong", "ok", "okay", "enough", "end", "start", "beginning", "lesson", "step",
    "steps", "procedure", "demonstration", "demo", "routine", "idea", "one's", "ones", "me", "you",
))
# The most words a name said as a thing's has ("the big red block shuffle").
_MOST = 4


def noun_name(words: list[str], lexicon: Lexicon) -> Instruction | None:
    """The lesson `words` name as a thing's name ("a red transfer" -> redTransfer(), said "red transfer"); None
    when they are no such name: a thing of this world ("the red block"), how the lesson was ("super easy"), or
    words that are no name's ("it", "all")."""
    words = [w for w in words if w != ","]
    n = next((len(v.split()) for v in sorted(LIGHT_VERBS, key=lambda v: -len(v))
              if words[:len(v.split())] == v.split()), 0)
    words = words[n:]
    while words and words[0] in NAME_ARTICLES:
        words = words[1:]
    words = as_digits(words)
    if not words or len(words) > _MOST or not all(w.replace("-", "").isalnum() for w in words):
        return None
    if words[-1] in EVALUATIONS or all(w in EVALUATIONS for w in words) or " ".join(words) in W.LESSON_NOT_NAMES:
        return None
    tokens = [t for t in lexicon.tag(" ".join(words)) if t.kind not in ("COMMA", "SEQ")]
    # a thing of this world, said as it is ("the red block", "the Beta desk"), is no name of a lesson
    if tokens and all(t.kind in ("NAME", "NOUN", "ADJ", "FOOD", "DET", "NUM") for t in tokens) and \
            any(t.kind in ("NAME", "NOUN", "FOOD") for t in tokens[-1:]):
        if not any(_unknown(w, lexicon) for w in words):
            return None
    last = words[-1]
    if not (last.endswith("ing") or _unknown(last, lexicon) or _noun_or_verb(last)):
        return None
    return Instruction(action_name(words), (), verb=" ".join(words))


def _unknown(word: str, lexicon: Lexicon) -> bool:
    return word not in lexicon.words


def _noun_or_verb(word: str) -> bool:
    lemmas = getAllLemmas(word)
    return "NOUN" in lemmas or "VERB" in lemmas or not lemmas


def remark(words: list[str]) -> bool:
    """'this is super easy', 'it's kinda chill', 'you'll love it': said of how a lesson is, no step of it."""
    return bool(words) and (words[-1] in EVALUATIONS and words[0] in _REMARK_LEADS or
                            words[:3] in (["you", "will", "love"], ["you", "will", "like"], ["you'll", "love"]))


_REMARK_LEADS = ("this", "it's", "its", "it", "that's", "oh", "so", "this's", "thats", "really", "very", "super",
                 "kinda", "pretty", "quite", "easy", "simple", "fun")


_CALLED = ("called", "named", "known as")


def thing_named(words: list[str], lexicon: Lexicon) -> Instruction | None:
    """An opening's name said as a thing's: "my morning walk", "a procedure called red shift" (the name after
    "called"); None when it is none."""
    at = next((i for i, w in enumerate(words[:4]) if w in _CALLED), None)
    if at is not None:
        n = 2 if words[at:at + 2] == ["known", "as"] else 1
        return noun_name(words[at + n:], lexicon) or None
    return noun_name(words, lexicon)
