#!/usr/bin/env python3
"""Make the accent recordings: every text of ../make_recordings.py (the paper's Scenario 1, 3 and 5 utterances
and the rest of the robot's language) spoken by espeak-ng in eleven voices, American and British, male and
female, and the paper's six sentences in sixteen voices more, for `doinstead bench-speech`'s per-voice table.

Needs espeak-ng and sox (Debian: `apt-get install espeak-ng sox`); the bench and the tests only read the WAV
files this writes (16 kHz, mono, 16-bit PCM). `recordings.tsv` here has the columns of ../recordings.tsv and
one more, `group`: `tuned` for the voices the decoder's settings were chosen on, `held-out` for the voices
kept aside (chosen before any setting was tried, and not looked at while tuning), `unseen` for the voices
recorded only after the tuning was done. The scenario recordings of
two utterances are not made again here: they are the paper's sentences, which are here one by one.

A recording already there is kept (espeak-ng's output differs a little between versions); `--again` makes
every one anew.
"""
from __future__ import annotations

import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
from make_recordings import UTTERANCES, set_of, speak  # noqa: E402

# voice -> (accent, sex, group). The seven voices, one more American female, tuned; three held out.
VOICES = {
    "en-us+m3": ("American", "male", "tuned"),
    "en-us+m5": ("American", "male", "tuned"),
    "en-us+f2": ("American", "female", "tuned"),
    "en-us+f4": ("American", "female", "tuned"),
    "en-gb": ("British", "male", "tuned"),
    "en-gb-x-rp": ("British", "male", "tuned"),
    "en+f3": ("British", "female", "tuned"),
    "en+m3": ("British", "male", "tuned"),
    "en-gb+f2": ("British", "female", "held-out"),
    "en-gb-x-rp+m4": ("British", "male", "held-out"),
    "en-us+m7": ("American", "male", "held-out"),
}
# Voices measured only after all the tuning (2026-12-15), on the paper's six sentences: every other English
# accent espeak-ng has (Scots, Lancaster, West Midlands, Caribbean, New York) and more of its variants.
UNSEEN = ["en-us+f1", "en-us+f3", "en-us+m1", "en-us+m2", "en-us+Annie", "en-us-nyc", "en-gb+f1", "en-gb+f4",
          "en-gb+m2", "en-gb+Andy", "en-gb-x-rp+f3", "en+f5", "en-gb-scotland", "en-gb-x-gbclan",
          "en-gb-x-gbcwmd", "en-029"]


def tag(voice: str) -> str:
    return voice.replace("+", "_").lower()


def main(again: bool = False) -> None:
    rows = ["file\tworld\tvoice\tset\tgroup\ttext"]
    every = [(v, g, False) for v, (_accent, _sex, g) in VOICES.items()] + [(v, "unseen", True) for v in UNSEEN]
    for voice, group, paper_only in every:
        for name, (world, text) in UTTERANCES.items():
            if paper_only and set_of(name) != "paper":
                continue
            out = HERE / f"{name}.{tag(voice)}.wav"
            if again or not out.is_file():
                speak(text, voice, out)
            rows.append(f"{out.name}\t{world}\t{voice}\t{set_of(name)}\t{group}\t{text}")
    (HERE / "recordings.tsv").write_text("\n".join(rows) + "\n")


if __name__ == "__main__":
    main(again="--again" in sys.argv[1:])
