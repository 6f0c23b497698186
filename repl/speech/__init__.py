"""Offline speech input: recordings and the microphone, decoded by pocketsphinx (default; its wheel ships
an en-us model) or Vosk, listening only for the robot's language, and fed to the session as if typed.

    audio    WAV reading, mixing down and resampling to 16 kHz mono
    vad      cutting audio into utterances by voice activity
    grammar  the JSGF grammar and word list, generated from the lexicon and nlu/grammar.lark
    engines  pocketsphinx and Vosk behind one interface
    mic      the microphone (sounddevice / PortAudio)
    feed     a session's speech: what was heard, queued with its timing, fed to the session
"""
from repl.speech.errors import SpeechError
from repl.speech.feed import HEARD_PROMPT, Speech, speech_for

__all__ = ["SpeechError", "Speech", "speech_for", "HEARD_PROMPT"]
