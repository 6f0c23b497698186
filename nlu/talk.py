"""What an utterance says before it is parsed: whether it names anything of the task, which of its unknown
words sit in a slot, and the short reply that talk about something else gets."""
from __future__ import annotations

from nlu import words as W
from nlu.lexicon import SKIPPED_KINDS, Token, is_verb, known_english, split_words

# Kinds of token that name something of the task: a thing, place, direction, number, meal, tool or action.
TASK_KINDS = frozenset({"NAME", "NOUN", "ADJ", "OTHER", "DIRECTION", "UP", "DOWN", "NUM", "ONE", "GENERIC", "STEP", "MEAL",
                        "FOOD", "PRONOUN", "SOMETHING"}) | frozenset(k for k, _ in W.VERBS.values()) \
    | frozenset(W.MOTION_WORDS.values()) - {"DET", "THROUGH", "AROUND"}  # "turn to face north" is no talk
# Editing terms and the words that work like them: an utterance with one of these rejects something.
EDIT_LIKE = frozenset(W.EDITING_KINDS)
# Words after which an unknown word fills the slot of a thing or place ("the flibber desk").
_BEFORE_SLOT = frozenset({"DET", "ADJ", "NAME", "OTHER", "TO", "FROM", "WITH", "ON", "AT", "NOT", "AND", "IS", "OF",
                          "INSTEAD", "MEAL", "NUMBER"})
_AFTER_SLOT = frozenset({"NOUN", "ONE", "GENERIC", "ADJ", "NAME"})
_IGNORED = SKIPPED_KINDS + ("COMMA", "SEQ")
# What an instruction's object or place starts with.
_OBJECT_START = frozenset({"DET", "PRONOUN", "TO", "ME", "UP", "DOWN", "DIRECTION", "NUM", "MEAL", "SOMETHING"})


def names_task(tokens: list[Token], flagged: bool = False) -> bool:
    """Whether a thing, place, direction, number, meal, tool or action is named. In a correction, an unknown
    word that stands where a thing would be and ends the phrase names one too ("No, the flibber."; but "Sorry,
    the phone rang." and "Thanks a lot." are talk)."""
    if any(t.kind in TASK_KINDS for t in tokens):
        return True
    if not flagged:
        return False
    unknown = [i for i, t in enumerate(tokens) if t.kind == "UNKNOWN"]
    # every unknown word stands in a slot and none is a word of talk ("Sorry, someone is at the door.")
    return bool(unknown) and all(tokens[i].text not in W.TALK_WORDS and in_slot(tokens, i) for i in unknown)


def flags_correction(tokens: list[Token]) -> bool:
    return any(t.kind in EDIT_LIKE for t in tokens)


def content(tokens: list[Token]) -> list[Token]:
    """The tokens that could carry meaning: without skipped words, commas and editing terms."""
    return [t for t in tokens if t.kind not in _IGNORED and t.kind not in EDIT_LIKE]


def in_slot(tokens: list[Token], i: int) -> bool:
    """Whether the unknown word at i stands where a thing or place is named (a word of talk never does)."""
    if tokens[i].text in W.TALK_WORDS:
        return False
    near = [t for t in tokens if t.kind not in _IGNORED]
    k = next(j for j, t in enumerate(near) if t is tokens[i])
    before = near[k - 1].kind if k > 0 else None
    after = near[k + 1].kind if k + 1 < len(near) else None
    return before in _BEFORE_SLOT or after in _AFTER_SLOT


def is_question(tokens: list[Token]) -> bool:
    words = content(tokens)
    return bool(words) and words[0].text in W.QUESTION_OPENERS


def unknown_verb(tokens: list[Token]) -> Token | None:
    """An imperative starts with its verb: an unknown first content word, not a word of small talk and not
    a modifier of a noun ("flibber desk"), is an action the robot does not know ("Dance!")."""
    words = content(tokens)
    if not words or words[0].kind != "UNKNOWN" or words[0].text in W.TALK_WORDS or not _latin(words[0].text):
        return None  # a word of another script may be anything: it is named as a word, not called a verb
    if len(words) > 1 and words[1].kind in _AFTER_SLOT:
        return None
    if len(words) > 1 and words[1].kind in _OBJECT_START and (is_verb(words[0].text) or not known_english(words[0].text)):
        return words[0]  # in a verb's place, before what it acts on: "frobnicate the red block", not "talking to"
    if all(t.kind == "UNKNOWN" for t in words) and is_verb(words[0].text):
        return words[0]  # "Dance!", but not "ugh", "no worries", "meh"
    return None


def sounds_like_talk(tokens: list[Token]) -> bool:
    """Some word of it is a word of talk, an editing term or a known word ("my phone rang")."""
    return any(t.kind != "UNKNOWN" or t.text in W.TALK_WORDS for t in tokens)


def _latin(word: str) -> bool:
    return all(ord(c) < 0x250 for c in word)


def small_talk(text: str) -> str:
    """The reply to talk that names nothing of the task ("Sorry, my phone rang." -> "No problem.")."""
    said = " " + " ".join(w for w in split_words(text) if w != ",") + " "
    for phrases, reply in W.SMALL_TALK:
        if any(f" {p} " in said for p in phrases):
            return reply
    return W.TALK_ACK
