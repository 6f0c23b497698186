"""A robot waiting on its own question is waiting for the person, not busy: piped input that ends there says what
it waits for and exits 0; and talk said meanwhile ("Thanks.") gets its reply and the open question again.

Before: "What should I do instead?" -> "Go to the desk." -> "Which desk do you mean ...?" -> end of input gave
"(still busy after 300s of simulated time)" and exit 1; "Thanks." after a halt got only "You're welcome."."""
from __future__ import annotations

import io
from contextlib import redirect_stdout

import pytest

from repl.lines import run_plain
from repl.session import Session

# (world, lines that end with the robot waiting on a question, the question it waits on)
ENDS_ASKED = [
    ("office", ["Retrieve the blue block.", ":wait 1s", "Sorry, I mean the Beta desk.", "Go to the desk."], "Which desk"),
    ("office", ["Go to the Beta desk.", ":wait 1s", "Wait."], "What should I do instead?"),
    ("office", ["Retrieve the red block.", ":wait 1s", "hold on a sec", "go to the desk pls"], "Which desk"),  # teenager
    ("blocks", ["Pick up the red square block.", ":wait 1s", "No, wait."], "What should I do instead?"),
    ("building", ["Go to the front door.", ":wait 1s", "Wait, please, dear."], "What should I do instead?"),  # elderly
]


@pytest.mark.parametrize("world,lines,question", ENDS_ASKED)
def test_input_that_ends_while_the_robot_waits_on_its_question_exits_0_saying_so(world, lines, question):
    out = io.StringIO()
    with redirect_stdout(out):
        code = run_plain(Session(world), lines, limit=300.0)
    text = out.getvalue()
    assert "still busy" not in text, text
    assert code == 0, text
    last = text.strip().splitlines()[-1]
    assert "waiting" in last and question in last, last


def test_a_robot_that_is_truly_busy_still_exits_1():
    out = io.StringIO()
    with redirect_stdout(out):
        code = run_plain(Session("office"), ["Go to the Beta desk."], limit=0.5)
    assert code == 1 and "still busy" in out.getvalue()


THANKS = ["Thanks.", "thank you so much", "many thanks!", "Thank you very much, dear.", "thx"]


@pytest.mark.parametrize("thanks", THANKS)
def test_thanks_while_halted_repeats_the_open_question(thanks):
    s = Session("office")
    s.say("Go to the Beta desk.")
    s.advance(1.0)
    assert s.say("Wait.")[-1].endswith("What should I do instead?")
    said = " ".join(s.say(thanks))
    assert said.endswith("What should I do instead?"), said
    assert s.talk.halted and not s.idle()
    assert s.say("Go to the Alpha desk.")[0].startswith("OK")
    assert s.run_until_idle(300) and ("at", "robot", "alpha_desk") in s.facts()


def test_thanks_while_a_which_question_waits_repeats_it():
    s = Session("office")
    s.say("Retrieve the blue block.")
    s.advance(1.0)
    s.say("Sorry, I mean the Beta desk.")
    assert "Which desk" in " ".join(s.say("Go to the desk."))
    said = " ".join(s.say("Thanks."))
    assert "Which desk do you mean" in said, said


def test_thanks_when_nothing_is_asked_is_only_welcome():
    s = Session("office")
    s.say("Go to the Beta desk.")
    assert s.run_until_idle(300)
    assert s.say("Thanks.") == ["You're welcome."]
