#!/usr/bin/env python3
"""Make the committed test recordings: the paper's scenario utterances spoken by espeak-ng in a few voices.

Needs espeak-ng and sox (Debian: `apt-get install espeak-ng sox`); the tests only read the WAV files this
writes, so they need neither. Run from anywhere: `python tests/audio/make_recordings.py`. Every file is
16 kHz, mono, 16-bit PCM. `recordings.tsv` lists each file, the world it belongs to, the voice, the set (`paper`: the paper's
scenario utterances; `more`: the rest of the robot's language; `tolerant`: the phrasings the tolerant
understanding added, requests, everyday editing terms, cancelling, putting down, numbers in words,
sequences, contrast; `answers`: the answers to "Did you say ...?") and what is said in it (utterances of a multi-utterance file separated by ' | '); the
tests and `doinstead bench-speech` read it for the reference words.

A recording already there is kept (espeak-ng's output differs a little between its versions, and the
committed figures are for the committed files); `--again` makes every one anew. `--flite` makes only the
recordings of flite's voices (flite/: voices built from real people's recordings, see FLITE_VOICES).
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
    # the tolerant understanding's phrasings (set `tolerant`)
    "could_beta": ("office", "Could you go to the Beta desk, please?"),
    "meant_alpha": ("office", "I meant the Alpha desk."),
    "never_mind": ("office", "Never mind."),
    "put_down": ("office", "Put it down."),
    "move_left_25": ("map", "Move left twenty five steps."),
    "alpha_and_pick": ("office", "Go to the Alpha desk and pick up the red block."),
    "not_beta": ("office", "Not the Beta desk, the Alpha desk."),
    "chicken_instead": ("kitchen", "Chicken instead of peaches."),
    # the answers to "Did you say ...?" (set `answers`)
    "yes": ("office", "Yes."),
    "no_answer": ("office", "No."),
}
ANSWERS = ("yes", "no_answer")
TOLERANT = ("could_beta", "meant_alpha", "never_mind", "put_down", "move_left_25", "alpha_and_pick", "not_beta",
            "chicken_instead")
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


def set_of(name: str) -> str:
    return "paper" if name in PAPER else "tolerant" if name in TOLERANT else "answers" if name in ANSWERS else "more"


def main(again: bool = False) -> None:
    rows = ["file\tworld\tvoice\tset\ttext"]
    lead = b"\0\0" * int(LEAD * RATE)
    for voice in VOICES:
        tag = voice.replace("+", "_").lower()
        for name, (world, text) in UTTERANCES.items():
            out = HERE / f"{name}.{tag}.wav"
            if again or not out.is_file():
                speak(text, voice, out)
            rows.append(f"{out.name}\t{world}\t{voice}\t{set_of(name)}\t{text}")
        for name, (world, parts, gap) in SCENARIOS.items():
            out = HERE / f"{name}.{tag}.wav"
            if out.is_file() and not again:
                rows.append(f"{out.name}\t{world}\t{voice}\tpaper\t{' | '.join(UTTERANCES[p][1] for p in parts)}")
                continue
            pieces = [frames(HERE / f"{p}.{tag}.wav") for p in parts]
            write(out, lead + (b"\0\0" * int(gap * RATE)).join(pieces) + lead)
            rows.append(f"{out.name}\t{world}\t{voice}\tpaper\t{' | '.join(UTTERANCES[p][1] for p in parts)}")
    # One recording in another format, for the resampling path: 44.1 kHz stereo.
    src = HERE / "go_beta.en-us.wav"
    if again or not (HERE / "go_beta.44k-stereo.wav").is_file():
        subprocess.run(["sox", str(src), "-r", "44100", "-c", "2", str(HERE / "go_beta.44k-stereo.wav")], check=True)
    (HERE / "recordings.tsv").write_text("\n".join(rows) + "\n")


# Voices built from recordings of real people: flite's (Debian: `apt-get install flite`), made from the CMU
# ARCTIC recordings: awb a Scottish man, rms an American man, kal16 an American man (diphones), slt an
# American woman. They are kept for measuring (the decoder's settings were never chosen on them): their
# recordings go to flite/ with group `real`, and `doinstead bench-speech` reports them apart.
FLITE_VOICES = ("awb", "rms", "kal16", "slt")
FLITE = HERE / "flite"
# The stop words said in several ways and at several speeds (flite's duration stretch: 0.8 faster, 1.3
# slower), for the stop spotter's figures (set `stop`).
STOPS = {"stop_please": "Please stop.", "halt": "Halt.", "freeze": "Freeze.", "stop_stop": "Stop, stop!",
         "stop_now": "Stop right now."}
STRETCHES = (0.8, 1.3)
# Corrections a mishearing turned into new commands in these voices ("now fetch blue block"), said here too.
FLITE_MORE = {"no_blue": ("blocks", "No, the blue block."), "no_alpha": ("office", "No, the Alpha desk.")}


def flite(text: str, voice: str, out: Path, stretch: float = 1.0) -> None:
    extra = ["--setf", f"duration_stretch={stretch}"] if stretch != 1.0 else []
    subprocess.run(["flite", "-voice", voice, *extra, "-t", text, "-o", str(out)], check=True)
    frames(out)  # flite's cmu voices speak 16 kHz mono 16-bit already: checked


def main_flite(again: bool = False) -> None:
    FLITE.mkdir(exist_ok=True)
    rows = ["file\tworld\tvoice\tset\tgroup\ttext"]
    lead = b"\0\0" * int(LEAD * RATE)
    for voice in FLITE_VOICES:
        said = {name: (world, text, set_of(name), 1.0) for name, (world, text) in UTTERANCES.items()}
        said |= {name: (world, text, "more", 1.0) for name, (world, text) in FLITE_MORE.items()}
        said |= {name: ("office", text, "stop", 1.0) for name, text in STOPS.items()}
        said |= {f"{name}_x{s}": ("office", text, "stop", s) for name, text in {"stop": "Stop.", **STOPS}.items()
                 for s in STRETCHES}
        for name, (world, text, kind, stretch) in said.items():
            out = FLITE / f"{name}.{voice}.wav"
            if again or not out.is_file():
                flite(text, voice, out, stretch)
            rows.append(f"{out.name}\t{world}\tflite {voice}\t{kind}\treal\t{text}")
        for name, (world, parts, gap) in SCENARIOS.items():
            out = FLITE / f"{name}.{voice}.wav"
            if again or not out.is_file():
                pieces = [frames(FLITE / f"{p}.{voice}.wav") for p in parts]
                write(out, lead + (b"\0\0" * int(gap * RATE)).join(pieces) + lead)
            rows.append(f"{out.name}\t{world}\tflite {voice}\tpaper\treal\t{' | '.join(UTTERANCES[p][1] for p in parts)}")
    (FLITE / "recordings.tsv").write_text("\n".join(rows) + "\n")


if __name__ == "__main__":
    import sys

    if "--flite" in sys.argv[1:]:  # the flite voices only (espeak-ng and sox not needed)
        main_flite(again="--again" in sys.argv[1:])
    else:
        main(again="--again" in sys.argv[1:])
        main_flite(again="--again" in sys.argv[1:])
