"""What the robot makes of typed sentences in the office world: instructions, editing terms, problems."""
from __future__ import annotations

import pytest

from repl.session import Session


@pytest.fixture(scope="module")
def lexicon():
    return Session("office").lexicon


def read(lexicon, text):
    from nlu import understand

    return understand(text, lexicon)


@pytest.mark.parametrize(
    "text, action, edits",
    [
        ("Go to the Beta desk.", "goTo(beta_desk)", ()),
        ("go to the beta desk", "goTo(beta_desk)", ()),
        ("Drive to the Alpha desk please", "goTo(alpha_desk)", ()),
        ("Actually, go to the Alpha desk.", "goTo(alpha_desk)", ("actually",)),
        ("Go to the Alpha desk, sorry.", "goTo(alpha_desk)", ("sorry",)),
        ("Go to the Alpha desk instead.", "goTo(alpha_desk)", ("instead",)),
        ("I mean, go to the Alpha desk.", "goTo(alpha_desk)", ("i mean",)),
        ("Uh, go to the the Beta desk.", "goTo(beta_desk)", ()),
        ("Head to Beta.", "goTo(beta_desk)", ()),
    ],
)
def test_instructions(lexicon, text, action, edits):
    r = read(lexicon, text)
    assert r.problem is None
    assert str(r.resolved) == action
    assert r.utterance.edit_terms == edits


@pytest.mark.parametrize(
    "text, reply",
    [
        ("Go to the flibber desk.", "I don't know the word 'flibber'."),
        ("Dance.", "I don't know how to dance."),
        ("Go to the desk.", "Which desk do you mean: the Alpha desk or the Beta desk?"),
        ("Go to the red block.", "The red block is not a place."),
        ("Go to the red desk.", "I don't see a red desk."),
        ("Go to.", "Where should I go?"),
        ("The Beta desk go.", 'I don\'t understand "the beta desk go".'),
    ],
)
def test_problems_get_a_reply_that_names_them(lexicon, text, reply):
    assert read(lexicon, text).problem.reply == reply
