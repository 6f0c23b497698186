"""Lessons in the "watch" frame, as people put it: an opening with the steps to come ("Watch me closely.", "Now
watch carefully, dear."), and an ending that names them in any of the ways people say it ("and that, my dear, is
how you ...", "so that was how we'd ...", "that's how I'd ..."), or a name said before the first step."""
from __future__ import annotations

import pytest

from repl.session import Session


def taught(world: str, lines: list[str]) -> Session:
    s = Session(world)
    for line in lines:
        replies = s.say(line)
        assert not any(r.startswith(("I don't", "What is it called", "I was not learning")) for r in replies), (line, replies)
        s.run_until_idle(120)
    return s


@pytest.mark.parametrize("lines", [
    ["Watch closely.", "This is how we tidy away.", "Pick up the red block.", "Put it on the Beta desk.", "That is it."],
    ["Watch me.", "Pick up the red block.", "Put it on the Beta desk.", "And that is how I would tidy away."],
    ["Watch this: pick up the red block and put it on the Beta desk. So that is how we tidy away."],
    ["Watch: pick up the red block, then put it on the Beta desk. That was how you tidy away."],
    ["Just watch what I do.", "Pick up the red block.", "Put it on the Beta desk.", "That's how I'd tidy away."],
    ["ok watch this one", "grab the red block", "put it on the beta desk", "thats exactly how u tidy away"],
    ["Let me show you.", "Pick up the red block.", "Put it on the Beta desk.", "That, my friend, is how you tidy away."],
])
def test_a_watch_lesson_is_learnt_under_the_name_its_ending_gives(lines: list[str]) -> None:
    s = taught("office", lines)
    assert "tidyAway" in s.scripts
    s.say("Put the red block on the Alpha desk.")
    s.run_until_idle(120)
    assert s.say("Tidy away.")[0].startswith("OK")
    s.run_until_idle(200)
    assert ("on", "red_block", "beta_desk") in s.facts()


def test_a_watch_lesson_in_the_kitchen_and_the_workshop() -> None:
    s = taught("kitchen", ["Now watch carefully, dear.", "Go to the cereal bin.", "Pick up the cereal.",
                           "Put it on the plate.", "And that, my dear, is how you make breakfast."])
    assert "makeBreakfast" in s.scripts
    t = taught("tools", ["Observe closely. Grab the hammer. Hit the bolt with it. That is precisely how one bangs it in."])
    assert [n for n in t.scripts if n.startswith("bang")]


def test_with_no_lesson_going_on_a_named_frame_still_opens_one() -> None:
    # "this is how we" opens a lesson when none is going on; the ending frames read only inside one
    s = taught("map", ["Listen, this is how we do the night shift.", "Go to the city.", "Go to the mountain.",
                       "Thanks, that's all."])
    assert any(n.lower().startswith("nightshift") or "night" in n.lower() for n in s.scripts)


@pytest.mark.parametrize("opening, ending, name", [
    ("Watch how we tidy away a block.", "That is how we tidy away a block.", "tidyAway"),
    ("Watch how I'd store a block.", "That's how you store a block.", "store"),
    ("See how I would stow a block.", "And that's how to stow a block.", "stow"),
])
def test_watch_how_names_the_lesson_as_it_opens(opening: str, ending: str, name: str) -> None:
    s = taught("office", [opening, "Pick up the red block.", "Put it on the Beta desk.", ending])
    assert name in s.scripts and s.scripts[name].params == ("?x",)


@pytest.mark.parametrize("opening", ["Let me show you how we would store a block.", "I'll show you how I usually store a block.",
                                     "Okay, watch carefully, this is how we store a block.",
                                     "Watch and learn how I store a block."])
def test_who_does_it_after_how_is_no_part_of_the_name(opening: str) -> None:
    s = taught("office", [opening, "Pick up the red block.", "Put it on the Beta desk.", "That is how we store a block."])
    assert "store" in s.scripts


@pytest.mark.parametrize("opening", ["Watch me, this is how I'd store a block.", "Watch, here's how I'd store a block.",
                                     "Watch me do this, it's how I'd store a block."])
def test_a_pointer_before_how_is_no_part_of_the_name(opening: str) -> None:
    s = taught("office", [opening, "Pick up the red block.", "Put it on the Beta desk.", "That's how you store a block."])
    assert "store" in s.scripts


@pytest.mark.parametrize("lines", [
    ["Yo watch this.", "Grab the red block off the Alpha desk and put it on the Beta desk.",
     "That is called shifting the red block."],
    ["Let me show you.", "You take red block from Alpha desk.", "You put it on Beta desk.", "This is called shift red."],
    ["Let me demonstrate.", "Pick up the red block from the Alpha desk.", "Put it on the Beta desk.",
     "That's what I call shifting the red block."],
])
def test_a_name_said_outright_ends_a_watch_lesson(lines: list[str]) -> None:
    # written blind by a helper who never read the parser: "that's called X", "what I call X"
    s = taught("office", lines)
    assert "shift" in s.scripts
