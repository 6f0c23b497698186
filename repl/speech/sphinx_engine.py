"""The pocketsphinx recogniser (its wheel ships an en-us model), tuned for the robot's grammar and voices."""
from __future__ import annotations

import math
import tempfile
from pathlib import Path

import numpy as np

from nlu.lexicon import Lexicon
from repl.speech import fsg as F
from repl.speech import grammar as G
from repl.speech import nbest as N
from repl.speech import pronunciations as P
from repl.speech import stops as S
from nlu.words import STOP_WORDS
from repl.speech.errors import SpeechError
from repl.speech.grammar_engine import GrammarEngine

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

def _acoustic(decoder) -> float:  # type: ignore[no-untyped-def]
    """The last pass's acoustic score (the sounds' fit alone, without the grammar's weights), summed over its
    words, silences and noises."""
    return float(sum(seg.ascore for seg in decoder.seg() or ()))


def with_noise_floor(samples: np.ndarray) -> np.ndarray:
    noise = np.random.default_rng(0).standard_normal(len(samples)) * (32768 * 10 ** (NOISE_FLOOR_DBFS / 20))
    return np.clip(samples + noise, -32768, 32767).astype(np.int16)



class PocketsphinxEngine(GrammarEngine):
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
        self._varied: set[str] = set()  # words given their variants already
        self._stops: str | None = None  # the stop pass's search, made at first use (stops.py)
        self.stop_margin: float | None = None  # the last utterance's (stops.py), for the bench and :why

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
        self._spotted = self._stop_pass(raw, _acoustic(d), d.n_frames())
        if words and self._phones is not None and hyp.score > 0:
            self._margin = self._phone_margin(raw, math.log(hyp.score), d.n_frames())
        return words

    def _stop_pass(self, raw: bytes, score: float, frames: int) -> str | None:
        """The stop said, when the stop words' own grammar fits the sounds better than the robot's grammar
        by STOP_MARGIN (stops.py); None otherwise."""
        d = self.decoder
        if not S.SPOT_STOPS or frames <= 0:
            return None
        grammar = d.current_search()
        if self._stops is None:
            words = tuple(w for w in STOP_WORDS if d.lookup_word(w) is not None)
            d.add_jsgf_string("stops", S.stop_jsgf(words))
            self._stops = "stops"
        d.activate_search(self._stops)
        try:
            self._decode_raw(raw)
            stop = d.hyp()
            stop_score = _acoustic(d)
        finally:
            d.activate_search(grammar)
        self.stop_margin = None if stop is None else (stop_score - score) / frames * 1000
        if self.stop_margin is None or self.stop_margin < S.STOP_MARGIN:
            return None
        return next((w.split("(")[0] for w in stop.hypstr.split() if w.split("(")[0] in STOP_WORDS), None)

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
