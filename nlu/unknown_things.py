"""A thing or place a line names that this world has not: "put the block in the storage closet", "take it to
Maria". A listener asks about it rather than doing the rest or dropping it: "I don't know a 'storage closet'
here. Where should I put it?". Only a whole phrase of words the robot does not know is such a thing; an unknown
word before a known noun ("the flibber desk") is a word it does not know, and is named as one."""
from __future__ import annotations

from nlu.lexicon import SKIPPED_KINDS, Token

# What may lead the phrase of a thing: its article or a possessive (the phrase is then "a ...").
_ARTICLES = ("DET",)
# The prepositions that make the phrase after them a place.
_PLACE_WORDS = ("TO", "ON", "AT", "FROM")
# The verb's kind -> the question for a place it goes to, and for a thing it acts on.
_WHERE = {"V_PUT": "Where should I put it?", "V_GIVE": "Where should I put it?", "V_MOVE": "Where should I go?",
          "V_GRASP": "Where should I put it?", "V_GO": "Where should I go?", "V_APPROACH": "Where should I go?",
          "V_RETRIEVE": "Where should I take it from?", "V_TAUGHT": "Where do you mean?"}
_WHAT = {"V_PICK": "What should I pick up?", "V_GRASP": "What should I pick up?", "V_GIVE": "What should I pick up?",
         "V_PUT": "What should I put down?", "V_TOOL": "What should I use?", "V_USE": "What should I use?",
         "V_RETRIEVE": "What should I fetch?", "V_TAUGHT": "What do you mean?"}
_FROM_WHERE = "Where should I take it from?"


def unknown_thing(tokens: list[Token], slot: int) -> str | None:
    """The reply to a line whose unknown word at `slot` is part of a phrase naming a thing or place the world has
    not; None when the word is no such phrase's (a word before a known noun, a word of another script)."""
    said = [t for t in tokens if t.kind not in SKIPPED_KINDS and t.kind != "COMMA"]
    k = next((j for j, t in enumerate(said) if t is tokens[slot]), None)
    if k is None:
        return None
    start, end = k, k + 1
    while start > 0 and said[start - 1].kind == "UNKNOWN":
        start -= 1
    while end < len(said) and said[end].kind == "UNKNOWN":
        end += 1
    words = [t.said or t.text for t in said[start:end]]
    if not all(w.replace("'", "").isascii() and w.replace("'", "").isalpha() for w in words):
        return None  # a word of another script or accent may be anything: named as a word
    if end < len(said) and said[end].kind in ("NOUN", "FOOD", "GENERIC", "ONE"):
        return None  # "the flibber desk": a word the robot does not know, of a thing it does
    before = said[start - 1].kind if start > 0 else None
    lead = said[start - 2].kind if start > 1 and before in _ARTICLES else before
    verb = next((t.kind for t in reversed(said[:start]) if t.kind.startswith("V_")), None)  # the slot's own verb
    phrase = " ".join(words)
    if before in _ARTICLES:
        what = f"{'an' if phrase[:1].lower() in 'aeiou' else 'a'} '{phrase}'"
    elif before in _PLACE_WORDS or (before or "").startswith("V_"):
        what = f"'{phrase}'"  # "take it to Maria": a name
    else:
        return None
    question = _FROM_WHERE if lead == "FROM" else \
        _WHERE.get(verb or "") if lead in _PLACE_WORDS else _WHAT.get(verb or "")
    return f"I don't know {what} here." + (f" {question}" if question else "")
