"""The stop spotter: a pass of its own over every utterance heard, listening only for the words that stop
the robot (nlu/words.py STOP_WORDS), beside the grammar's search.

The grammar weighs a whole sentence, so a short "Stop." in a voice it fits poorly can come out as another
short sentence ("something"), and the robot kept moving. A keyword search (pocketsphinx's keyphrase search)
asks only whether a stop word was said anywhere; when it was and the grammar's sentence has no stop word,
the utterance is taken as the stop word alone: halting is safe, going on is not. The spotter has its own
pocketsphinx decoder, so it listens beside either engine (Vosk too).
"""
from __future__ import annotations

import threading
from pathlib import Path

import numpy as np

from nlu.words import STOP_WORDS
from repl.speech.errors import SpeechError

# Spotting on: every utterance heard is searched for the stop words too.
SPOT_STOPS = True

# How sure the keyphrase search must be of a stop word (pocketsphinx's kws threshold: smaller hears more).
# Chosen on the espeak-ng voices (tests/audio, tests/audio/voices), never on flite's: see KWS_NOTES.
KWS_THRESHOLD = 1e-20
KWS_NOTES = "chosen on the espeak voices only"


class StopSpotter:
    """A keyphrase search for the stop words; `spotted(samples)` is the stop word heard, or None."""

    def __init__(self) -> None:
        try:
            import pocketsphinx
        except ImportError as err:
            raise SpeechError(f"speech: pocketsphinx cannot be imported ({err}); reinstall doinstead.") from None
        pocketsphinx.set_loglevel("FATAL")
        model = Path(pocketsphinx.get_model_path()) / "en-us"
        self.decoder = pocketsphinx.Decoder(hmm=str(model / "en-us"), dict=str(model / "cmudict-en-us.dict"),
                                            lm=None, loglevel="FATAL")
        self.words = tuple(w for w in STOP_WORDS if self.decoder.lookup_word(w) is not None)
        self._lock = threading.Lock()
        if self.words:
            import tempfile

            with tempfile.TemporaryDirectory() as tmp:
                keys = Path(tmp) / "stops.kws"
                keys.write_text("".join(f"{w} /{KWS_THRESHOLD:g}/\n" for w in self.words))
                self.decoder.add_kws("stops", str(keys))
            self.decoder.activate_search("stops")

    def spotted(self, samples: np.ndarray) -> str | None:
        """The stop word said in `samples` (16 kHz int16, one utterance), or None."""
        if not self.words:
            return None
        from repl.speech.sphinx_engine import with_noise_floor

        raw = with_noise_floor(np.asarray(samples, dtype=np.int16)).astype("<i2").tobytes()
        with self._lock:
            d = self.decoder
            d.reinit_feat()  # from the front end's first state, as the grammar's pass (sphinx_engine.py)
            d.start_utt()
            d.process_raw(raw, False, True)
            d.end_utt()
            hyp = d.hyp()
        said = hyp.hypstr.split() if hyp is not None else []
        return next((w for w in said if w in self.words), None)


_SPOTTER: list[StopSpotter] = []


def spotter() -> StopSpotter | None:
    """The process's spotter, made at first use; None when spotting is off."""
    if not SPOT_STOPS:
        return None
    if not _SPOTTER:
        _SPOTTER.append(StopSpotter())
    return _SPOTTER[0]


def has_stop(words: list[str]) -> bool:
    return any(w in STOP_WORDS for w in words)
