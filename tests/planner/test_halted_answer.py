"""The answer to "What should I do instead?" is the answer: it takes the halted task's place and runs.

Queued behind the halted task instead ("OK, after I retrieve the blue block ..."), it waited for a "go on" the
person, having answered, never says: the robot stood still without a word (piped: still busy after 300 s)."""
from __future__ import annotations

import pytest

from repl.session import Session

# (world, the task under way, what halts it and asks, the answer, the fact the answer comes to)
CASES = [
    ("office", "Retrieve the blue block.", "Sorry, I mean the Beta desk.", "Go to the Alpha desk.", ("at", "robot", "alpha_desk")),
    ("office", "Retrieve the blue block.", "Wait.", "go to the alpha desk please", ("at", "robot", "alpha_desk")),
    ("office", "Retrieve the blue block.", "No!", "Pick up the red block.", ("holding", "robot", "red_block")),  # engineer, terse
    ("office", "Go to the Beta desk.", "Hold on.", "umm could you go over to the alpha desk instead", ("at", "robot", "alpha_desk")),
    ("office", "Retrieve the red block.", "Wait, wait.", "Just go to the Beta desk, dear.", ("at", "robot", "beta_desk")),  # elderly
    ("blocks", "Pick up the red square block.", "No, wait.", "go 2 the blue table", ("at", "robot", "blue_table")),  # teenager
    ("building", "Go to the front door.", "Wait.", "Go to the kitchen doorway.", ("at", "robot", "kitchen_doorway")),
]


@pytest.mark.parametrize("world,task,halt,answer,fact", CASES)
def test_the_answer_to_what_should_i_do_instead_replaces_the_halted_task(world, task, halt, answer, fact):
    s = Session(world)
    assert s.say(task)[0].startswith("OK")
    s.advance(1.0)
    asked = s.say(halt)
    assert asked and asked[-1].endswith("What should I do instead?"), asked
    said = s.say(answer)
    assert said and said[0].startswith("OK") and "after I" not in said[0], said
    assert s.run_until_idle(300), "the robot stood still after its question was answered"
    assert fact in s.facts()


def test_inside_a_lesson_shown_while_doing_a_halt_answered_never_leaves_the_queue_blocked():
    s = Session("office")
    s.say("Let me show you how to tidy up.")
    s.say("Retrieve the blue block.")
    s.advance(1.0)
    assert s.say("Wait.")[-1].endswith("What should I do instead?")
    s.say("Scratch that last step.")
    said = s.say("Go to the Alpha desk.")
    assert "after I" not in " ".join(said), said
    assert s.run_until_idle(300)
    assert ("at", "robot", "alpha_desk") in s.facts()
