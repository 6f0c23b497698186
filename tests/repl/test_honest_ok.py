"""'OK.' is a promise: said only when goals or actions changed (issue 24). Many generated lines -- commands
that look doable but are not, near-misses of the grammar's sentences, fragments, questions, talk -- go
through the real Session in every world, fresh, while a task runs, after one finished and while a question
waits; any 'OK.' without a change fails."""
from __future__ import annotations

import random

import pytest
from thorough import examples

from repl.honesty import said_honestly
from repl.near_misses import of_lexicon
from repl.session import Session
from sim2d import list_worlds

CONTEXTS = ("fresh", "running", "finished", "asked")


def _in_context(world: str, context: str, rnd: random.Random) -> Session:
    s = Session(world)
    if context == "asked":  # a "Which ... do you mean?" waits, or the line is not understood at all
        s.say(rnd.choice(["go to the desk", "pick up the block", "go to the table", "pick up it"]))
    elif context in ("running", "finished"):
        s.say(of_lexicon(s.lexicon).sentences.sample(rnd, "instruction"))
        s.advance(0.5) if context == "running" else s.run_until_idle(60)
    return s


@pytest.mark.deeper  # three lines of each kind in each context daily, six in the thorough run
@pytest.mark.parametrize("world", list_worlds())
def test_no_ok_without_a_change_for_generated_near_misses(world: str) -> None:
    rnd = random.Random(world)
    found: list[str] = []
    for context in CONTEXTS:
        s = _in_context(world, context, rnd)
        lines = of_lexicon(s.lexicon)
        for kind in lines.KINDS:
            for _ in range(examples(3, 6)):
                replies, dishonest = said_honestly(s, lines.sample(rnd, kind))
                assert replies, "every line gets a reply"
                if dishonest:
                    found.append(f"{context}/{kind}: {dishonest} -> {replies}")
                s.advance(0.2)
    assert found == []


@pytest.mark.parametrize("line", ["turn to face north", "proceed forward", "spin around twice",
                                  "can you back up a little bit", "do a little dance", "the second",
                                  "the first one", "what's on the shelf?", "whatever"])
@pytest.mark.parametrize("world", ["office", "kitchen", "map"])
def test_the_lines_people_tried_get_no_empty_ok(world: str, line: str) -> None:
    s = Session(world)
    replies, dishonest = said_honestly(s, line)
    assert dishonest is None, replies
    assert "OK." not in replies


def test_a_goal_taken_or_a_stop_done_is_an_honest_ok() -> None:
    s = Session("office")
    assert said_honestly(s, "Go to the Beta desk.") == (["OK."], None)
    s.advance(1.0)
    assert said_honestly(s, "Actually, the Alpha desk.") == (["OK."], None)
    assert said_honestly(s, "Stop.") == (["OK."], None)


def test_the_check_catches_an_ok_that_changed_nothing() -> None:
    s = Session("office")
    s.say = lambda text: ["OK."]  # type: ignore[method-assign]  # a robot that agrees to anything
    replies, dishonest = said_honestly(s, "spin around twice")
    assert replies == ["OK."] and dishonest is not None and "spin around twice" in dishonest
