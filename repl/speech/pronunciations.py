"""Pronunciation variants for the grammar's words: British ones beside CMUdict's American ones.

CMUdict (pocketsphinx's dictionary) says "beta" B EY T AH, "number" N AH M B ER, "block" B L AA K. A British
speaker's words then score as other words of the grammar: "go to the beta desk" was heard as "go to the
beta that is", "deliver meal number three" as nothing at all. Each word the grammar listens for is given,
beside its own pronunciations, the British ones of british.dict (espeak-ng's en-gb and RP dictionaries,
made by make_british.py for the shipped worlds' words), or for a word the file lacks (a world of one's own,
a taught word), its CMUdict pronunciation with the r dropped where British English drops it.

Tried and left: every English accent of espeak-ng's (Lancaster, West Midlands, Scots, Caribbean, New York
beside en-gb and RP) read from its IPA, where the accents differ, into 933 pronunciations of the 449 words
instead of these 450. The paper's sentences in the sixteen voices recorded after the tuning fell from 76 to
71 of 96, and en+f3's sentences from 28 to 22 of 42: more pronunciations gave the grammar's words more ways
to take each other's sounds than they gave the accents a way to be heard.
"""
from __future__ import annotations

from functools import lru_cache
from importlib import resources

VOWELS = frozenset("AA AE AH AO AW AY EH ER EY IH IY OW OY UH UW".split())


@lru_cache(maxsize=1)
def british() -> dict[str, tuple[str, ...]]:
    """british.dict: word -> its British pronunciations."""
    out: dict[str, list[str]] = {}
    for line in resources.files("repl.speech").joinpath("british.dict").read_text().splitlines():
        if line and not line.startswith("#"):
            word, phones = line.split("\t")
            out.setdefault(word, []).append(phones)
    return {w: tuple(p) for w, p in out.items()}


def _base(phone: str) -> str:
    return phone.rstrip("012")


def r_dropped(phones: str) -> str:
    """A rhotic pronunciation as a non-rhotic speaker says it: an r after a vowel and before a consonant or
    the end is not said ("number" N AH M B ER -> N AH M B AH, "card" K AA R D -> K AA D)."""
    ps = phones.split()
    out: list[str] = []
    for i, p in enumerate(ps):
        following = ps[i + 1] if i + 1 < len(ps) else None
        before_vowel = following is not None and _base(following) in VOWELS
        if _base(p) == "ER" and not before_vowel:
            out.append("AH")
        elif _base(p) == "R" and out and _base(out[-1]) in VOWELS and not before_vowel:
            if _base(out[-1]) in ("IH", "EH", "UH"):  # "here", "there", "tour": a schwa where the r was
                out.append("AH")
        else:
            out.append(p)
    return " ".join(out)


def high_voiced(phones: str) -> list[str]:
    """A word as a high voice's formants make it sound to a model of mostly lower voices: the short i (IH)
    heard as IY, one at a time, in a word of two or more vowels ("deliver" D IH L IH V ER -> D IH L IY V ER;
    in the high female voices it was heard as "get me the")."""
    ps = phones.split()
    if sum(_base(p) in VOWELS for p in ps) < HIGH_VOICED_MIN_VOWELS:
        return []
    return [" ".join(ps[:i] + ["IY"] + ps[i + 1:]) for i, p in enumerate(ps) if _base(p) == "IH"]


# Words of one vowel keep their own: "pick" as "peak" is a word, not an accent. On all the tuned voices'
# recordings: WER 7.4 -> 5.9% (en+f3 26.2 -> 17.6%, en-us+f4 29.0 -> 20.5%); the paper's sentences 58 -> 61 of
# 66 (en+f3 2 -> 4, en-us+f4 4 -> 5 of 6); every other voice as before.
HIGH_VOICED_MIN_VOWELS = 2
HIGH_VOICED = True


def variants(word: str, own: list[str]) -> list[str]:
    """The pronunciations to add for `word`, whose dictionary pronunciations are `own` (none of them again)."""
    said = {" ".join(_base(p) for p in o.split()) for o in own}
    extra = list(british().get(word, ())) or [r_dropped(o) for o in own]
    if HIGH_VOICED:
        extra += [h for o in [*own, *extra] for h in high_voiced(o)]
    out: list[str] = []
    for v in extra:
        v = " ".join(_base(p) for p in v.split())
        if v and v not in said:
            said.add(v)
            out.append(v)
    return out
