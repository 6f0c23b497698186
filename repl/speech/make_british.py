#!/usr/bin/env python3
"""Make repl/speech/british.dict: British pronunciations of every word the shipped worlds' grammars listen
for, from espeak-ng's en-gb and en-gb-x-rp dictionaries, in the en-us model's phones (ARPAbet).

pocketsphinx's dictionary (CMUdict) is American: "beta" is B EY T AH, "deliver" ends in ER, "block" has the
father vowel. A British speaker's "beta" (B IY T AH), "number" (N AH M B AH) and "block" (B L AO K) then
score as other words. Needs espeak-ng (Debian: apt-get install espeak-ng); the engine only reads the file
this writes. Words the file lacks (a world of one's own, a taught word) get the variants of
pronunciations.british_by_rule. Run: `python -m repl.speech.make_british`.
"""
from __future__ import annotations

import re
import subprocess
from pathlib import Path

HERE = Path(__file__).resolve().parent
VOICES = ("en-gb", "en-gb-x-rp")

# espeak-ng's phoneme mnemonics (`espeak-ng -x`) for English, as ARPAbet; longest first when reading.
PHONES = {
    "aI@": "AY AH", "aU@": "AW AH", "i@3": "IH AH", "e@": "EH", "i@": "IH AH", "U@": "UH AH", "O@": "AO",
    "A@": "AA", "3:": "ER", "@L": "AH L", "@5": "AH", "@2": "AH", "a#": "AH", "I2": "IH", "I#": "IH",
    "i:": "IY", "u:": "UW", "A:": "AA", "O:": "AO", "eI": "EY", "aI": "AY", "OI": "OY", "aU": "AW", "oU": "OW",
    "@U": "OW", "tS": "CH", "dZ": "JH", "t#": "T", "@": "AH", "3": "AH", "I": "IH", "E": "EH", "a": "AE",
    "0": "AO", "V": "AH", "U": "UH", "i": "IY", "u": "UW", "O": "AO", "A": "AA",
    "p": "P", "b": "B", "t": "T", "d": "D", "k": "K", "g": "G", "f": "F", "v": "V", "T": "TH", "D": "DH",
    "s": "S", "z": "Z", "S": "SH", "Z": "ZH", "h": "HH", "m": "M", "n": "N", "N": "NG", "l": "L", "r": "R",
    "w": "W", "j": "Y", "x": "K", "?": "T",
}


def arpabet(espeak: str) -> str | None:
    """'b_'i:_t_@' -> 'B IY T AH'; None if a phone is not in PHONES."""
    out = []
    for part in espeak.split("_"):
        part = re.sub(r"[',%=:]+$", "", part.replace("'", "").replace(",", "").replace("%", "").replace("=", "")) \
            if part not in PHONES else part
        part = part.strip()
        if not part or part in ("-", "|"):
            continue
        at = 0
        while at < len(part):
            for n in (3, 2, 1):
                if part[at:at + n] in PHONES:
                    out.append(PHONES[part[at:at + n]])
                    at += n
                    break
            else:
                if part[at] in ":;-|":  # length marks and syllable breaks
                    at += 1
                    continue
                return None
    return " ".join(out) or None


def espeak(words: list[str], voice: str) -> list[str]:
    """Each word's phonemes (one espeak-ng call for all: a line each)."""
    text = "\n".join(words)
    out = subprocess.run(["espeak-ng", "-q", "-v", voice, "-x", "--sep=_"], input=text, capture_output=True,
                         text=True, check=True).stdout
    return [line.strip() for line in out.splitlines() if line.strip()]


def grammar_words() -> list[str]:
    from repl.session import Session
    from repl.speech import grammar as G

    words: set[str] = set()
    for world in sorted(p.stem for p in (HERE.parents[1] / "sim2d" / "worlds").glob("*.toml")):
        words |= set(G.build(Session(world).lexicon).words)
    return sorted(w for w in words if re.fullmatch(r"[a-z']+", w))


def main() -> None:
    words = grammar_words()
    lines = []
    for voice in VOICES:
        said = espeak(words, voice)
        if len(said) != len(words):  # one line per word is what the lookup below relies on
            raise SystemExit(f"espeak-ng gave {len(said)} lines for {len(words)} words ({voice})")
        for w, ph in zip(words, said):
            a = arpabet(ph)
            if a and f"{w}\t{a}" not in lines:
                lines.append(f"{w}\t{a}")
    lines.sort()
    (HERE / "british.dict").write_text(
        "# British pronunciations (espeak-ng en-gb, en-gb-x-rp) in ARPAbet: made by make_british.py\n"
        + "\n".join(lines) + "\n")
    print(f"{len(lines)} pronunciations of {len(words)} words")


if __name__ == "__main__":
    main()
