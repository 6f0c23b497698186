"""The recognisers: pocketsphinx (its wheel ships an en-us model) and Vosk (given a model directory).

Both listen for the robot's language only, unless opened with open_vocabulary: pocketsphinx through a
JSGF grammar generated from the lexicon and the lark grammar, Vosk through the grammar's word list. The
grammar is regenerated whenever the lexicon's vocabulary changes (another world, a taught meal or verb).
Every word is checked against the engine's dictionary before the grammar is built; a missing one is left
out and named in a message, so the rest can still be heard.
"""
from __future__ import annotations

import atexit
import json
import math
import os
import tempfile
import threading
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Protocol

import numpy as np

from nlu.lexicon import Lexicon
from repl.speech import fsg as F
from repl.speech import grammar as G
from repl.speech import nbest as N
from repl.speech import pronunciations as P
from repl.speech.audio import RATE
from repl.speech.errors import SpeechError

ENGINES = ("pocketsphinx", "vosk")

# Filler words the parser knows that CMUdict spells differently or not at all.
EXTRA_PRONUNCIATIONS = {"erm": "ER M", "uhm": "AH M", "uhh": "AH", "umm": "AH M", "hmm": "HH M"}

# bestpath off: pocketsphinx's lattice rescoring ignores the grammar's final state and returns sentences
# broken off mid-phrase ("go to the beta desk that"). The beams are pocketsphinx's own: narrower ones lose
# the right sentence in the bigger grammars ("deliver meal number one with milk instead of soda" was heard
# as "deliver meal one instead oops").
# The word-exit beam is wider than pocketsphinx's own (7e-29): with the small compiled grammar it costs
# little, and with the default "i mean, try the pliers" lost "try" to "actually" at the word's end.
# The word insertion penalty is lower than pocketsphinx's own (0.65): with it, a word the model hears poorly
# in a British voice ("desk", "deliver") was traded for two or three short ones ("that is", "get me the");
# on the paper's sentences in the eight tuned voices, 53 of 66 right at 0.2, 50 at 0.65, 47 at 2.
# Tried and left at the model's own: cepstral mean normalisation (batch; live helped two female voices and
# lost others), spectral noise removal (on), 20 mel filters instead of 25, vocal tract warping (1.1 and
# 1.2 gained one female voice a sentence and lost the British male ones one). Warping chosen per utterance
# (inverse_linear 0.9, 1.0, 1.1, 1.2, keeping the sentence with the best confidence) was worse: the margins
# at different warps are not comparable enough (en-us+f4 4/6 -> 3/6 of the paper's sentences, en+f3 no
# better), and no one warp per speaker helped either high female voice. What helped them was the short i
# heard as IY (pronunciations.py: "deliver" no longer "get me the"). Silence put before each utterance (the
# recordings start speaking at once) brought every tuned voice to 5/6 of the paper's sentences at 0.1 s, but
# over all their sentences lost 8 of 416, raised WER 5.9 -> 6.8% and doubled needless confirmations.
DECODER_CONFIG: dict[str, object] = {"bestpath": False, "wbeam": 1e-35, "wip": 0.2}

# How much the grammar's probabilities count against the sounds: pocketsphinx's own JSGF compile counts
# them once, and the weights of the rare alternatives (ALTERNATIVE_WEIGHTS in grammar.py) changed nothing
# heard; three times, "i meant the alpha desk" is no longer "i meant to ...", nor "not the beta desk"
# "not to ...", nor "thank you" "sorry cube". At 6.5 (the
# language weight of an n-gram model) the branching of a large rule drowned the sounds ("go to the beta
# desk" heard as "well done the beta desk"). WER on the committed recordings: 3.5% at 1, 1.9% at 3.
GRAMMAR_SCALE = 3.0

# The en-us model was trained on speech recorded in rooms, with a noise floor under it. Digitally clean
# audio (espeak-ng's, or a sound card that gates silence to zeros) is far from that, and its quiet nasal
# words score as silence and go unheard: "meal number one" was heard as "meal one", "and milk" as "milk".
# A faint floor of noise, below most rooms' own, puts that back. It is the same noise each time, so a
# recording is always heard the same way. On the paper's sentences in the eight tuned voices (with the
# British pronunciations): 55 of 66 right at -50 dBFS, 54 at -45, 46 at -40, 53 at -60, 44 at -70.
NOISE_FLOOR_DBFS = -50.0

# Every word of the grammar is listened for in its British pronunciations too (pronunciations.py).
PRONUNCIATION_VARIANTS = True

