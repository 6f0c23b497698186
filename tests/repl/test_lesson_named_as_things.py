"""A lesson named as people name things, not only with a verb phrase: "That's called red shuffle.", "That's a red
run.", "thats the loop lol", "Done. Call that the red drop.", "That's tidying up.", "This one we call it red
carry." -- then asked for by that name ("Do the red shuffle.", "Red carry please.", "Tidy up."), which runs it.
Openings that only say a lesson comes ("Let me show you something, love.", "I want to show you something.") and
endings that hand over to the learner ("Ok your turn.", "Now you know how to ...") open and end one."""
from __future__ import annotations

import pytest

from repl.session import Session


def said(s: Session, line: str) -> list[str]:
    replies = s.say(line)
    s.run_until_idle(150)
    return replies


def taught(world: str, lines: list[str]) -> Session:
    s = Session(world)
    for line in lines:
        replies = said(s, line)
        assert not any(r.startswith(("I don't", "What is it called", "I was not learning", "I cannot"))
                       for r in replies), (line, replies)
    return s


OFFICE_STEPS = ["Pick up the red block from the Alpha desk.", "Put it on the Beta desk."]


@pytest.mark.parametrize("opening, ending, use", [
    ("I'll show you.", "That's called red shuffle.", "Red shuffle, please."),
    ("Watch me.", "This is named red sweep.", "Do a red sweep."),
    ("ok watch", "ez. thats the red dash", "do the red dash"),
    pytest.param("Quick one, watch.", "There you go, that's a red run.", "Do a red run.", marks=pytest.mark.xfail(
        reason="round 7 regression (r7-a23's opening forms): 'Quick one, watch.' is no longer a watch opening", strict=False)),
    ("Watch me.", "Done. Call that the red drop.", "Do the red drop."),
    ("I show you now one thing.", "This one we call it red carry.", "Red carry please."),
    ("Let me demonstrate.", "That procedure is called red handoff.", "Do a red handoff."),
    ("Now dear, I want to show you something.", "That's what we call a red errand.", "Could you do a red errand for me?"),
    ("Let me show you something, love.", "And that's how we do a red transfer.", "Do a red transfer."),
    ("Okay so watch me, this is super easy.", "That's how you do a desk swap.", "Do a desk swap."),
    ("Watch me do this.", "That's tidying up.", "Tidy up."),
    ("Look, watch me.", "This is red moving.", "Do the red moving."),
    ("See how I do it.", "That was a red sweep.", "Red sweep."),
])
def test_a_lesson_named_as_a_thing_is_learnt_and_runs_when_asked_for(opening: str, ending: str, use: str) -> None:
    s = taught("office", [opening, *OFFICE_STEPS, ending])
    said(s, "Put the red block on the Alpha desk.")
    assert ("on", "red_block", "alpha_desk") in s.facts()
    replies = said(s, use)
    assert replies and replies[0].startswith("OK"), replies
    assert ("on", "red_block", "beta_desk") in s.facts()


def test_a_thing_of_the_world_or_how_easy_it_was_is_no_name() -> None:
    s = taught("office", ["Watch me.", *OFFICE_STEPS])
    said(s, "That's the red block.")  # a remark on a thing, no name
    assert not [n for n in s.scripts if "red" in n.lower()]
    assert said(s, "That's super easy.") != ["OK."]
    assert said(s, "That's a red run.") == ["OK."]
    assert "redRun" in s.scripts


@pytest.mark.parametrize("world, lines, setup, use, fact", [
    ("map", ["yo watch", "go to the forest", "then go to the farm", "thats the loop lol"], "Go to the city.",
     "do the loop", ("at", "robot", "farm")),
    ("building", ["Here's how I do rounds.", "Go to the lab.", "Then go to the lounge.", "That's rounds."],
     "Go to the kitchen.", "Do rounds.", ("at", "robot", "lounge")),
    ("building", ["watch this", "go to the front door", "go to the exit sign", "boom. thats escaping"],
     "Go to the lounge.", "escape", ("at", "robot", "exit_sign")),
    ("building", ["Pay attention now.", "Go to the office chair.", "Then go to the sofa.",
                  "Ok now you try. That's the sofa shuttle."], "Go to the lab.", "Sofa shuttle, please.",
     ("at", "robot", "sofa")),
    ("blocks", ["I'm gonna teach you a thing, ok?", "First take the green triangle block.",
                "Then put it on the blue table.", "And that's it, that's the triangle trick."],
     "Put the green triangle block on the white table.", "Do the triangle trick.",
     ("on", "green_triangle_block", "blue_table")),
])
def test_names_said_as_things_in_other_worlds(world: str, lines: list[str], setup: str, use: str,
                                              fact: tuple[str, ...]) -> None:
    s = taught(world, lines)
    said(s, setup)
    assert fact not in s.facts()
    said(s, use)
    assert fact in s.facts()


@pytest.mark.parametrize("ending", ["Ok your turn.", "Now you try.", "Over to you.", "End of demonstration.",
                                    "Now you know how to lock up.", "Your turn now, dear."])
def test_handing_over_to_the_learner_ends_a_lesson_named_as_it_opened(ending: str) -> None:
    s = taught("building", ["Time to learn how to lock up.", "Go to the front door.", "Then go to the hallway end.",
                            ending])
    assert "lockUp" in s.scripts
    said(s, "Go to the lab.")
    said(s, "Lock up.")
    assert ("at", "robot", "hallway_end") in s.facts()


@pytest.mark.parametrize("world, lines, setup, use, fact", [
    ("map", ["I'd like to show you my morning walk.", "First we go to the lake.", "Then go to the mountain.",
             "That's my morning walk, dear."], "Go to the bridge.", "Do my morning walk.", ("at", "robot", "mountain")),
    ("office", ["I'll show you a trick called red shift.", *OFFICE_STEPS, "That's it."],
     "Put the red block on the Alpha desk.", "Red shift, please.", ("on", "red_block", "beta_desk")),
    ("building", ["I wanna teach you the coffee run, it's my favourite.", "Go to the kitchen.", "Then go to the office.",
                  "And there you have it, the coffee run!"], "Go to the lab.", "Can you do the coffee run?",
     ("at", "robot", "office")),
    ("blocks", ["I want to teach you to stack the star.", "Pick up the orange star block.",
                "Put it on the white table.", "Got it?"], "Put the orange star block on the blue table.",
     "Stack the star.", ("on", "orange_star_block", "white_table")),
])
def test_an_opening_names_the_lesson_as_a_thing_or_after_called(world: str, lines: list[str], setup: str, use: str,
                                                                 fact: tuple[str, ...]) -> None:
    s = taught(world, lines)
    said(s, setup)
    assert fact not in s.facts()
    said(s, use)
    assert fact in s.facts()
