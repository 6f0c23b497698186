"""A taught verb asked for in people's frames: "Now you try: X.", "Your turn: X", "Time to X", "Why don't you X?",
"ok go X", "Would you mind Xing ...?", "Could I get a X, please?", and a lesson named with a light verb asked for
with another one or none ("night check pls" for "do the night check", "do a quick round" for "quick round")."""
from __future__ import annotations

from nlu import words as W
from nlu.lesson_names import as_digits
from nlu.lexicon import Lexicon
from nlu.step_forms import as_taught, base_verb, lesson_words, prefix

# Frames around a request to do what was taught; what follows them is the request.
USE_LEADS = tuple(sorted((
    "now you try", "you try", "now try", "try it", "your turn", "now your turn", "it's your turn", "now it's your turn",
    "your go", "over to you", "now over to you", "now you do it", "you do it", "now you", "time to", "it's time to",
    "now it's time to", "time for you to", "now time to", "why don't you", "why not", "how about you", "let's see you",
    "let me see you", "let's see if you can", "let me see if you can", "show me you can", "see if you can",
    "show me how you", "try and", "be a dear and", "go on and", "go ahead and", "come on", "go", "go and", "now go",
    "could i get", "can i get", "could i have", "can i have", "may i have", "i'd like", "i would like", "i want",
    "how about", "what about", "would you mind", "do you mind", "would you be so kind as to", "mind", "try",
    "you can", "you may", "please", "now", "ok", "okay", "so", "alright", "right",
    "can you", "could you", "would you", "will you", "let's", "let us", "go on", "now please",
), key=lambda p: -len(p.split())))
_MARKS = (",",)


def says_taught(text: str, lexicon: Lexicon) -> bool:
    """Whether `text` says a taught verb's words ("Twirl."): what was taught beats an everyday form of the same
    words ("twirl" as a spin), as a taught verb beats a built-in reading."""
    words = [w for w in lesson_words(text) if w not in _MARKS]
    for phrase in (p.split() for p in lexicon.taught):
        if any(words[i: i + len(phrase)] == phrase for i in range(len(words))):
            return True
    return False


def taught_use(text: str, lexicon: Lexicon) -> str:
    """`text` as a plain request for a taught verb when it asks for one in a frame; else `text` as it is."""
    phrases = [p.split() for p in lexicon.taught]
    if not phrases:
        return text
    words = lesson_words(text)
    while words and words[-1] in _MARKS:
        words = words[:-1]
    got = _as_use(words, phrases, lexicon)
    if got is not None:
        return text if got == words else " ".join(got).replace(" ,", ",")  # said plainly, or "night check pls"
    rest = words
    while True:
        n = prefix(rest, USE_LEADS)
        if not n:
            return text
        rest = rest[n:]
        while rest and rest[0] in _MARKS:
            rest = rest[1:]
        got = _as_use(rest, phrases, lexicon)
        if got is not None:
            return " ".join(got).replace(" ,", ",")


def _as_use(words: list[str], phrases: list[list[str]], lexicon: Lexicon) -> list[str] | None:
    """The request `words` make for a taught verb: as said, its -ing form as a verb ("showing off the block"), or
    a light-verb name with another light verb or none; None when they ask for none."""
    if not words:
        return None
    if _names_taught(words, phrases, lexicon):
        return words
    if words[0].endswith("ing") and _names_taught([base_verb(words[0]), *words[1:]], phrases, lexicon):
        return [base_verb(words[0]), *words[1:]]
    return light_use(words, phrases)


def _names_taught(words: list[str], phrases: list[list[str]], lexicon: Lexicon) -> bool:
    """Whether `words` open with a taught phrase, as said or in a form as_taught reads ("tidy up" for "tidy")."""
    read = as_taught(list(words), lexicon)
    return any(words[: len(p)] == p or read[: len(p)] == p for p in phrases)


def light_use(words: list[str], phrases: list[list[str]]) -> list[str] | None:
    """'Could I get a double drink' for "do a double drink", "night check" for "do the night check", "do a quick
    round" for "quick round": the name's words after any light verb and article, said after another or none."""
    said = _core(words)
    for p in phrases:
        core = _core(p)
        if core and core != p and said[: len(core)] == core or core == p and said != words and said[: len(p)] == p:
            return [*p, *said[len(core):]]
    return None


def _core(words: list[str]) -> list[str]:
    """The words after a light verb, "me" and an article: "make me a fruit plate" -> "fruit plate"."""
    words = as_digits(words)  # "meal four" for "make the meal 4"
    n = prefix(words, (*W.LIGHT_VERBS, "get"))
    rest = words[n:]
    rest = rest[1:] if n and rest[:1] and rest[0] in W.LIGHT_FOR else rest
    return rest[1:] if rest[:1] and rest[0] in W.LIGHT_ARTICLES else rest
