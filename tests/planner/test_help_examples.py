""""help", "what can you do?" and "what can I say?" answer with sentences made from the world loaded, and each
sentence offered does what it says when said: the instruction is taken ("OK."), the correction of the first one
is applied, the question is answered, a taught script is used."""
from __future__ import annotations

import pytest

from planner.help_examples import examples
from repl.session import Session

WORLDS = ("office", "blocks", "tools", "map", "kitchen", "building")
NOT_UNDERSTOOD = ("I don't understand", "I don't know", "I can't answer", "not sure what")


def _offered(world: str):
    s = Session(world)
    return examples(s.scene(), s.entities)


@pytest.mark.parametrize("world", WORLDS)
def test_each_instruction_offered_is_taken_and_done(world: str) -> None:
    for e in _offered(world).instructions:
        s = Session(world)
        assert s.say(e.said) == ["OK."], (world, e.said)
        assert s.run_until_idle(240), (world, e.said)
        assert not any(w in line.text for line in s.log for w in NOT_UNDERSTOOD)


@pytest.mark.parametrize("world", WORLDS)
def test_the_correction_offered_corrects_the_first_instruction_and_the_question_is_answered(world: str) -> None:
    found = _offered(world)
    s = Session(world)
    assert s.say(found.instructions[0].said) == ["OK."]
    s.advance(0.5)
    assert found.correction is not None
    assert s.say(found.correction.said) == ["OK."], found.correction.said
    assert any(e.kind == "reply" for e in s.log)
    assert s.run_until_idle(240)
    answer = " ".join(s.say(found.question.said))
    assert answer and not any(w in answer for w in NOT_UNDERSTOOD) and answer != "OK.", answer


def test_the_examples_name_what_each_world_is_for() -> None:
    said = {w: " ".join(e.said for e in _offered(w).all()) for w in WORLDS}
    assert "meal number" in said["kitchen"]
    assert any(f"{verb} the grey bolt with the" in said["tools"].lower() for verb in ("turn", "hit", "tighten", "loosen"))
    assert any(f"to the {room}" in said["building"] for room in ("kitchen", "office", "lab", "lounge"))
    assert "squares" in said["map"] and "degrees" in said["building"]
    assert "Beta desk" in said["office"] and "blue table" in said["blocks"]


@pytest.mark.parametrize("ask", ["what can you do?", "What can I say?", "so what can i ask you"])
def test_asking_what_it_can_do_answers_with_the_worlds_sentences(ask: str) -> None:
    kitchen = " ".join(Session("kitchen").say(ask))
    assert '("Deliver meal number two.")' in kitchen and "correct me any time" in kitchen
    building = " ".join(Session("building").say(ask))
    assert '("Go to the kitchen.")' in building and "meal" not in building


def test_a_taught_script_is_offered_on_this_worlds_things_and_the_sentence_works() -> None:
    s = Session("office")
    for line in ("Let me show you how to tidy the Alpha desk.", "Pick up the red block.", "Put it on the Beta desk.",
                 "That's how you tidy the Alpha desk."):
        assert s.say(line) == ["OK."], line
        s.run_until_idle(120)
    taught = examples(s.scene(), s.entities).taught
    assert [e.said for e in taught] == ["Tidy the Alpha desk."]
    assert "as you taught me" in " ".join(s.say("what can you do?"))
    assert s.say("Put the red block on the Alpha desk.") == ["OK."]
    s.run_until_idle(120)
    assert s.say(taught[0].said) == ["OK."]
    s.run_until_idle(120)
    assert ("on", "red_block", "beta_desk") in s.facts()
