"""A correction taken ("OK.") while the robot stands halted never leaves it standing without a word: when the
correction changes a task that waits, the halted one goes on.

Found by `doinstead soak`: "Retrieve the blue block." -> "Go to the Alpha desk." ("OK, after I ...") -> "Wait."
-> "Actually, the Beta desk." got "OK." and then nothing moved, with no question asked, for ever."""
from __future__ import annotations

import pytest

from repl.session import Session

CASES = [  # (world, the task under way, one queued after it, the halt, the correction, facts that must come about)
    ("office", "Retrieve the blue block.", "Go to the Alpha desk.", "Wait.", "Actually, the Beta desk.",
     [("holding", "robot", "blue_block"), ("at", "robot", "beta_desk")]),
    ("tools", "Turn the bolt with the socket.", "Then tighten it with the wrench.", "Wait.", "Actually, the pliers.",
     [("tightened", "bolt", "pliers")]),
    ("office", "Go to the Beta desk.", "then pick up the blue block", "hold on", "no sorry, the red block",
     [("holding", "robot", "red_block")]),
]


@pytest.mark.parametrize("world,task,queued,halt,correction,facts", CASES)
def test_a_correction_of_a_waiting_task_lets_the_halted_one_go_on(world, task, queued, halt, correction, facts):
    s = Session(world)
    s.say(task)
    s.advance(0.5)
    assert "after I" in s.say(queued)[0]
    s.advance(1.0)
    assert s.say(halt)[-1].endswith("What should I do instead?")
    s.advance(1.0)
    assert s.say(correction)[0].startswith("OK")
    assert s.run_until_idle(300), (s.goals.paused, s.talk.halted)
    assert set(facts) <= s.facts(), sorted(s.facts())
