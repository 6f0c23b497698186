"""The lexicon: the robot's fixed words plus the names, kinds and descriptors of the world's things."""
from __future__ import annotations

import re
from dataclasses import dataclass

from nlu import words as W


@dataclass(frozen=True)
class Entity:
    """A thing in the world as language sees it, given by the session (nlu never imports sim2d)."""

    symbol: str  # "beta_desk"
    kind: str  # "desk"
    sem_type: str  # "location" or "object"
    names: tuple[str, ...] = ()  # proper-name words: ("beta",)
    descriptors: tuple[str, ...] = ()  # colour, shape, size words: ("red", "cube")
    label: str = ""  # how the robot says it: "the Beta desk"
    parts: tuple[str, ...] = ()  # a meal's foods, as symbols
    affords: tuple[str, ...] = ()  # a tool's uses as actions, its usual one first: ("hitWith",)
    synonyms: tuple[str, ...] = ()  # other nouns people use for its kind, from the world file: ("table",)


@dataclass(frozen=True)
class Token:
    """A word (or fixed phrase) of the utterance, tagged with its terminal."""

    kind: str  # terminal name in grammar.lark, or "UNKNOWN"
    text: str


_WORD = re.compile(r"[a-z0-9]+(?:'[a-z]+)?|,")


def split_words(text: str) -> list[str]:
    """Lower-case words; commas kept because they mark where a spoken repair starts."""
    text = text.lower().replace("\u2019", "'")
    return _WORD.findall(text)


class Lexicon:
    """Maps phrases to terminals; the world's entities supply names, kinds and descriptors."""

    def __init__(self, entities: list[Entity]) -> None:
        self.entities = list(entities)
        self.phrases: dict[tuple[str, ...], str] = {}
        # Teaching phrases come first: "that is how you" must not read as the editing term "that is".
        for phrase, kind in W.TEACHING_PHRASES.items():
            self._add(phrase, kind)
        for word in W.SEQUENCE_WORDS:
            self._add(word, "SEQ")
        for term in W.EDITING_TERMS:
            self._add(term, W.OWN_TERMINAL.get(term, "EDIT"))
        self._add(W.INSTEAD, "INSTEAD")
        for filler in W.FILLERS:
            self._add(filler, "FILLER")
        for word, kind in W.FUNCTION_WORDS.items():
            self._add(word, kind)
        for word, (frame, _) in W.VERBS.items():
            self._add(word, frame)
        # Foods first: "fries" is a food before it is the name of the fries bin.
        for e in sorted(self.entities, key=lambda e: e.sem_type != "food"):
            if e.sem_type == "meal":
                continue  # "meal number two": MEAL, NUMBER and NUM are fixed words
            self._add(e.kind, "FOOD" if e.sem_type == "food" else "NOUN")
            for name in e.names:
                self._add(name, "NAME")
            for d in e.descriptors:
                self._add(d, "ADJ")
        for sem_type, noun in W.GENERAL_NOUNS.items():
            if any(e.sem_type == sem_type for e in self.entities):
                self._add(noun, "NOUN")
        self.longest = max(len(p) for p in self.phrases)

    def _add(self, phrase: str, kind: str) -> None:
        key = tuple(split_words(phrase))
        # A word already known keeps its first, more specific role ("no" stays an editing term).
        self.phrases.setdefault(key, kind)

    def tag(self, text: str) -> list[Token]:
        """Longest-match tagging, so "i mean" and "excuse me" are one token each."""
        ws = split_words(text)
        out: list[Token] = []
        i = 0
        while i < len(ws):
            if ws[i] == ",":
                out.append(Token("COMMA", ","))
                i += 1
                continue
            for n in range(min(self.longest, len(ws) - i), 0, -1):
                key = tuple(ws[i : i + n])
                if key in self.phrases:
                    out.append(Token(self.phrases[key], " ".join(key)))
                    i += n
                    break
            else:
                out.append(Token("UNKNOWN", ws[i]))
                i += 1
        return out

    def vocabulary(self) -> list[str]:
        """Every word the robot understands, for completion and speech grammars."""
        return sorted({w for p in self.phrases for w in p})
