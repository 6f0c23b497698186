"""A value of the wrong kind for what is under way (issue 25): "Go forward three feet." ... "No, 45 degrees." halts
the drive and asks how far, never "OK."; the robot then waits on its question, which is waiting, not being busy
(as for piped input), and the answer goes on; in several wordings, for a drive and for a turn."""
from __future__ import annotations

import pytest

from repl import paraphrases
from repl.session import Session


@pytest.mark.parametrize("first,wrong,asked", [
    ("Go forward three feet.", "No, 45 degrees.", "how far should I go?"),
    ("move forward 2 metres", "nah, ninety degrees", "how far should I go?"),
    ("Turn left.", "No, three feet.", "how many degrees should I turn?"),
    ("Please turn right.", "sorry, two metres", "how many degrees should I turn?"),
])
def test_a_value_of_the_wrong_kind_mid_task_is_asked_about_and_waited_on(first: str, wrong: str, asked: str) -> None:
    s = Session("building")
    assert s.say(first) == ["OK."]
    s.advance(0.3)
    reply = s.say(wrong)
    assert len(reply) == 1 and reply[0].endswith(asked) and "OK" not in reply[0]
    s.run_until_idle(30)
    assert s.waiting_on() is not None


def test_the_answer_to_the_question_goes_on() -> None:
    s = Session("building")
    s.say("Go forward three feet.")
    s.say("No, 45 degrees.")
    assert s.say("two metres") == ["OK."]
    s.run_until_idle(100)
    assert s.idle() and abs(s.pose()[0] - (-6.0)) < 0.1


def test_a_paraphrase_whose_robot_waits_on_its_question_is_not_still_busy() -> None:
    items, _ = paraphrases.load('[[item]]\nworld = "building"\ncategory = "wrong kind"\n'
                                'say = ["Go forward three metres.", "No, ninety degrees."]\n'
                                'facts = ["not (facing robot north)"]\nnever_says = ["OK"]\n')
    row = paraphrases.check(items[0])
    assert row["agrees"], row["problems"]
