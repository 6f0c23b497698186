"""The second reader (issue 24): a line the grammar cannot read whole is offered back from its verb and typed
phrases, in any order they were said, and a yes does it; the grammar stays first and exact."""
from __future__ import annotations

import pytest

from repl.session import Session


@pytest.mark.parametrize("world,line,offer", [
    ("kitchen", "the milk on the plate put", "Do you want me to put the milk on the plate?"),  # phrases first
    # ("turn to face north" and "proceed forward" are read whole now, by the everyday motion forms of issue 25)
    ("kitchen", "put on the plate the milk please", "Do you want me to put the milk on the plate?"),  # engineer
    ("kitchen", "milk plate put", "Do you want me to put the milk on the plate?"),  # non-native, telegraphic
    ("kitchen", "the cereal grab", "Do you want me to pick up the cereal?"),  # teenager
    ("office", "to the beta desk go", "Do you want me to go to the Beta desk?"),
    ("office", "red block beta desk put", "Do you want me to put the red block on the Beta desk?"),
    ("tools", "the bolt with the wrench tighten", "Do you want me to tighten the grey bolt with the wrench?"),
])
def test_an_unreadable_line_is_offered_from_its_phrases(world: str, line: str, offer: str) -> None:
    s = Session(world)
    assert s.say(line) == [offer]
    assert s.goals.pending() == [] and s.idle()  # nothing is done before the yes


@pytest.mark.parametrize("yes", ["yes", "yes please", "yeah", "sure"])
def test_a_yes_does_what_was_offered(yes: str) -> None:
    s = Session("kitchen")
    s.say("the milk on the plate put")
    assert s.say(yes) == ["OK."]
    assert s.run_until_idle(90)
    assert s.holds(("on", "milk", "plate"))


def test_a_no_asks_what_to_do_instead_and_does_nothing() -> None:
    s = Session("office")
    s.say("to the beta desk go")
    assert s.say("no") == ["What should I do instead?"]
    assert s.goals.pending() == []
    assert s.say("Go to the Alpha desk.") == ["OK."]  # the next line is read afresh


def test_words_that_fill_no_slot_are_named_in_the_offer() -> None:
    s = Session("kitchen")
    replies = s.say("the milk blorp on the plate put")
    assert replies == ["I did not understand 'blorp'. Do you want me to put the milk on the plate?"]


@pytest.mark.parametrize("world,line", [
    ("kitchen", "put the banana on the plate"),  # a thing the robot does not know: no guess at it
    ("office", "spin around twice"),  # no verb it has
    ("office", "go to the beta desk and the alpha desk put"),  # two verbs: not one instruction
])
def test_no_offer_when_the_phrases_do_not_make_one_instruction(world: str, line: str) -> None:
    replies = Session(world).say(line)
    assert not any(r.startswith("Do you want me") for r in replies), replies


def test_a_line_the_grammar_reads_is_never_asked_about() -> None:
    s = Session("kitchen")
    assert s.say("put the milk on the plate") == ["OK."]


def test_why_shows_the_offer() -> None:
    s = Session("office")
    s.say("to the beta desk go")
    assert any("second reader offers 'go to the beta desk'" in n for n in s.readings[-1].notes)
