"""What a thing of a step is to the person, said in words the world has not ("White table is the home.", "thats
its bed", "that's his dinner"): a remark, no step and no question about a 'home'. Said as a sentence of its own,
after a comma or run on; several personas and worlds. Issue 23 item 2 (steps in people's words)."""
from __future__ import annotations

from talking import talk as _talk


def test_a_sentence_naming_the_place_s_role_is_no_step():
    session, replies = _talk("blocks", "I will teach you how to tuck in the red box.", "Pick up the red box.",
                             "Put it on the blue table. Blue table is the bed.", "That's it.",
                             "Tuck in the green triangle block.")
    assert not any("don't know" in r for r in replies)
    assert ("on", "green_triangle_block", "blue_table") in session.facts()


def test_a_child_runs_it_on_without_a_comma():
    session, replies = _talk("office", "i will teach you how to nap the red block", "pick up the red block",
                             "and put it on the beta desk thats its bed", "ok done!!!", "nap the blue block")
    assert not any("don't know" in r for r in replies)
    assert replies[-1] == "OK."


def test_after_a_comma_in_the_kitchen():
    session, replies = _talk("kitchen", "Let me show you how to feed the plate.", "Pick up the chicken.",
                             "Put it on the plate, that's his dinner.", "That's it.")
    assert not any("don't know" in r for r in replies)
    assert ("on", "chicken", "plate") in session.facts()


def test_a_role_that_names_a_thing_of_the_world_is_no_remark():
    _, replies = _talk("office", "Put the red block on the Beta desk, that's the blue block.")
    assert replies[-1] != "OK."


def test_this_is_a_name_still_names_the_lesson():
    session, replies = _talk("map", "watch!! this is a bunny hop", "go 2 squares up", "thats a bunny hop!!",
                             "Do a bunny hop.")
    assert not any("skipped" in r for r in replies)
    assert replies[-1] == "OK."