# Each pass over an utterance (the grammar's search, the phone loop, each n-best alignment) starts from the
# front end's first state: pocketsphinx's front end otherwise carries what it made of the last utterance into
# the next, so a sentence was heard one way after one recording and another way after another ("go to the
# beta desk" in en+f3: right when heard first, "no to the beta desk" after an en-us sentence), and the n-best
# were scored on sounds the decoder had not heard them on. On all 606 recorded sentences (tuned voices, then
# held out): carried over, 61/66 and 18/18 of the paper's sentences, WER 5.9% and 4.9%, 16 misheard as
# another command; fresh, 62/66 (every voice at 5/6 or more) and 18/18, 6.4% and 6.8%, 13. Fresh after
# 0.3 s of the noise floor alone, to seed the front end's noise estimate: 62/66 (en+f3 4/6), 6.0% and 6.8%,
# and every pass costs a third more.
FRESH_FRONT_END = True

# Each utterance's n-best list is made (nbest.py) for the session to choose from by what it understands.
NBEST = True


def with_noise_floor(samples: np.ndarray) -> np.ndarray:
    noise = np.random.default_rng(0).standard_normal(len(samples)) * (32768 * 10 ** (NOISE_FLOOR_DBFS / 20))
    return np.clip(samples + noise, -32768, 32767).astype(np.int16)


VOSK_HINT = (
    "A Vosk model is a directory unpacked from an archive from the Vosk project (e.g. vosk-model-small-en-us); "
    "give it with --vosk-model DIR or the VOSK_MODEL_PATH environment variable."
)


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


class Engine(Protocol):
    name: str
    open_vocabulary: bool

    def update(self, lexicon: Lexicon, grid: bool | None = None) -> list[str]: ...

    def decode(self, samples: np.ndarray) -> Heard: ...


class _GrammarEngine:
    """What both engines share: regenerating the grammar when the vocabulary changes, and its messages."""

    name = "?"

    def __init__(self, open_vocabulary: bool = False) -> None:
        self.open_vocabulary = open_vocabulary
        self.grammar: G.SpeechGrammar | None = None
        self._phrases: list[tuple[str, ...]] = []
        self._built: dict[str, G.SpeechGrammar] = {}  # grammars made before, by vocabulary key
        self._lock = threading.Lock()  # the microphone's thread decodes while the REPL may change the world

    def update(self, lexicon: Lexicon, grid: bool | None = None) -> list[str]:
        """Follow the lexicon (and whether the world has a grid; None: not told, so every frame is listened
        for); returns messages for the person (words the engine cannot hear), once."""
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
            nbest = self._nbest(words) if words and NBEST else []
        text = G.written(words)
        confidence = None if margin is None else confidence_of(margin)
        return Heard(text, words, time.perf_counter() - t0, confidence, margin, nbest)

    _margin: float | None = None  # the last utterance's, set by _recognise where the engine has one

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


