"""The name of what is taught, when it is no plain verb: a thing's name said with its article ("a sweet treat",
"the switcheroo"), and a built-in's words with more to them ("pass me the screwdriver", "make the meal four",
"deliver a letter to the farm"), which are a phrase of their own rather than the built-in."""
from __future__ import annotations

from nlu import words as W
from nlu.lexicon import Lexicon, Token
from nlu.reference import resolve
from nlu.semantics import Arg, Instruction, Problem

# What may lead a name that is a thing's ("a sweet treat", "my fruit plate"): the name is the words after it.
NAME_ARTICLES = ("a", "an", "the", "my", "your", "our", "some", "his", "her", "their")
# What points at a name in a step that opens a lesson: "watch!! this is a bunny hop".
POINTING = ("this is", "here's", "here is", "this one is", "this is called", "this one's called", "this is the",
            "now this is", "called", "named", "known as")
# Words a built-in's reading leaves out that the person said as part of the name: "pass me the screwdriver".
_LEFT_OUT = ("ME", "US", "HIM", "HER", "THEM")


def without_article(tokens: list[Token]) -> list[Token] | None:
    """A name led by an article or a possessive whose next word is new ("a sweet treat", "the bunny hop"): the
    words after it; None when the name is led by none, or its words after it are the world's own."""
    if len(tokens) < 2 or tokens[0].text.lower() not in NAME_ARTICLES or tokens[1].kind != "UNKNOWN":
        return None
    return tokens[1:]


def more_than_built_in(tokens: list[Token], ins: Instruction, lexicon: Lexicon) -> bool:
    """Whether a name the robot reads as one of its built-in actions says more than that action: a person it
    leaves out ("pass me the screwdriver": picking up), or a thing this world has not, which can only be a word
    of the name ("make the meal four" where no meal four is known, "deliver a letter")."""
    if any(t.kind in _LEFT_OUT for t in tokens):
        return True
    return any(_nothing_here(arg, lexicon) for arg in ins.args)


def _nothing_here(arg: Arg, lexicon: Lexicon) -> bool:
    """Whether a thing's words name nothing of this world, wherever it may be now (a thing held since, or moved,
    is still of this world)."""
    if arg.symbol is not None or arg.ref.pronoun:
        return False  # a direction, a distance, "something", "it": no thing to look for
    got = resolve(arg.ref, arg.sem_type, lexicon.entities)
    return isinstance(got, Problem) and not got.candidates



def as_digits(words: list[str]) -> list[str]:
    """Number words as the digits a taught name keeps them in ("meal four" -> "meal 4"), so a name said again
    in words is the same name."""
    return [str(W.NUMBERS[w]) if w in W.NUMBERS else w for w in words]
