"""Lines with words the robot does not need, telegraphic lines and everyday verbs (tests/repl/lenient_lines.py): each
command leaves the facts a listener expects, each lesson learns the steps heard; a word that would change which
thing is meant is still asked about; what was skipped is said and listed by `:why`."""
from __future__ import annotations

import pytest

from repl.commands import COMMANDS as META
from repl.session import Session
from tests.repl.lenient_lines import ASKED, COMMANDS, LESSONS
from tests.repl.step_lines import Command, Lesson
from tests.repl.test_step_lines import command_outcome, lesson_outcome


@pytest.mark.parametrize("case", COMMANDS, ids=lambda c: f"{c.world}-{c.persona}-{c.line}")
def test_a_command_with_words_it_does_not_need_does_what_was_meant(case: Command):
    ok, seen = command_outcome(case)
    assert ok, seen


@pytest.mark.parametrize("case", LESSONS, ids=lambda c: f"{c.world}-{c.persona}-{' / '.join(c.lines)}")
def test_a_lesson_of_such_lines_learns_the_steps_heard(case: Lesson):
    ok, seen = lesson_outcome(case)
    assert ok, seen


@pytest.mark.parametrize("world, line, reply", ASKED)
def test_a_word_that_would_change_which_thing_is_meant_is_asked_about(world, line, reply):
    s = Session(world)
    assert s.say(line) == [reply]
    assert s.running() is None


def test_what_was_skipped_is_said_and_why_lists_it():
    s = Session("building")
    assert s.say("Go to the potted plant in the far corner.") == ["OK.", "(I skipped 'in the far corner'.)"]
    why = META["why"].run(s, "")
    assert "'in the far corner'" in why and "goTo(plant)" in why


def test_a_place_the_verb_needs_is_never_skipped():
    s = Session("kitchen")  # without "on the sprocket" it would be putting the milk down where it is held
    assert s.say("Pick up the milk and put it on the sprocket.") == \
        ["I don't know a 'sprocket' here. Where should I put it?"]
