"""`:why` shows what was said, how it was parsed and what it was resolved to, and what a correction corrected."""
from __future__ import annotations

from repl.commands import dispatch
from repl.session import Session


def test_why_shows_the_correction_applied():
    s = Session("office")
    s.say("Retrieve the block from the Alpha desk.")
    s.say("Actually, use the Beta desk.")
    shown = str(dispatch(s, ":why"))
    assert "said:      'Actually, use the Beta desk.'" in shown
    assert "editing:   actually" in shown
    assert "corrects:  retrieveFrom(red_block,alpha_desk)" in shown
    assert "resolved:  retrieveFrom(blue_block,beta_desk)" in shown


def test_why_shows_a_repair():
    s = Session("blocks")
    s.say("Pass me the green, ah, no, ah, red box.")
    shown = str(dispatch(s, ":why"))
    assert "false start removed: 'green no'" in shown and "graspObject(red_box)" in shown


def test_why_lists_what_was_skipped_guessed_and_assumed():
    s = Session("office")
    s.say("Robot, could you go to the Beta dsek quickly, please?")
    shown = str(dispatch(s, ":why"))
    assert "skipped:   'robot', 'could you', 'quickly', 'please'" in shown
    assert "guessed:   'dsek' as 'desk'" in shown
    assert "resolved:  goTo(beta_desk)" in shown
    s.say("Go to the Alpha desk and pick up the red block.")
    assert "steps:     goTo(alpha_desk) → graspObject(red_block)" in str(dispatch(s, ":why"))
