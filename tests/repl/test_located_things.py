"""A thing named by where it lies (issue 24): "the block on the Alpha desk", "the one that's on the Beta desk", in
an instruction, as the answer to "Which one do you mean?", and in a correction; resolved against the facts."""
from __future__ import annotations

import pytest

from repl.session import Session


def _done(world: str, *lines: str) -> tuple[Session, list[list[str]]]:
    s = Session(world)
    replies = []
    for line in lines:
        replies.append(s.say(line))
        s.advance(1.0)
    s.run_until_idle(120)
    return s, replies


@pytest.mark.parametrize(("line", "held"), [
    ("Pick up the block on the Alpha desk.", "red_block"),
    ("Grab the one on the Beta desk.", "blue_block"),
    ("Would you fetch the block that is sitting on the Beta desk, dear?", "blue_block"),
    ("grab the block thats on alpha", "red_block"),
    ("pls get me the block which is on the beta desk", "blue_block"),
])
def test_a_thing_named_by_where_it_lies_is_the_one_there(line: str, held: str) -> None:
    s, replies = _done("office", line)
    assert replies[0][0] == "OK."
    assert ("holding", "robot", held) in s.facts()


@pytest.mark.parametrize("answer", ["The one on the Alpha desk.", "the one thats on alpha", "Um, the block on the Alpha desk please"])
def test_the_answer_to_which_one_may_say_where_it_lies(answer: str) -> None:
    s, replies = _done("office", "Pick up the block.", answer)
    assert replies[0][0].startswith("Which block do you mean")
    assert replies[1][0] == "OK." and ("holding", "robot", "red_block") in s.facts()


def test_a_place_where_several_lie_narrows_the_question_to_those() -> None:
    s = Session("blocks")
    assert s.say("pick up the box on the blue table") == ["Which box do you mean: the green box or the blue box?"]
    s2 = Session("blocks")
    s2.say("grab the thing")
    asked = s2.say("the one on the white table")
    assert asked == ["Which one on the white table do you mean: the red square block, the blue round block, the green "
                     "triangle block, the yellow arch block or the red box?"]
    assert s2.say("the arch") == ["OK."]
    s2.run_until_idle(60)
    assert ("holding", "robot", "yellow_arch_block") in s2.facts()


@pytest.mark.parametrize(("world", "line", "fact"), [
    ("office", "Put the block on the Alpha desk on the Beta desk.", ("on", "red_block", "beta_desk")),
    ("blocks", "Move the box that's on the white table to the blue table.", ("on", "red_box", "blue_table")),
    ("office", "Pick up the block on the Beta desk and put it on the Alpha desk.", ("on", "blue_block", "alpha_desk")),
    ("tools", "Pick up the hammer on the workbench.", ("holding", "robot", "hammer")),
])
def test_a_located_thing_is_moved_where_the_line_says(world: str, line: str, fact: tuple[str, ...]) -> None:
    s, replies = _done(world, line)
    assert replies[0][0] == "OK." and fact in s.facts()


@pytest.mark.parametrize(("line", "fact"), [("Put the blue block on the Beta desk.", ("on", "blue_block", "beta_desk")),
                                            ("Put the red block on the Beta desk.", ("on", "red_block", "beta_desk"))])
def test_on_a_place_after_a_putting_verb_is_still_where_it_goes(line: str, fact: tuple[str, ...]) -> None:
    s, replies = _done("office", line)
    assert replies[0][0] == "OK." and fact in s.facts()


def test_a_correction_by_where_it_lies_takes_the_thing_there() -> None:
    s, replies = _done("blocks", "Pick up a box from the white table.", "No, the one on the blue table.")
    assert replies[1][0] == "OK."
    assert any(f[:2] == ("holding", "robot") and f[2] in ("green_box", "blue_box") for f in s.facts())


@pytest.mark.parametrize("line", ["which way are you facing", "Which direction are you pointing right now?",
                                  "what way r u facing", "what's your heading?", "Which way are you facing, dear?"])
def test_which_way_it_faces_is_answered_from_the_facts(line: str) -> None:
    s = Session("building")
    assert s.say(line) == ["I am facing east."]
    s.say("Turn left.")
    s.run_until_idle(30)
    assert s.say(line) == ["I am facing north."]
    assert Session("office").say(line) == ["I am facing north."]  # from the pose, where no fact says it
