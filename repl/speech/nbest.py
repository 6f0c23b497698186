"""The n-best list of an utterance: the decoder's best sentence and its neighbours in the robot's language,
each scored on the same sounds by forced alignment.

pocketsphinx's own n-best (A* over the word lattice) took 7 to 70 seconds an utterance here and ignored the
grammar's end, so the neighbours are made from the lexicon instead, where mishearings that matter happen:
  - a name, descriptor, number or noun swapped for another of its kind ("the beta desk" / "the alpha desk"):
    the mishearing that turns one valid command into another;
  - a name left without its noun and words after it ("go to the beta then stop"), the noun put back ("go to
    the beta desk"): a quiet noun's sound taken by an editing term or a second step.
Each is aligned to the sounds (some 15 ms each); what cannot be aligned within the beams is left out.

Tried and left: swapping a word or two, of any kind, for a phrase of the robot's whose phones differ in at
most half of them ("no" / "go", "into" / "go to"). In four voices (en+f3, en-us+f4, en-gb, en-us+m7)
sentences right fell from 128 to 119 of 168 and RTF rose from 0.44 to 0.57: the real mishearings ("grab" as
"not", "try" as "actually") are not near in the dictionary's phones, and the near ones that were added won
on sounds alone where the decoder had been right.
"""
from __future__ import annotations

from dataclasses import dataclass

from nlu.lexicon import Lexicon

SWAPPED_KINDS = ("NAME", "ADJ", "NOUN", "NUM")
MAX_CANDIDATES = 12


@dataclass(frozen=True)
class Candidate:
    words: tuple[str, ...]
    score: float  # the alignment's log score per frame, in thousandths (higher fits better)
    how: str  # "decoded", "swapped beta for alpha", "noun put back"

    @property
    def text(self) -> str:
        return " ".join(self.words)


def neighbours(words: list[str], lexicon: Lexicon, sayable: set[str]) -> list[tuple[tuple[str, ...], str]]:
    """The sentences near `words` worth scoring, with how each was made; only words in `sayable`."""
    by_kind: dict[str, list[str]] = {}
    for phrase, kind in lexicon.phrases.items():
        if kind in SWAPPED_KINDS and len(phrase) == 1 and phrase[0] in sayable and phrase[0].isalpha():
            by_kind.setdefault(kind, []).append(phrase[0])
    out: list[tuple[tuple[str, ...], str]] = []
    seen = {tuple(words)}

    def add(ws: list[str], how: str) -> None:
        if tuple(ws) not in seen and len(out) < MAX_CANDIDATES:
            seen.add(tuple(ws))
            out.append((tuple(ws), how))

    nouns = {n: [e.kind for e in lexicon.entities if n in e.names + e.descriptors and e.kind in sayable]
             for n in {w for w in words}}
    for i, w in enumerate(words):  # the noun put back after a name left without it
        for noun in dict.fromkeys(nouns.get(w, [])):
            if i + 1 < len(words) and words[i + 1] in (noun, "one"):
                continue
            add(words[: i + 1] + [noun], f"'{noun}' put back after '{w}'")
    for i, w in enumerate(words):  # one word swapped for another of its kind
        kind = lexicon.phrases.get((w,))
        for other in by_kind.get(kind or "", []):
            if other != w:
                add(words[:i] + [other] + words[i + 1:], f"'{other}' for '{w}'")
    return out
