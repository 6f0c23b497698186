"""Contractions expanded, and the ways people lead into a request, which fill no slot of it.

A pronoun's contraction ("I'd", "you'll", "we've") is read as its two words wherever it stands. A request's
lead-in is a subject, a modal, a hedge and a verb of wanting, in any of their combinations: "I'd really like
it if you'd", "I'll need you to", "what I'd love is for you to", "you will" -- each skipped as "please" is, and
listed by `:why`."""
from __future__ import annotations

from itertools import product

# Only a pronoun's 'd, 'll, 've and 're: "that's", "it's", "don't" and "what's" have tables of their own.
CONTRACTIONS = {f"{p}'{c}": f"{p} {w}" for p in ("i", "you", "we", "they", "he", "she")
                for c, w in (("d", "would"), ("ll", "will"), ("ve", "have"))}

_SUBJECTS = ("i", "we")
_MODALS = ("would", "will", "")
_HEDGES = ("", "really", "quite", "so", "just", "also")
_WANTS = ("like", "love", "want", "need", "prefer", "appreciate")
_THEN = ("", "you to", "it if you would", "it if you could", "for you to", "that you", "if you would",
         "if you could", "to have you", "you")
_OPENERS = ("", "what ", "basically what ", "so what ")
_ENDS = ("", " is", " is for you to", " is that you", " is if you")


def _leads() -> tuple[str, ...]:
    out: set[str] = set()
    for s, m, h, w, t in product(_SUBJECTS, _MODALS, _HEDGES, _WANTS, _THEN):
        out.add(" ".join(x for x in (s, m, h, w, t) if x))
    for o, s, m, h, w, e in product(_OPENERS[1:], _SUBJECTS, _MODALS, _HEDGES, ("like", "love", "want", "need"), _ENDS):
        out.add(o + " ".join(x for x in (s, m, h, w) if x) + e)
    out.update(f"you {m}" for m in ("will", "would", "shall", "must", "are going to", "are gonna"))
    out.update(("i will need you to", "i will have you", "we will need you to"))
    # "gonna go to the desk", "you're gonna grab it": said of what comes next ("going to" is left alone, as
    # "going to the desk" goes there)
    out.update(("gonna", "you gonna", "you're gonna", "youre gonna", "ur gonna", "we're gonna", "you are gonna"))
    # "ur gonna wanna grab the spanner", "you'll want to": what the person wants done, said of the robot
    out.update(f"{s} {w}" for s in ("gonna", "you gonna", "you're gonna", "youre gonna", "ur gonna", "you are gonna",
                                   "you will", "you are going to", "you're going to") for w in ("wanna", "want to"))
    out.update(("wanna", "yo", "yo yo", "your going to want to", "going to want to", "you're going to want to",
                "you are going to want to", "you will want to", "you'll want to"))  # chat forms written out
    out.update(POLITE_TAILS)
    out.update(PREFACES)
    return tuple(sorted(out))


# Said after a request and asking nothing more of it: "..., if it's no trouble", "..., when you get a chance".
POLITE_TAILS = tuple(f"{i} {w}" for i in ("if", "only if") for w in (
    "it's no trouble", "it is no trouble", "it's not too much trouble", "it is not too much trouble",
    "it's not any trouble", "you don't mind", "you do not mind", "you dont mind", "possible", "that's ok",
    "that's okay", "that's alright", "that's all right", "that is ok", "that is okay", "that is alright", "you please",
    "you get a chance", "you have a moment", "you have a minute", "it's ok", "it's okay", "it's alright",
    "it is ok", "it is okay", "it's not a bother", "it's no bother", "it is no bother", "that's fine",
    "that's no trouble")) + ("when you get a chance", "when you have a moment", "whenever you can",
                             "when you can", "no rush", "no hurry", "in your own time", "at your leisure",
                             # a tag question or a thanks in advance: "..., won't you? That'd be great."
                             "won't you", "wont you", "wouldn't you", "can't you", "will ya", "won't ya",
                             *(f"that{b} be {w}" for b in ("'d", " would", " will", "'ll") for w in (
                                 "great", "lovely", "nice", "perfect", "wonderful", "brilliant", "awesome", "fab",
                                 "fantastic", "helpful", "super", "grand", "ace", "amazing")))
# Said before a request to announce it: "Okay so here's the thing, I'd really like ...".
PREFACES = ("here's the thing", "here is the thing", "here's the deal", "here is the deal", "here's what",
            "here is what", "the thing is", "so here's the thing", "so the thing is", "here's the plan",
            "here is the plan", "here's my request", "here's what i want", "here's what i need",
            "it's time to", "it is time to", "now it's time to", "time to", "y'know what", "you know what",
            "ya know what", "i reckon", "i reckon we should", "i reckon you should", "we should", "i think we should",
            "maybe we should", "we ought to", "you ought to", "we need to", "we'd better", "you'd better",
            "we had better", "you had better", "let's go ahead and")


REQUEST_LEADS = _leads()


# Two words run together as one: "goto the Beta desk".
RUN_TOGETHER = {"goto": "go to", "gotoo": "go to", "into": "into", "nvm": "never mind", "nevermind": "never mind"}


def expanded(words: list[str]) -> list[str]:
    """The words with each pronoun's contraction as its two words (capitals kept on the first), and two words
    run together as one ("goto") as the two."""
    out: list[str] = []
    for w in words:
        if w.lower() in RUN_TOGETHER and " " in RUN_TOGETHER[w.lower()]:
            out.extend(RUN_TOGETHER[w.lower()].split())
            continue
        full = CONTRACTIONS.get(w.lower())
        out.extend([w.split("'")[0], full.split()[1]] if full else [w])
    return out
