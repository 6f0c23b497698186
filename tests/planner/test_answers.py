"""Questions about the world and the task are answered from the facts and the conversation, in people's words,
and asking never changes what the robot does."""
from __future__ import annotations

import pytest

from repl.session import Session


def _ask(world: str, setup: list[str], question: str) -> str:
    s = Session(world)
    for line in setup:
        assert s.say(line)[-1] == "OK.", line
        s.run_until_idle(120)
    return " ".join(s.say(question))


@pytest.mark.parametrize("setup, question, said, not_said", [
    ([], "What are you holding?", "empty", "block"),
    (["Pick up the red block."], "what've you got in your hand?", "red block", "blue"),
    (["Pick up the red block."], "are you holding the blue block?", "No, I am holding the red block", ""),
    (["Pick up the red block."], "r u carrying anything", "red block", ""),
    (["Put the red block on the Beta desk."], "where's the red block now?", "on the Beta desk", "Alpha"),
    (["Put the red block on the Beta desk."], "can you tell me where the red block is", "on the Beta desk", ""),
    (["Put the red block on the Beta desk."], "whats on the beta desk", "blue block and the red block", ""),
    (["Put the red block on the Beta desk."], "Is the Alpha desk empty?", "Yes, nothing is on the Alpha desk", ""),
    (["Put the red block on the Beta desk."], "how many blocks are on the Beta desk?", "Two blocks", ""),
    ([], "How many blocks are there altogether?", "two blocks", ""),
    ([], "is the red block on the beta desk?", "No. The red block is on the Alpha desk", ""),
    (["Go to the Beta desk."], "are you at the alpha desk?", "No. I am at the Beta desk", ""),
    (["Go to the Beta desk."], "What did I ask you to do?", "go to the Beta desk", ""),
    ([], "what can you do?", "the Alpha desk", "OK."),
    ([], "where is the green desk?", "green", "OK."),
])
def test_office_questions_are_answered_from_the_facts(setup, question, said, not_said):
    reply = _ask("office", setup, question)
    assert said in reply
    assert not not_said or not_said not in reply


def test_a_meal_is_told_from_the_world_file_and_the_plate_from_the_facts():
    assert "peanut butter, the orange juice and the grapes" in _ask("kitchen", [], "what's in meal two?")
    assert "On the plate: the cereal, the milk and the peaches." == _ask(
        "kitchen", ["Deliver meal number one."], "what is on the plate?")


def test_what_the_robot_can_do_is_drawn_from_each_world():
    assert "move by squares" in _ask("map", [], "What are you able to do?")
    tools = _ask("tools", [], "what can I ask you to do?")
    assert "with a tool" in tools and "pick things up" in tools


def test_asking_while_a_task_runs_answers_and_the_task_goes_on():
    s = Session("office")
    assert s.say("Put the red block on the Beta desk.")[-1] == "OK."
    s.advance(1.0)
    reply = s.say("what are you doing?")
    assert reply == ["I am going to put the red block on the Beta desk."]
    where = " ".join(s.say("where's the red block?"))
    # where it is now, and that the task under way will change it (issue 24's "That is for now")
    assert where.startswith(("The red block is on the Alpha desk.", "I am holding the red block."))
    assert "put the red block on the Beta desk" in where
    s.run_until_idle(120)
    assert ("on", "red_block", "beta_desk") in s.facts()
    assert "I finished what you asked" in " ".join(s.say("why did you stop?"))


@pytest.mark.parametrize("said, held", [("the second", "blue_block"), ("the first one", "red_block"),
                                        ("no, the last one please", "blue_block"), ("number two", "blue_block")])
def test_an_order_answers_which_one_from_the_list_just_offered(said, held):
    s = Session("office")
    assert s.say("Pick up the block.") == ["Which block do you mean: the red block or the blue block?"]
    assert s.say(said) == ["OK."]
    s.run_until_idle(120)
    assert ("holding", "robot", held) in s.facts()


def test_an_order_with_no_choice_offered_and_talk_are_never_ok():
    s = Session("office")
    assert s.say("the second one") == ["I did not offer a choice: which one do you mean? Say its name."]
    assert s.say("hmm, I see") == ["Mm-hm."]
    assert s.say("okay") == ["Mm-hm."]
    assert s.idle()


@pytest.mark.parametrize("world, said", [("kitchen", "Put the milk where the plate is."),
                                         ("office", "go where the blue block is"),
                                         ("office", "What if you put the red block on the Beta desk?")])
def test_a_request_with_a_question_word_in_it_is_never_answered_as_a_question(world, said):
    s = Session(world)
    s.say(said)
    assert type(s.readings[-1].utterance).__name__ != "Question"
