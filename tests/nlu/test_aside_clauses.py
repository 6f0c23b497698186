"""Whole clauses that add no step (a reason, a purpose, a memory, a remark) are left out of the line, said as
"(I skipped ...)" and listed by :why; clauses that read as a step, carry a correction or name the place are kept;
a line of a lesson that is only such talk takes no step."""
from __future__ import annotations

import pytest

from nlu import understand
from nlu.aside_clauses import cut_asides
from nlu.context import Context
from repl.commands import _why
from repl.session import Session


@pytest.fixture(scope="module")
def lexicons():
    return {w: Session(w).lexicon for w in ("office", "kitchen", "tools", "map", "building", "blocks")}


@pytest.mark.parametrize("world, text, aside, resolved", [
    ("office", "Go to the Beta desk because the printer is there.", "because the printer is there", "goTo(beta_desk)"),
    ("office", "Pick up the blue block cuz it's prettier.", "cuz it's prettier", "graspObject(blue_block)"),
    ("office", "Go to the Alpha desk, that's where Mr Patel works.", "that's where Mr Patel works", "goTo(alpha_desk)"),
    ("kitchen", "Put the soda on the plate, just like we did at the party.", "just like we did at the party",
     "placeObject(soda,plate)"),
    ("kitchen", "Put the fries on the plate so my nephew can have some.", "so my nephew can have some",
     "placeObject(fries,plate)"),
    ("tools", "Pick up the pliers, the big drawer is stuck again.", "the big drawer is stuck again",
     "graspObject(pliers)"),
    ("map", "Go to the farm, where my cousin lives.", "where my cousin lives", "goTo(farm)"),
    ("map", "Go to the lake while the sun is still up.", "while the sun is still up", "goTo(lake)"),
    ("building", "Go to the lounge, he's waiting for you there.", "he's waiting for you there", "goTo(lounge)"),
    ("blocks", "Pick up the green box, since Maria asked for it.", "since Maria asked for it",
     "graspObject(green_box)"),
])
def test_a_clause_that_adds_no_step_is_skipped_and_said(lexicons, world, text, aside, resolved):
    r = understand(text, lexicons[world])
    assert r.problem is None, r.problem
    # said as "(I skipped ...)" when it changed the reading; else the reading (and reply) of before stands
    assert str(r.resolved) == resolved and (aside in r.asides and aside in r.skipped or aside in " ".join(r.notes))


@pytest.mark.parametrize("world, text", [
    ("office", "Pick up the red block, no, the blue one."),             # a correction
    ("office", "Pick up the red block, it's the blue one actually."),   # a correction said with "it's"
    ("office", "Go to the Alpha desk, then go to the Beta desk."),      # a step
    ("office", "Pick up the red block so you can put it on the Beta desk."),  # a step said as a purpose
    ("kitchen", "Put the milk where the plate is."),                    # the clause names the place
    ("kitchen", "Put the milk on the plate, it's the soda I meant."),   # a correction
    ("building", "Sorry, where are you?"),                              # a question
    ("building", "Let me show you how to stop by the kitchen on the way home."),  # a lesson's name
    ("map", "When I say go home, I mean go to the farm."),              # the frame opens with "when"
])
def test_a_clause_that_is_a_step_a_correction_or_a_place_is_kept(lexicons, world, text):
    assert cut_asides(text, lexicons[world], Context(teaching=True)) is None


def test_the_robot_says_what_it_skipped_and_why_lists_it():
    s = Session("office")
    assert s.say("Go to the Beta desk because the patient is waiting.") == \
        ["OK.", "(I skipped 'because the patient is waiting'.)"]
    assert "because the patient is waiting" in _why(s, "")
    s.run_until_idle(120)
    assert ("at", "robot", "beta_desk") in s.facts()


def test_a_line_misread_as_a_question_is_read_as_its_step():
    s = Session("map")  # "where the post office is" once made the whole line a question
    assert s.say("Go to the city, that's where the post office is.") == \
        ["OK.", "(I skipped 'that's where the post office is'.)"]


def test_a_sentence_of_talk_in_a_lesson_is_heard_and_takes_no_step():
    s = Session("kitchen")
    assert s.say("I'll teach you to lay the picnic.") == ["OK."]
    assert s.say("Put the grapes on the plate.") == ["OK."]
    for talk in ("My sister always did it this way.", "Oh, they loved that.", "He won't eat anything else!"):
        assert s.say(talk) == ["I'm listening: show me the next step of how to lay the picnic."], talk
    assert s.talk.lesson is not None and len(s.talk.lesson.said) == 1
    assert s.say("That's how you lay the picnic.") == ["OK."]
    assert [c.name for c in s.known.scripts["layThePicnic"].steps].count("placeObject") == 1


def test_a_sentence_of_talk_outside_a_lesson_is_no_aside_heard():
    assert not Session("kitchen").say("Oh, they loved that.")[0].startswith("I'm listening")


@pytest.mark.parametrize("world, opening, phrase", [
    ("tools", "Here's how you check the bolt. My granddad showed me this.", "check the bolt"),
    ("building", "Let me show you how to air the lounge, because it gets stuffy in there.", "air the lounge"),
    ("map", "I'll teach you to visit the farm, the way my dad did it.", "visit the farm"),
    ("kitchen", "I'll teach you to serve the twins. They're four today!", "serve the twins"),
])
def test_an_opening_with_a_remark_after_it_names_the_lesson_without_it(world, opening, phrase):
    s = Session(world)
    assert s.say(opening)[0] == "OK."
    assert s.talk.lesson is not None and s.talk.lesson.phrase == phrase
