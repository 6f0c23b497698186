#!/usr/bin/env python3
"""Make the committed test recordings: the paper's scenario utterances spoken by espeak-ng in a few voices.

Needs espeak-ng and sox (Debian: `apt-get install espeak-ng sox`); the tests only read the WAV files this
writes, so they need neither. Run from anywhere: `python tests/audio/make_recordings.py`. Every file is
16 kHz, mono, 16-bit PCM. `recordings.tsv` lists each file, the world it belongs to, the voice, the set (`paper`: the paper's
scenario utterances; `more`: the rest of the robot's language) and what is said in it (utterances of a
multi-utterance file separated by ' | '); the tests and `doinstead bench-speech`
read it for the reference words.
"""
from __future__ import annotations

import subprocess
import tempfile
import wave
from pathlib import Path

HERE = Path(__file__).resolve().parent
RATE = 16000
VOICES = ("en-us", "en-us+Linda", "en-us+klatt4")  # a male, a female and a Klatt-synthesised voice
SPEED = 175  # words per minute (espeak-ng's default)
LEAD = 0.5  # seconds of silence before and after the speech of a multi-utterance recording

# name -> (world, text): the paper's scenario utterances (§4.1.1 Scenario 1, §4.1.3 Scenario 3, §4.2
# Scenario 5), then more of the robot's language: other worlds, multi-word phrases, a taught meal.
UTTERANCES = {
    "go_beta": ("office", "Go to the Beta desk."),
    "actually_alpha": ("office", "Actually, go to the Alpha desk."),
    "retrieve_alpha": ("office", "Retrieve the block from the Alpha desk."),
    "use_beta": ("office", "Actually, use the Beta desk."),
    "alpha_instead": ("office", "Go to the Alpha desk instead."),
    "stop": ("office", "Stop."),
    "meal_three": ("kitchen", "Deliver meal number three."),
    "meal_one_instead": ("kitchen", "Deliver meal number one instead."),
    "meal_two_fries": ("kitchen", "Deliver meal number two with fries instead of grapes."),
    "meal_four": ("kitchen", "Meal number four is peanut butter, orange juice and milk."),
    "turn_socket": ("tools", "Turn it with the socket."),
    "mean_pliers": ("tools", "I mean, try the pliers."),
    "grab_square": ("blocks", "Grab the square block."),
    "arch_one": ("blocks", "Actually, try the arch one."),
    # more of the language, first kept aside as a held-out set (the decoder settings were chosen on both)
    "go_alpha": ("office", "Go to the Alpha desk."),
    "no_beta": ("office", "No, the Beta desk."),
    "retrieve_beta": ("office", "Retrieve the block from the Beta desk."),
    "sorry_alpha": ("office", "Sorry, use the Alpha desk."),
    "where": ("office", "Where are you?"),
    "thanks": ("office", "Thank you."),
    "meal_two": ("kitchen", "Deliver meal number two."),
    "meal_three_instead": ("kitchen", "Actually, deliver meal number three instead."),
    "meal_three_milk": ("kitchen", "Deliver meal number three with milk instead of fries."),
    "tighten_wrench": ("tools", "Tighten the bolt with the wrench."),
    "use_hammer": ("tools", "Actually, use the hammer."),
    "pick_red": ("blocks", "Pick up the red block."),
    "wait_blue": ("blocks", "Wait, the blue one."),
    "move_up": ("map", "Move up three steps."),
    "move_left": ("map", "Actually, move left two steps."),
    "other_one": ("office", "No, the other one."),
    "other_desk": ("office", "Actually, go to the other desk."),
    "another_tool": ("tools", "No, another tool."),
}
PAPER = ("go_beta", "actually_alpha", "retrieve_alpha", "use_beta", "meal_three", "meal_one_instead")
# Recordings of several utterances, split by silence when heard: the scenarios as one would say them,
# with the silence (seconds) between them. Heard from a recording, an utterance is said when it ends, so
# the correction comes about as late as in the typed transcript: in Scenario 1 while the robot drives to
# the Beta desk, in Scenario 3 on its way to the Alpha desk, in Scenario 5 once the soda is on the plate
# (8.9 s in).
SCENARIOS = {
    "scenario1": ("office", ("go_beta", "actually_alpha"), 1.0),
    "scenario3": ("office", ("retrieve_alpha", "use_beta"), 1.0),
    "scenario5": ("kitchen", ("meal_three", "meal_one_instead"), 7.5),
}


def speak(text: str, voice: str, out: Path) -> None:
    with tempfile.TemporaryDirectory() as tmp:
        raw = Path(tmp) / "raw.wav"
        subprocess.run(["espeak-ng", "-v", voice, "-s", str(SPEED), "-w", str(raw), text], check=True)
        # 3 dB of headroom: resampling espeak-ng's full-scale output would clip
        subprocess.run(["sox", str(raw), "-r", str(RATE), "-c", "1", "-b", "16", str(out), "gain", "-3"], check=True)


def frames(path: Path) -> bytes:
    with wave.open(str(path), "rb") as w:
        assert (w.getframerate(), w.getnchannels(), w.getsampwidth()) == (RATE, 1, 2), path
        return w.readframes(w.getnframes())


def write(path: Path, data: bytes) -> None:
    with wave.open(str(path), "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(RATE)
        w.writeframes(data)


def main() -> None:
    rows = ["file\tworld\tvoice\tset\ttext"]
    lead = b"\0\0" * int(LEAD * RATE)
    for voice in VOICES:
        tag = voice.replace("+", "_").lower()
        for name, (world, text) in UTTERANCES.items():
            out = HERE / f"{name}.{tag}.wav"
            speak(text, voice, out)
            rows.append(f"{out.name}\t{world}\t{voice}\t{'paper' if name in PAPER else 'more'}\t{text}")
        for name, (world, parts, gap) in SCENARIOS.items():
            out = HERE / f"{name}.{tag}.wav"
            pieces = [frames(HERE / f"{p}.{tag}.wav") for p in parts]
            write(out, lead + (b"\0\0" * int(gap * RATE)).join(pieces) + lead)
            rows.append(f"{out.name}\t{world}\t{voice}\tpaper\t{' | '.join(UTTERANCES[p][1] for p in parts)}")
    # One recording in another format, for the resampling path: 44.1 kHz stereo.
    src = HERE / "go_beta.en-us.wav"
    subprocess.run(["sox", str(src), "-r", "44100", "-c", "2", str(HERE / "go_beta.44k-stereo.wav")], check=True)
    (HERE / "recordings.tsv").write_text("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
