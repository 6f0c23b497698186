"""The Vosk recogniser, given a model directory: it listens for the grammar's word list."""
from __future__ import annotations

import json
import os
from pathlib import Path

import numpy as np

from repl.speech import grammar as G
from repl.speech.audio import RATE
from repl.speech.errors import SpeechError
from repl.speech.grammar_engine import GrammarEngine

VOSK_HINT = (
    "A Vosk model is a directory unpacked from an archive from the Vosk project (e.g. vosk-model-small-en-us); "
    "give it with --vosk-model DIR or the VOSK_MODEL_PATH environment variable."
)


def vosk_model_dir(option: str | None) -> Path | None:
    """The Vosk model directory from --vosk-model or VOSK_MODEL_PATH, if either is given."""
    given = option or os.environ.get("VOSK_MODEL_PATH")
    return Path(given).expanduser() if given else None


class VoskEngine(GrammarEngine):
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
