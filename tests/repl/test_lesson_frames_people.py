"""Lessons opened, ended and named the way people say them (tests/repl/lesson_frames_people.toml, written before
the frames code was read): each is taught, the world is put back, the lesson is used, and the facts only the
learned task makes are checked. Then the frames' replies a person notices: an ending with no lesson, an aside
inside one, and a last step said with the ending."""
from __future__ import annotations

import pytest

from repl.session import Session


@pytest.mark.parametrize("line", ["That's it.", "Done!", "thats it", "That's all there is to it.", "Is all.",
                                  "ok that's basically it", "There you go.", "Finish.", "That's it, thanks!"])
def test_an_ending_with_no_lesson_going_on_is_told_so(line):
    assert Session("office").say(line) == ["I was not learning anything; say 'I will teach you how to do something.'"]


def test_praise_with_no_lesson_is_still_thanked():
    assert Session("blocks").say("Well done") == ["Thank you."]


def test_an_aside_inside_a_lesson_is_no_step_and_the_lesson_goes_on():
    s = Session("map")
    assert s.say("I'll teach you to do the milk run, love.") == ["OK."]
    for aside in ("Are you ready?", "Listen carefully.", "Pay attention now, dear."):
        reply = s.say(aside)
        assert reply == ["I'm listening: show me the next step of how to do the milk run."], aside
    assert s.talk.lesson is not None and s.talk.lesson.said == ()
    assert s.say("Go to the forest.") == ["OK."]
    assert s.say("Thank you, that's how you do it.") == ["OK."]
    s.say("Go to the lake.")
    s.run_until_idle(120)
    s.say("Do the milk run.")
    s.run_until_idle(120)
    assert ("at", "robot", "forest") in s.facts()


def test_a_last_step_said_with_the_ending_is_done_in_a_lesson_shown_while_doing():
    s = Session("office")
    for line in ("Let me show you how to do the tea round.", "Pick up the blue block."):
        assert s.say(line) == ["OK."], line
        s.run_until_idle(120)
    assert s.say("Then put it on the Alpha desk. That's it!") == ["OK."]
    s.run_until_idle(120)
    assert ("on", "blue_block", "alpha_desk") in s.facts() and s.talk.lesson is None
    assert "doTheTeaRound" in s.known.scripts


def test_a_built_in_verb_alone_is_still_refused_but_with_more_words_it_is_a_new_phrase():
    s = Session("building")
    assert s.say("Let me show you how to stop.")[0].startswith("I can't be shown how to stop")
    assert s.say("Let me show you how to stop by the kitchen on the way home.") == ["OK."]
    assert s.talk.lesson is not None and s.talk.lesson.action == "stopByTheKitchenOnTheWayHome"
