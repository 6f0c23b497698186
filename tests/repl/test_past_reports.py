"""A mistake reported in the past tense corrects what it names: the report clauses ("I gave you the wrong place.",
"Error on my part:") say no value; the clause after them does ("It should have been ...", "I meant ...")."""
from __future__ import annotations

import re

import pytest

from nlu.past_reports import reported
from repl.session import Session


def _plain(text: str) -> str | None:
    return reported(" ".join(re.findall(r"[a-z0-9']+|,", text.lower())))


@pytest.mark.parametrize("text,plain", [
    ("I gave you the wrong place. It should have been the lake.", "no, the lake"),
    ("Error on my part: the block should've been the green box.", "no, the green box"),
    ("Oh shoot, I told you the wrong tool, I meant the mallet, sorry about that.", "no, the mallet"),
    ("That was the wrong meal. It should have been meal three.", "no, meal three"),
    ("Excuse me, I gave you the wrong room, it was the lounge I wanted.", "no, the lounge"),
    ("Correction to my last instruction: the tool was supposed to be the pliers.", "no, the pliers"),
    ("ugh i shouldve said the office lol", "no, the office"),
    ("You've got the wrong desk. It has to be the Alpha desk, I'm afraid.", "no, the alpha desk"),
])
def test_a_report_is_said_as_the_correction(text, plain):
    assert _plain(text) == plain


@pytest.mark.parametrize("text", ["use the wrench", "the red block is on the desk", "it is the blue one",
                                  "I gave you the book", "that was great", "the bolt should be tight"])
def test_not_reports(text):
    assert _plain(text) is None


@pytest.mark.parametrize("world,first,then,fact", [
    ("map", "Go to the city.", "I gave you the wrong place. It should have been the lake.", ("at", "robot", "lake")),
    ("building", "go to the lab", "wait i shouldve said the lounge lol", ("at", "robot", "lounge")),
    ("tools", "Loosen the bolt with the pliers.", "Correction to the last instruction: the tool should have been the "
     "screwdriver.", ("loosened", "bolt", "screwdriver")),
    ("kitchen", "Serve meal two.", "That was the wrong meal. It should have been meal one.", ("on", "milk", "plate")),
    ("office", "Pick up the red block.", "Oh dear, I told you the wrong block, it was the blue one I wanted.",
     ("holding", "robot", "blue_block")),
])
def test_a_report_after_the_task_is_done_corrects_it(world, first, then, fact):
    s = Session(world)
    assert s.say(first) == ["OK."]
    s.run_until_idle(120)
    assert s.say(then)[0] == "OK."
    s.run_until_idle(120)
    assert fact in s.facts()
