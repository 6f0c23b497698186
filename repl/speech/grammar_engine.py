"""What both recognisers share: the grammar followed as the vocabulary changes, and what was heard."""
from __future__ import annotations

import math
import threading
import time
from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from nlu.lexicon import Lexicon
from repl.speech import grammar as G
from repl.speech import nbest as N
from repl.speech import stops as S
from repl.speech.errors import SpeechError

# Each utterance's n-best list is made (nbest.py) for the session to choose from by what it understands.
NBEST = True


# How sure the decoder is of a sentence: how much better the sounds fit the grammar's best sentence than any
# string of phones at all (a phone loop: pocketsphinx's allphone search), per frame, in thousandths of the
# decoder's natural-log score. A sentence the sounds fit well scores near 0 or above; one the grammar forced
# onto sounds that are something else scores far below (the paper's sentences in the tuned voices: heard
# right mostly above -0.9, heard wrong mostly below -0.5). CONFIDENCE_MIDDLE is the margin at confidence
# one half, CONFIDENCE_SLOPE how fast confidence rises with the margin.
CONFIDENCE_MIDDLE = -0.6
CONFIDENCE_SLOPE = 4.0


def confidence_of(margin: float) -> float:
    """The margin (see above) as a confidence between 0 and 1."""
    return 1.0 / (1.0 + math.exp(-CONFIDENCE_SLOPE * (margin - CONFIDENCE_MIDDLE)))


@dataclass
class Heard:
    """What the engine made of one utterance: the text for the parser, how sure the decoder is of it, and the
    time decoding took."""

    text: str
    words: list[str] = field(default_factory=list)
    seconds: float = 0.0  # decoding time
    confidence: float | None = None  # 0..1; None: the engine gives none (Vosk)
    margin: float | None = None  # what the confidence was made from (pocketsphinx: see confidence_of)
    nbest: list[N.Candidate] = field(default_factory=list)  # the decoded sentence first (pocketsphinx)
    spotted: str | None = None  # the stop word the stop spotter heard (stops.py), if any


class Engine(Protocol):
    name: str
    open_vocabulary: bool

    def update(self, lexicon: Lexicon, grid: bool | None = None) -> list[str]: ...

    def decode(self, samples: np.ndarray) -> Heard: ...


class GrammarEngine:
    """What both engines share: regenerating the grammar when the vocabulary changes, and its messages."""

    name = "?"

    def __init__(self, open_vocabulary: bool = False) -> None:
        self.open_vocabulary = open_vocabulary
        self.grammar: G.SpeechGrammar | None = None
        self._lexicon: Lexicon | None = None
        self._phrases: list[tuple[str, ...]] = []
        self._built: dict[str, G.SpeechGrammar] = {}  # grammars made before, by vocabulary key
        self._lock = threading.Lock()  # the microphone's thread decodes while the REPL may change the world

    def update(self, lexicon: Lexicon, grid: bool | None = None) -> list[str]:
        """Follow the lexicon (and whether the world has a grid; None: not told, so every frame is listened
        for); returns messages for the person (words the engine cannot hear), once."""
        self._lexicon = lexicon
        key = G.vocabulary_key(lexicon, grid)
        if self.grammar is not None and self.grammar.key == key:
            return []
        with self._lock:
            old = self.grammar
            old_missing = set(old.missing) if old else set()
            cached = self._built.get(key)
            self.grammar = cached or G.build(lexicon, self._known, grid=grid)
            self._phrases = list(lexicon.phrases)
            if not self.open_vocabulary:
                self._use(self.grammar)
            self._built[key] = self.grammar
        messages = []
        fallback = self.grammar.fallback_message()
        if fallback is not None and not self.open_vocabulary and (old is None or old.fallback != self.grammar.fallback):
            messages.append(fallback)
        new = [w for w in self.grammar.missing if w not in old_missing]
        if new:
            names = ", ".join(f"'{w}'" for w in new)
            messages.append(f"speech: the {self.name} dictionary has no pronunciation for {names}, so "
                            f"{'it' if len(new) == 1 else 'they'} cannot be heard (type {'it' if len(new) == 1 else 'them'} instead).")
        return messages

    def decode(self, samples: np.ndarray) -> Heard:
        if self.grammar is None:
            raise SpeechError("speech: no grammar yet (update the engine with the lexicon first).")
        t0 = time.perf_counter()
        with self._lock:
            words = self._recognise(np.asarray(samples, dtype=np.int16))
            margin = self._margin if words else None
            spotted = self._spotted if S.SPOT_STOPS and not self.open_vocabulary else None
            unsure = margin is None or confidence_of(margin) < S.UNSURE_BELOW
            if spotted is not None and unsure and not S.has_stop(words) and not self._halts(words):
                # a stop heard halts, whatever the grammar made of the utterance (stops.py)
                words, margin = [spotted], None
            nbest = self._nbest(words) if words and NBEST and spotted is None else []
        text = G.written(words)
        confidence = None if margin is None else confidence_of(margin)
        return Heard(text, words, time.perf_counter() - t0, confidence, margin, nbest, spotted)

    _margin: float | None = None  # the last utterance's, set by _recognise where the engine has one
    _spotted: str | None = None  # the stop the last utterance's stop pass heard (stops.py), where there is one

    def _halts(self, words: list[str]) -> bool:
        """Whether the grammar's sentence already halts the robot ("hold on", "no wait"): editing terms alone."""
        if self._lexicon is None or not words:
            return False
        from nlu.words import EDIT_KINDS

        kinds = [t.kind for t in self._lexicon.tag(" ".join(words)) if t.kind not in ("FILLER", "COMMA", "SKIP")]
        return bool(kinds) and all(k in EDIT_KINDS or k == "V_STOP" for k in kinds)

    def _nbest(self, words: list[str]) -> list[N.Candidate]:
        """The decoded sentence and its neighbours (nbest.py), scored on the last utterance's sounds; empty
        where the engine cannot score a given sentence."""
        return []

    # -- per engine --
    def _known(self, word: str) -> bool:
        raise NotImplementedError

    def _use(self, grammar: G.SpeechGrammar) -> None:
        raise NotImplementedError

    def _recognise(self, samples: np.ndarray) -> list[str]:
        raise NotImplementedError
