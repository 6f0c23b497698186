"""Requests with politeness, prefaces and chat forms around them (issue 24), and questions asked as orders
("State which room you are in."), about a room, and about what is on a place said with "have you got"."""
from __future__ import annotations

import pytest

from repl.session import Session
from tests.talking import talk


@pytest.mark.parametrize("world,line,fact", [
    ("blocks", "Oh, I'd quite like the green triangle block on the blue table, if it's no trouble.",
     ("on", "green_triangle_block", "blue_table")),
    ("office", "I'd like the blue block on the Alpha desk, if you don't mind.", ("on", "blue_block", "alpha_desk")),
    ("office", "so like, could you maybe take the red block to the Beta desk when you get a chance?",
     ("on", "red_block", "beta_desk")),
    ("tools", "yo ur gonna wanna grab the wrench real quick", ("holding", "robot", "wrench")),
    ("tools", "ur gonna wanna pick up the hammer", ("holding", "robot", "hammer")),
    ("building", "Okay so here's the thing, I'd really like it if you'd head to the couch, alright?",
     ("at", "robot", "sofa")),
    ("building", "ok here's the deal, I'd love it if you'd go to the lab", ("in", "robot", "lab")),
])
def test_a_request_wrapped_in_politeness_is_done(world: str, line: str, fact: tuple) -> None:
    s, replies = talk(world, line)
    assert replies[0] == "OK."
    assert fact in s.facts()


def test_never_mind_after_a_hold_goes_on() -> None:
    s, _ = talk("office", "go to the alpha desk", "hold on", "ok nvm go on")
    assert ("at", "robot", "alpha_desk") in s.facts()


@pytest.mark.parametrize("line", ["State which room you are in.", "Tell me which room you're in.",
                                  "which room are you in?", "what room are you in"])
def test_which_room_the_robot_is_in(line: str) -> None:
    assert Session("building").say(line) == ["I am in the hallway."]


@pytest.mark.parametrize("line,room", [("where's the blue sofa anyway?", "lounge"),
                                       ("where is the filing cabinet", "lab")])
def test_where_a_place_is_is_said_by_its_room(line: str, room: str) -> None:
    reply = Session("building").say(line)[0]
    assert f"in the {room}" in reply and "(" not in reply


@pytest.mark.parametrize("line", ["Which tools have you got there on the workbench, dear?",
                                  "What have you got on the bench there?", "which tools are on the bench"])
def test_what_is_on_a_place_asked_with_have_you_got(line: str) -> None:
    reply = Session("tools").say(line)[0]
    assert "hammer" in reply and "wrench" in reply


@pytest.mark.parametrize("line", ["do meal one", "Let's do meal one today, okay?", "let's make meal two"])
def test_doing_a_meal_is_a_request_not_a_question(line: str) -> None:
    s = Session("kitchen")
    assert s.say(line) == ["OK."]
    assert s.goals.pending()
