"""Where a lesson begins, goes on and ends, and how a person then asks for it: a lesson said in one line stays open
for the steps, corrections and ending that follow it; any other line closes it first; an ending said once a lesson
has ended is told so; "I mean this:" waits for its steps; a taught verb is asked for in people's frames. The
wordings here are not the development sets' (several personas, four worlds)."""
from __future__ import annotations

import pytest

from nlu.continuation import continues
from repl.session import Session


def _say(s: Session, *lines: str) -> list[list[str]]:
    out = []
    for line in lines:
        out.append(s.say(line))
        s.run_until_idle(300)
    return out


def _steps(s: Session, name: str) -> list[str]:
    return [f"{c.name}({','.join(c.args)})" for c in s.known.scripts[name].steps]


@pytest.mark.parametrize("opening, more, ending", [
    ("To do the loop, first go to the lake.", ["After that, go to the city.", "and finally go to the farm"], "That's all!"),
    ("Doing the loop means you go to the lake first", ["next you go to the city", "Then go over to the farm."], "thats it"),
    ("When I say do the loop, I mean go to the lake.", ["And then go to the city.", "Lastly, go to the farm."],
     "Done, thanks."),
    ("looping means go to the lake", ["also go to the city", "ok and then go to the farm"], "ok that's basically it"),
])
def test_a_lesson_in_one_line_takes_the_steps_that_follow_it(opening, more, ending):
    s = Session("map")
    replies = _say(s, opening, *more, ending)
    assert all(r == ["OK."] for r in replies), replies
    name = next(n for n in s.known.scripts if "loop" in n.lower())
    assert _steps(s, name) == ["goTo(lake)", "goTo(city)", "goTo(farm)"]
    assert s.talk.lesson is None


def test_a_correction_of_a_step_that_follows_goes_to_the_lesson():
    s = Session("map")
    replies = _say(s, "To go sightseeing, first go to the mountain.", "Then go to the bridge.", "Scratch that.",
                   "Then go to the forest.", "That'll do.")
    assert replies[2] == ["OK, I took back the step 'go to the bridge'."]
    # "go sightseeing" is learnt by its verb, "sightsee" (nlu/step_forms.py reads an -ing form back to its verb)
    assert _steps(s, "sightsee") == ["goTo(mountain)", "goTo(forest)"]


def test_an_ordinary_line_closes_the_lesson_first_and_is_then_done():
    s = Session("map")
    assert _say(s, "Visiting means go to the farm.", "Go to the lake.") == [["OK."], ["OK."]]
    assert s.talk.lesson is None and ("at", "robot", "lake") in s.facts()
    assert _steps(s, "visit") == ["goTo(farm)"]  # the lake was never a step of it


def test_steps_added_then_an_ordinary_line_say_what_was_kept():
    s = Session("office")
    replies = _say(s, "To clear the desk, first pick up the red block.", "Then put it on the Beta desk.",
                   "What have I taught you?")
    assert replies[2][0] == "I take it that was how to clear the desk."
    assert _steps(s, "clear")[-1].startswith("placeObject(red_block")


def test_the_taught_verb_used_closes_the_lesson_and_runs_it():
    s = Session("map")
    _say(s, "hopping means go to the bridge", "then go to the mountain", "Go to the lake.")
    assert _say(s, "Hop.") == [["OK."]]
    assert ("at", "robot", "mountain") in s.facts()


@pytest.mark.parametrize("ending", ["That's all, thank you!", "Done.", "that's it", "There you go."])
def test_an_ending_once_the_lesson_has_ended_is_answered_kindly(ending):
    s = Session("kitchen")
    _say(s, "I'll teach you to serve dessert.", "Put the peaches on the plate.", "That's how you serve dessert.")
    reply = s.say(ending)
    assert reply == ["I know how to serve dessert now."]
    assert "not learning" not in " ".join(reply)


def test_an_ending_said_once_a_lesson_in_one_line_was_learnt_is_answered_kindly():
    s = Session("map")
    assert _say(s, "Roaming means go to the forest.", "Thank you, that's all.") == \
        [["OK."], ["I know how to roam now."]]
    assert s.say("Done.") == ["I know how to roam now."]


@pytest.mark.parametrize("opening", ["When I say fetch dessert, I mean this:", "To fetch dessert, do this:",
                                     "Fetching dessert means the following:"])
def test_an_opening_pointing_at_steps_to_come_waits_for_them(opening):
    s = Session("kitchen")
    replies = _say(s, opening, "Put the grapes on the plate.", "Put the soda on the plate.", "Finished.")
    assert all(r == ["OK."] for r in replies), replies
    name = next(n for n in s.known.scripts if n.startswith("fetch"))
    assert len([c for c in _steps(s, name) if c.startswith("placeObject")]) == 2


@pytest.mark.parametrize("use", ["Your turn: make a lake trip.", "Now you try: make a lake trip", "Time to make a lake trip",
                                 "Why don't you make a lake trip?", "ok go make a lake trip", "lake trip pls",
                                 "Could I get a lake trip, please?", "do a lake trip again",
                                 "now make a lake trip for me, would you?"])
def test_a_taught_verb_is_asked_for_in_peoples_frames(use):
    s = Session("map")
    _say(s, "I'll teach you to make a lake trip.", "Go to the lake.", "Go to the bridge.", "That's it.",
         "Go to the farm.")
    assert _say(s, use) == [["OK."]], use
    assert ("at", "robot", "bridge") in s.facts()


@pytest.mark.parametrize("use", ["Would you mind stacking the red block, please?", "Your turn: stack the blue block.",
                                 "Time to stack the blue block."])
def test_a_taught_verb_with_things_is_asked_for_in_frames_with_its_things(use):
    s = Session("office")
    _say(s, "Let me teach you how to stack the red block.", "Put the red block on the Beta desk.", "Done.",
         "Put the red block on the Alpha desk.", "Put the blue block on the Alpha desk.")
    assert _say(s, use) == [["OK."]], use
    thing = "red_block" if "red" in use else "blue_block"
    assert ("on", thing, "beta_desk") in s.facts()


@pytest.mark.parametrize("line, goes_on", [
    ("Then go to the door.", True), ("and the milk", True), ("After that, turn left.", True), ("Next: the lab.", True),
    ("Finally go home.", True), ("No, the blue one.", True), ("Oh, and put it down.", True), ("ok then the forest", True),
    ("Go to the door.", False), ("What have I taught you?", False), ("Pick up the cup.", False), ("Now go.", False),
])
def test_a_line_goes_on_with_a_lesson_when_a_word_orders_a_step_or_corrects_one(line, goes_on):
    assert continues(line) is goes_on


@pytest.mark.parametrize("opening", ["Watch, please: this is how you set the Beta desk.",
                                     "Watch: this is how you set the Beta desk"])
def test_watch_then_a_name_opens_a_lesson_of_a_longer_phrase_than_a_built_in_verb(opening):
    s = Session("office")
    replies = _say(s, opening, "Put the red block on the Beta desk.", "That's how you set the Beta desk.")
    assert all(r == ["OK."] for r in replies), replies
    assert _say(s, "Put the red block on the Alpha desk.") == [["OK."]]  # the built-in "put" takes two things still
    assert ("on", "red_block", "alpha_desk") in s.facts()
    assert _say(s, "Could you set the Beta desk, please?") == [["OK."]]
    assert ("on", "red_block", "beta_desk") in s.facts()
