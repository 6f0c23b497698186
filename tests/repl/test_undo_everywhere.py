""""Undo that" in every world (issue 26, paper §3.6): the last finished goal is undone as a correction to do
nothing -- what it changed is put back -- in the blocks and the tools world as in the kitchen, in several
wordings; a task that changed only where the robot is has nothing to undo, and says so; nothing done yet is said."""
from __future__ import annotations

import pytest

from repl.session import Session
from talking import replies_each


def run(world: str, lines: list[str]) -> tuple[Session, list[list[str]]]:
    return replies_each(world, lines)


@pytest.mark.parametrize("undo", ["undo that", "Please undo what you just did.", "can you undo the last thing?",
                                  "ugh, undo it", "Take that back, please.", "undo"])
def test_undo_puts_back_what_the_last_task_picked_up(undo: str) -> None:
    s, replies = run("blocks", ["pick up the red box", undo])
    assert replies[1] == ["OK.", "I'll put the red box back."]
    assert ("on", "red_box", "white_table") in s.facts() and ("handempty", "robot") in s.facts()


def test_undo_in_the_tools_world_and_of_a_put() -> None:
    s, replies = run("tools", ["pick up the hammer", "undo that"])
    assert replies[1] == ["OK.", "I'll put the hammer back."] and ("on", "hammer", "bench") in s.facts()
    s, _ = run("blocks", ["put the red box on the blue table", "undo that"])
    assert ("on", "red_box", "white_table") in s.facts()


def test_undo_of_going_somewhere_says_there_is_nothing_to_undo() -> None:
    s, replies = run("building", ["go to the kitchen", "undo that"])
    assert replies[1][-1] == "There was nothing to undo: that changed only where I am. Tell me where to go."
    assert ("in", "robot", "kitchen") in s.facts()


def test_undo_before_anything_is_done() -> None:
    _, replies = run("blocks", ["undo that"])
    assert replies[0] == ["There is nothing to undo: I have not done anything yet."]
