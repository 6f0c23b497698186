"""The recognisers, pocketsphinx (its wheel ships an en-us model) and Vosk (given a model directory), made.

Both listen for the robot's language only, unless opened with open_vocabulary: pocketsphinx through a
JSGF grammar generated from the lexicon and the lark grammar, Vosk through the grammar's word list. The
grammar is regenerated whenever the lexicon's vocabulary changes (another world, a taught meal or verb).
Every word is checked against the engine's dictionary before the grammar is built; a missing one is left
out and named in a message, so the rest can still be heard.

    grammar_engine  what both share: following the lexicon, decoding into Heard
    sphinx_engine   pocketsphinx, and the settings it was tuned with
    vosk_engine     Vosk
"""
from __future__ import annotations

import atexit

from repl.speech.errors import SpeechError
# Engine and Heard: the interface and its result, imported from here by the engines' users
from repl.speech.grammar_engine import Engine, GrammarEngine, Heard  # noqa: F401
from repl.speech.sphinx_engine import PocketsphinxEngine
from repl.speech.vosk_engine import VOSK_HINT, VoskEngine, vosk_model_dir

ENGINES = ("pocketsphinx", "vosk")


_SHARED: dict[tuple[object, ...], tuple[GrammarEngine, list[str]]] = {}
atexit.register(_SHARED.clear)  # free the models while their libraries are still loaded


def shared_engine(asr: str | None = None, vosk_model: str | None = None,
                  open_vocabulary: bool = False) -> tuple[GrammarEngine, list[str]]:
    """make_engine's answer, made once per process: a model and its grammars load once however many
    sessions (or tests) listen. Each session's lexicon is set with update() before decoding."""
    key = (asr, str(vosk_model_dir(vosk_model)), open_vocabulary)
    if key not in _SHARED:
        _SHARED[key] = make_engine(asr, vosk_model, open_vocabulary)
    return _SHARED[key]


def make_engine(asr: str | None = None, vosk_model: str | None = None,
                open_vocabulary: bool = False) -> tuple[GrammarEngine, list[str]]:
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
