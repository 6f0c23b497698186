"""How a chatty person leads up to a request (issue 25): a thing presented first and then acted on by a pronoun
("There's a wooden box in the lab, I think, could you go over to it?", "See the blue sofa? Drive over to it."),
in the building and the blocks world; a part telling how things stand before a request ("I left my glasses
somewhere, could you pop into the office?"), skipped and said so; and "have a look" / "take a look around" reporting what
is in view."""
from __future__ import annotations

import pytest

from nlu.presented import presented_then_said
from repl.session import Session


def run(world: str, line: str) -> tuple[Session, list[str]]:
    s = Session(world)
    reply = s.say(line)
    s.run_until_idle(200)
    return s, reply


@pytest.mark.parametrize("said,place", [
    ("There's a wooden box in the lab, I think, could you go over to it?", "crate"),  # chatty
    ("you see the orange cone? go to it", "cone"),  # teenager
    ("There's a calendar in the office, go stand next to it.", "calendar"),  # nurse
    ("See that blue sofa in the lounge? Drive over to it.", "sofa"),  # commander
    ("so there's a doorway on your right before the cone, go to that one", "lab_doorway"),
    ("Look, there's a potted plant in the kitchen. Head over to it, dear.", "plant"),  # elderly
    ("There is a fire extinguisher in the kitchen. Please go there.", "fire_extinguisher"),  # non-native
])
def test_a_place_presented_then_gone_to_by_a_pronoun(said: str, place: str) -> None:
    s, reply = run("building", said)
    assert reply[0] == "OK.", reply
    assert ("at", "robot", place) in s.facts()


def test_a_thing_presented_then_picked_up_in_the_blocks_world() -> None:
    s, reply = run("blocks", "There's a red box, could you pick it up?")
    assert reply == ["OK."] and ("holding", "robot", "red_box") in s.facts()
    assert presented_then_said("see the blue box? grab it") == "grab the blue box"
    assert presented_then_said("There's a red block, pick it up.") == "pick up the red block."


@pytest.mark.parametrize("said", [
    "There's a red block on the table.",  # presenting alone asks nothing
    "there is nothing there, go back",  # no thing presented
    "see you later",
])
def test_no_thing_presented_is_no_such_line(said: str) -> None:
    assert presented_then_said(said) is None


@pytest.mark.parametrize("said,room,told", [
    ("I left my glasses somewhere, could you pop into the office?", "office", "I left my glasses somewhere"),
    ("My phone is in there somewhere, please go into the lounge", "lounge", "My phone is in there somewhere"),
    ("I'm so tired today, could you go to the lab for me?", "lab", None),
    ("I left my glasses somewhere, could you pop into the office and have a look?", "office",
     "I left my glasses somewhere"),
])
def test_what_is_told_before_a_request_is_skipped(said: str, room: str, told: str | None) -> None:
    s, reply = run("building", said)
    assert reply[0] == "OK." and ("in", "robot", room) in s.facts()
    if told is not None:
        assert reply[1] == f"(I skipped '{told}'.)"


def test_what_is_told_that_names_a_thing_is_no_aside() -> None:
    _, reply = run("building", "I want the kitchen, could you go there")
    assert reply[0] != "OK."


@pytest.mark.parametrize("said", ["go to the lab and have a look around", "Go to the lab, have a quick look.",
                                  "pls go to the lab n take a look around"])
def test_having_a_look_reports_what_is_in_view(said: str) -> None:
    s, reply = run("building", said)
    assert reply[0] == "OK."
    assert any(e.kind == "reply" and e.text == "I took a picture. I see the filing cabinet." for e in s.log)
