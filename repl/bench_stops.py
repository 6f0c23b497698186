"""`doinstead bench-speech`'s stop table: every recorded stop ("Stop.", "Halt.", "Please stop." ...) in
every voice, as recorded, played faster and slower, and mixed with room noise, heard as the robot hears it
(the grammar's pass and the stop spotter's, repl/speech/stops.py); a stop is missed when what is taken has
no stop word, and the robot would keep moving. False stops (a stop taken from an utterance without one)
are counted in the voice table, as recorded and at each --noise level.
"""
from __future__ import annotations

import re
from typing import Any

from repl.speech.audio import read_wav
from repl.speech.feed import has_grid
from repl.speech.noise import NOISE_LEVELS, SPEEDS, at_speed, with_noise
from repl.speech.stops import has_stop
from repl.speech.vad import split

# the ways each stop is played: (label, speed, SNR in dB or None for none added)
VARIANTS = (("as said", 1.0, None), *((f"x{s:g}", s, None) for s in SPEEDS),
            *((f"{n:g} dB", 1.0, n) for n in NOISE_LEVELS))


Recording = Any  # bench_speech.Recording (which imports this module)


def stop_recordings(recordings: list[Recording]) -> list[Recording]:
    """The recordings of one utterance said with a stop word."""
    return [r for r in recordings if len(r.utterances) == 1 and has_stop(re.findall(r"[a-z']+", r.utterances[0].lower()))]


def heard_stop(engine, samples) -> bool:  # type: ignore[no-untyped-def]
    """Whether the robot takes a stop from `samples`: any utterance the segmenter cuts holds a stop word."""
    return any(has_stop(engine.decode(seg.samples).words) for seg in split(samples, 16000))  # (as the robot takes it: a stop word)


def stop_table(engine, recordings: list[Recording]) -> list[str]:  # type: ignore[no-untyped-def]
    """Per voice, the stops missed of those said, in each way they are played; then the ones missed."""
    from repl.session import Session

    stops = stop_recordings(recordings)
    if not stops:
        return ["\n  stops missed: none of the recordings is of a stop"]
    missed: dict[tuple[str, str], int] = {}
    said: dict[tuple[str, str], int] = {}
    names: list[str] = []
    sessions: dict[str, object] = {}
    for r in stops:
        session = sessions.get(r.world) or sessions.setdefault(r.world, Session(r.world))
        engine.update(session.lexicon, has_grid(session))  # type: ignore[attr-defined]
        samples = read_wav(r.file).samples
        for label, speed, snr in VARIANTS:
            played = at_speed(samples, speed) if speed != 1.0 else samples
            played = with_noise(played, snr) if snr is not None else played
            for key in ((r.voice, label), ("all", label)):
                said[key] = said.get(key, 0) + 1
                missed[key] = missed.get(key, 0) + 0
            if not heard_stop(engine, played):
                for key in ((r.voice, label), ("all", label)):
                    missed[key] += 1
                names.append(f"{r.file.name} ({label})")
    voices = sorted({r.voice for r in stops}, key=lambda v: (v.startswith("flite"), v))
    head = "".join(f"{label:>10}" for label, _, _ in VARIANTS)
    lines = ["\n  stops missed per voice, of the stops said (as recorded, played faster and slower, in noise):",
             f"  {'voice':<16}{head}"]
    for v in [*voices, "all"]:
        lines.append(f"  {v:<16}" + "".join(f"{f'{missed[(v, l)]}/{said[(v, l)]}':>10}" for l, _, _ in VARIANTS))
    if names:
        lines.append("  missed: " + ", ".join(names))
    return lines
