"""Who a lesson is for or like, said in its name: "swap the blocks for Sam", "make tea like Grandma does", "clear
Maria's desk"; where and when it is said ("sightsee around here"). People the robot cannot know are no part of what it learns: the name is read without them, and
the robot says what it skipped ("(I skipped 'for Sam'.)"), which `:why` lists."""
from __future__ import annotations

from nlu.lexicon import Lexicon
from nlu.talk_words import TALK_WORDS

# What introduces who a lesson is for or like, at the end of its name.
_FOR_WHOM = ("for", "like", "just like", "to")
# The person teaching, at the end of a name: "present the red block to me", "make a snack for us".
_TO_ME = (("to", "me"), ("for", "me"), ("to", "us"), ("for", "us"))
# What may follow the person: "like Grandma does", "the way my mum did it".
_AFTER = ("does", "did", "do", "does it", "did it", "do it", "used to", "always does", "likes it", "wants it")
# Anyone at a place, said in a name: the place is what the lesson is done at ("wave to someone at a desk").
_SOMEONE = ("someone", "somebody", "anyone", "anybody", "whoever", "people", "everyone", "everybody")
_WHERE_ONE_IS = ("at", "by", "on", "in", "near")
# Where and when a lesson is said, at the end of its name: no part of what is done ("sightsee around here").
_HERE_AND_NOW = tuple(sorted((
    "around here", "round here", "in here", "here", "over here", "out here", "right here", "there", "over there",
    "now", "right now", "today", "tonight", "every morning", "every day", "each morning", "each day", "for a bit",
    "for a while", "real quick", "properly", "nicely", "quickly", "again"), key=lambda t: -len(t.split())))
_THEIR = ("a", "an", "the", "my", "our", "your", "his", "her", "their", "some")
_MOST_WORDS = 3  # a person's name is a few words ("my old aunt Mary")


def _unknown(word: str, lexicon: Lexicon) -> bool:
    tags = lexicon.tag(word)
    return bool(tags) and all(t.kind == "UNKNOWN" for t in tags) and word not in TALK_WORDS


def _person(words: list[str], lexicon: Lexicon) -> bool:
    """A few words naming someone the robot cannot know: none of them a word of the robot or the world
    ("Sam", "my mum", "the guests"), and not "me" or "you"."""
    core = [w for w in words if w not in ("my", "the", "our", "your", "his", "her", "old", "a", "an", "some")]
    return bool(core) and len(words) <= _MOST_WORDS and all(_unknown(w, lexicon) for w in core)


def without_people(name: list[str], lexicon: Lexicon) -> tuple[list[str], list[str]]:
    """A lesson's name without the people in it: (the name, the words left out)."""
    out, skipped = list(name), []
    if len(out) > 3 and tuple(out[-2:]) in _TO_ME:
        return out[:-2], [" ".join(out[-2:])]
    for tail in _HERE_AND_NOW:  # "sightsee around here", "tidy up in here every morning": where and when it is said
        n = len(tail.split())
        if len(out) > n and " ".join(out[-n:]) == tail:
            kept, more = without_people(out[:-n], lexicon)
            return kept, [*more, tail]
    for i, w in enumerate(out):  # "clear Maria's desk": whose it is, the desk is still the desk
        if i > 0 and w.endswith("'s") and _unknown(w, lexicon) and i + 1 < len(out) and not _unknown(out[i + 1], lexicon):
            skipped.append(w)
            out[i] = "the"
    for i in range(1, len(out) - 1):  # "wave hello to someone at a desk": the someone is whoever is at the desk
        if out[i] in _SOMEONE and out[i + 1] in _WHERE_ONE_IS and i + 2 < len(out):
            skipped.append(f"{out[i]} {out[i + 1]}")
            return [*out[:i], *out[i + 2:]], skipped
    for lead in _FOR_WHOM:
        n = len(lead.split())
        for i in range(1, len(out) - n + 1):
            if out[i:i + n] != lead.split():
                continue
            rest = out[i + n:]
            for tail in sorted(_AFTER, key=len, reverse=True):
                if " ".join(rest).endswith(" " + tail):
                    rest = rest[: -len(tail.split())]
                    break
            # "to" leads a person only with its article ("to a patient", "to my mum"): "put a box to bed" is a name
            if rest and _person(rest, lexicon) and (lead != "to" or rest[0] in _THEIR):
                skipped.append(" ".join(out[i:]))
                return out[:i], skipped
    return out, skipped