class PocketsphinxEngine(_GrammarEngine):
    name = "pocketsphinx"

    def __init__(self, open_vocabulary: bool = False, **config: object) -> None:
        super().__init__(open_vocabulary)
        try:
            import pocketsphinx
        except ImportError as err:  # a broken install: the package is a dependency
            raise SpeechError(f"speech: pocketsphinx cannot be imported ({err}); reinstall doinstead.") from None
        pocketsphinx.set_loglevel("FATAL")
        model = Path(pocketsphinx.get_model_path())
        self.dictionary = model / "en-us" / "cmudict-en-us.dict"
        options = dict(hmm=str(model / "en-us" / "en-us"), dict=str(self.dictionary), loglevel="FATAL")
        if open_vocabulary:
            options["lm"] = str(model / "en-us" / "en-us.lm.bin")
        else:
            options["lm"] = None
        options.update(DECODER_CONFIG)
        options.update(config)
        try:
            self.decoder = pocketsphinx.Decoder(**options)
        except (RuntimeError, ValueError) as err:
            raise SpeechError(f"speech: pocketsphinx could not load its en-us model from {model} ({err}).") from None
        for word, phones in EXTRA_PRONUNCIATIONS.items():
            if self.decoder.lookup_word(word) is None:
                self.decoder.add_word(word, phones, False)
        self._searches: dict[str, str] = {}  # vocabulary key -> pocketsphinx search name
        # the phone loop the confidence is measured against (confidence_of)
        self._phones: str | None = None
        try:
            self.decoder.add_allphone_file("phones", str(model / "en-us" / "en-us-phone.lm.bin"))
            self._phones = "phones"
        except (RuntimeError, ValueError):  # a model without the phone LM: no confidence, nothing asked
            pass
        self._raw = b""  # the last utterance's sounds, for scoring its n-best
        self._lexicon: Lexicon | None = None
        self._varied: set[str] = set()  # words given their variants already

    def _add_variants(self, words: list[str]) -> None:
        """Each word's British pronunciations beside its own (pronunciations.py), added as word(2), word(3)
        ... before the grammar's search is made: the search takes the pronunciations there are then."""
        for word in words:
            if word in self._varied:
                continue
            self._varied.add(word)
            own, n = [], 1
            while (phones := self.decoder.lookup_word(word if n == 1 else f"{word}({n})")) is not None:
                own.append(phones)
                n += 1
            for v in P.variants(word, own) if own else ():
                self.decoder.add_word(f"{word}({n})", v, False)
                n += 1

    def _known(self, word: str) -> bool:
        return self.decoder.lookup_word(word) is not None

    def _use(self, grammar: G.SpeechGrammar) -> None:
        if not grammar.words:
            raise SpeechError("speech: none of the robot's words is in the pocketsphinx dictionary.")
        name = self._searches.get(grammar.key)
        if name is None:
            # Compiling a grammar takes pocketsphinx most of a second: each vocabulary's is kept, so
            # going back to a world (or a session on the same world) is instant.
            name = f"robot{len(self._searches)}"
            if PRONUNCIATION_VARIANTS:
                self._add_variants(grammar.words)
            try:
                self._add_grammar(name, grammar.jsgf)
            except ValueError as err:
                raise SpeechError(f"speech: pocketsphinx rejected the generated grammar ({err}).") from None
            self._searches[grammar.key] = name
        self.decoder.activate_search(name)

    def _add_grammar(self, name: str, jsgf: str) -> None:
        """The JSGF grammar compiled here into a small FSG (repl/speech/fsg.py); pocketsphinx's own compile
        of it is ten times slower to decode with, and kept for what this compiler does not take."""
        try:
            compiled = F.compile_jsgf(jsgf)
        except F.CannotCompile:
            self.decoder.add_jsgf_string(name, jsgf)
            return
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / "grammar.fsg"
            path.write_text(compiled.text(name, float(self.decoder.config["lw"]), GRAMMAR_SCALE))
            self.decoder.add_fsg(name, self.decoder.read_fsg(str(path)))

    def _decode_raw(self, raw: bytes) -> None:
        """One pass of the active search over a whole utterance, from the front end's first state: the
        front end otherwise carries what it heard last into the next utterance, and a recording was heard
        differently after another one ("go to the beta desk" in en+f3: right first, "no to ..." after)."""
        d = self.decoder
        if FRESH_FRONT_END:
            d.reinit_feat()
        d.start_utt()
        d.process_raw(raw, False, True)
        d.end_utt()

    def _recognise(self, samples: np.ndarray) -> list[str]:
        d = self.decoder
        raw = with_noise_floor(samples).astype("<i2").tobytes()
        self._decode_raw(raw)
        hyp = d.hyp()
        self._margin = None
        if hyp is None:
            return []
        words = [w.split("(")[0] for w in hyp.hypstr.split() if not w.startswith(("<", "["))]
        self._raw, self._frames = raw, d.n_frames()
        if words and self._phones is not None and hyp.score > 0:
            self._margin = self._phone_margin(raw, math.log(hyp.score), d.n_frames())
        return words

    def update(self, lexicon: Lexicon, grid: bool | None = None) -> list[str]:
        self._lexicon = lexicon
        return super().update(lexicon, grid)

    def _nbest(self, words: list[str]) -> list[N.Candidate]:
        if self.grammar is None or self._lexicon is None or self.open_vocabulary:
            return []
        own = self._aligned(words)
        if own is None:
            return []
        out = [N.Candidate(tuple(words), own, "decoded")]
        for ws, how in N.neighbours(words, self._lexicon, set(self.grammar.words)):
            score = self._aligned(list(ws))
            if score is not None:
                out.append(N.Candidate(ws, score, how))
        return out

    def _aligned(self, words: list[str]) -> float | None:
        """How well `words` fit the last utterance's sounds: forced alignment's log score per frame, in
        thousandths; None when they cannot be aligned within the beams."""
        d = self.decoder
        grammar = d.current_search()
        try:
            d.set_align_text(" ".join(words))
            self._decode_raw(self._raw)
            hyp = d.hyp()
        except (RuntimeError, ValueError):
            return None
        finally:
            d.activate_search(grammar)
        if hyp is None or hyp.score <= 0 or not self._frames:
            return None
        return math.log(hyp.score) / self._frames * 1000

    def _phone_margin(self, raw: bytes, score: float, frames: int) -> float | None:
        """The grammar's best sentence against the phone loop on the same sounds (confidence_of)."""
        d = self.decoder
        grammar = d.current_search()
        d.activate_search(self._phones)
        try:
            self._decode_raw(raw)
            free = d.hyp()
        finally:
            d.activate_search(grammar)
        if free is None or free.score <= 0 or frames <= 0:
            return None
        return (score - math.log(free.score)) / frames * 1000


