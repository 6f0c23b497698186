"""Contractions and a request's lead-in fill no slot (issue 24): skipped, and listed by `:why`."""
from __future__ import annotations

import pytest

from repl.session import Session


@pytest.mark.parametrize("world,line,task", [
    ("kitchen", "I'll need you to put the cereal on the plate, okay?", "put the cereal on the plate"),
    ("kitchen", "I'd want that you go to the milk bin, please.", "go to the milk bin"),  # non-native
    ("kitchen", "Alright so basically what I'd love is for you to serve meal two", "deliver meal number two"),
    ("building", "I'd really like it if you'd head to the couch, alright?", "go to the blue sofa"),  # chatty
])
def test_a_request_lead_in_fills_no_slot(world: str, line: str, task: str) -> None:
    s = Session(world)
    assert s.say(line)[0] == "OK."
    assert [t.description for t in s.goals.pending()] == [task]
    assert s.readings[-1].skipped or s.readings[-1].asides  # listed by :why


@pytest.mark.parametrize("line,task", [("You'll go to the Beta desk", "go to the Beta desk"),
                                       ("and you'll go to the Alpha desk", "go to the Alpha desk")])
def test_a_pronoun_contraction_reads_as_its_two_words(line: str, task: str) -> None:
    s = Session("office")
    assert s.say(line) == ["OK."]
    assert [t.description for t in s.goals.pending()] == [task]


def test_a_contraction_the_robot_has_a_table_for_is_left_alone() -> None:
    s = Session("office")
    assert s.say("That's all.") != ["OK."]  # no lesson: not taken as an instruction
    # nothing was under way: no "OK" for a change there is none of (issue 24)
    assert s.say("Don't go to the Beta desk.") == ["I wasn't going to go to the Beta desk, so nothing changes."]