def vosk_model_dir(option: str | None) -> Path | None:
    """The Vosk model directory from --vosk-model or VOSK_MODEL_PATH, if either is given."""
    given = option or os.environ.get("VOSK_MODEL_PATH")
    return Path(given).expanduser() if given else None


class VoskEngine(_GrammarEngine):
    name = "vosk"

    def __init__(self, model_dir: str | Path, open_vocabulary: bool = False) -> None:
        super().__init__(open_vocabulary)
        model_dir = Path(model_dir)
        # The folder first: a wrong path is the likelier mistake, and it can be told without Vosk installed.
        if not (model_dir / "am").is_dir() and not (model_dir / "conf").is_dir():
            raise SpeechError(f"speech: no Vosk model in {model_dir}. {VOSK_HINT}")
        try:
            import vosk
        except ImportError:
            raise SpeechError("speech: Vosk is not installed (pip install 'doinstead[vosk]').") from None
        vosk.SetLogLevel(-1)
        try:
            self.model = vosk.Model(str(model_dir))
        except Exception as err:  # vosk raises a bare Exception when a model fails to load
            raise SpeechError(f"speech: the Vosk model in {model_dir} could not be loaded ({err}). {VOSK_HINT}") from None
        self.model_dir = model_dir
        self._vosk = vosk
        self.recognizer = vosk.KaldiRecognizer(self.model, RATE) if open_vocabulary else None

    def _known(self, word: str) -> bool:
        return self.model.vosk_model_find_word(word) >= 0

    def _use(self, grammar: G.SpeechGrammar) -> None:
        if not grammar.words:
            raise SpeechError(f"speech: the Vosk model in {self.model_dir} knows none of the robot's words "
                              f"(is it a model for English?).")
        # Vosk's JSON reader does not undo \u escapes: words go in as UTF-8.
        self.recognizer = self._vosk.KaldiRecognizer(self.model, RATE, json.dumps(grammar.words + ["[unk]"], ensure_ascii=False))

    def _recognise(self, samples: np.ndarray) -> list[str]:
        rec = self.recognizer
        assert rec is not None
        texts = []
        data = samples.astype("<i2").tobytes()
        step = 4000 * 2  # a quarter second a call, as a stream would arrive
        for at in range(0, len(data), step):
            try:
                accepted = rec.AcceptWaveform(data[at : at + step])
            except Exception as err:
                if type(err) is not Exception:  # vosk says it failed with a bare Exception; others are bugs
                    raise
                raise SpeechError(f"speech: Vosk could not decode the utterance ({err}).") from None
            if accepted:
                texts.append(json.loads(rec.Result()).get("text", ""))
        texts.append(json.loads(rec.FinalResult()).get("text", ""))
        return [w for t in texts for w in t.split() if w != "[unk]"]


_SHARED: dict[tuple[object, ...], tuple[_GrammarEngine, list[str]]] = {}
atexit.register(_SHARED.clear)  # free the models while their libraries are still loaded


def shared_engine(asr: str | None = None, vosk_model: str | None = None,
                  open_vocabulary: bool = False) -> tuple[_GrammarEngine, list[str]]:
    """make_engine's answer, made once per process: a model and its grammars load once however many
    sessions (or tests) listen. Each session's lexicon is set with update() before decoding."""
    key = (asr, str(vosk_model_dir(vosk_model)), open_vocabulary)
    if key not in _SHARED:
        _SHARED[key] = make_engine(asr, vosk_model, open_vocabulary)
    return _SHARED[key]


def make_engine(asr: str | None = None, vosk_model: str | None = None,
                open_vocabulary: bool = False) -> tuple[_GrammarEngine, list[str]]:
    """The engine asked for, and messages; Vosk falls back to pocketsphinx with a message saying why."""
    messages: list[str] = []
    model_dir = vosk_model_dir(vosk_model)
    want = asr or ("vosk" if model_dir is not None else "pocketsphinx")
    if want not in ENGINES:
        raise SpeechError(f"speech: no engine '{want}' (choose {' or '.join(ENGINES)}).")
    if want == "vosk":
        if model_dir is None:
            messages.append(f"speech: no Vosk model given, so pocketsphinx is used. {VOSK_HINT}")
        else:
            try:
                return VoskEngine(model_dir, open_vocabulary), messages
            except SpeechError as err:
                messages.append(f"{err} Using pocketsphinx instead.")
    return PocketsphinxEngine(open_vocabulary), messages
