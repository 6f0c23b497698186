"""Lines in and around a lesson said in people's own shapes (nlu/opening_forms.py, nlu/step_orders.py, the
ending tables of nlu/frame_words.py): an opening in any order and spelling of its parts, an ending that says
only that it is over or how easy it was, and steps with their thing said first, a discourse word before them,
the arrival they wait for, what is carried along, what is not to be done, and a take-back with its
replacement. Each is checked by what is learnt and by its use afterwards, in the world's facts."""
from __future__ import annotations

import pytest

from repl.session import Session


def lesson(world: str, *lines: str) -> Session:
    s = Session(world)
    for line in lines:
        replies = s.say(line)
        assert replies and replies[0] == "OK.", (line, replies)
        s.run_until_idle(300)
    return s


# Openings said by a teenager, an elderly person, a learner of English, an engineer, a chatty parent.
@pytest.mark.parametrize("opening", [
    "yo lemme show u how to stash the red block",
    "I show you how you stash the red block.",
    "I teach you now how to stash the red block.",
    "Allow me to demonstrate how one would stash the red block.",
    "ok so imma teach ya real quick how to stash the red block",
    "Dear, let me show you how we stash the red block.",
    "hey yo i'm gonna show u how u stash the red block",
    "Now I will explain to you how to stash the red block.",
])
def test_an_opening_in_any_order_of_its_parts_opens_the_lesson(opening):
    s = lesson("office", opening, "Pick up the red block.", "Put it on the Beta desk.", "That's it.")
    assert "stash" in s.scripts
    assert s.say("Stash the blue block.") == ["OK."]
    s.run_until_idle(300)
    assert s.holds(("on", "blue_block", "beta_desk"))


@pytest.mark.parametrize("world,opening,steps,use,fact", [
    ("kitchen", "heres how u stash the grapes", ("grab the grapes", "put them on the plate"), "stash the fries",
     ("on", "fries", "plate")),
    ("tools", "I show you how you prep the wrench.", ("You pick up the wrench.", "You go to the workbench."),
     "prep the hammer", ("holding", "robot", "hammer")),
])
def test_openings_in_other_worlds(world, opening, steps, use, fact):
    s = lesson(world, opening, *steps, "ez")
    assert s.say(use) == ["OK."]
    s.run_until_idle(300)
    assert s.holds(fact)


# Endings that only say the lesson is over, or how easy it was, in tenses and pointers of their own.
@pytest.mark.parametrize("ending", [
    "This is all.", "this was all", "That was everything.", "ez", "ez pz", "Piece of cake, dear.", "easy as that",
    "simple", "Finish.", "thats it lol", "That's it, that's all there is to it!", "easy peasy lemon squeezy",
])
def test_an_ending_that_says_the_lesson_is_over_ends_it(ending):
    s = lesson("office", "Let me show you how to stash the red block.", "Pick up the red block.",
               "Put it on the Beta desk.", ending)
    assert "stash" in s.scripts


def test_easy_after_a_step_in_its_line_is_no_ending():
    s = lesson("office", "Let me show you how to stash the red block.", "Pick up the red block.",
               "Put it on the Beta desk, easy.")
    assert "stash" not in s.scripts
    assert s.say("That's it.") == ["OK."]
    assert "stash" in s.scripts


# Steps with their thing said first, by several people in several worlds.
@pytest.mark.parametrize("world,opening,steps,use,facts", [
    ("office", "Here is how you cycle the blocks.",
     ("red block you put on Beta desk", "then the blue block, you put it on the Alpha desk"), "Cycle the blocks.",
     (("on", "red_block", "beta_desk"), ("on", "blue_block", "alpha_desk"))),
    ("tools", "I will teach you how to secure the bolt.",
     ("the bolt you tighten with the wrench", "and the bolt, we hit it with the mallet"), "Secure the bolt.",
     (("tightened", "bolt", "wrench"), ("hit", "bolt", "mallet"))),
])
def test_a_step_with_its_thing_said_first(world, opening, steps, use, facts):
    s = lesson(world, opening, *steps, "that's all")
    for name in ("red_block", "blue_block"):  # the blocks where the lesson does not leave them
        if world == "office":
            s.say(f"Put the {name.replace('_', ' ')} on the {'Alpha' if name == 'red_block' else 'Beta'} desk.")
            s.run_until_idle(300)
    assert s.say(use) == ["OK."]
    s.run_until_idle(300)
    for fact in facts:
        assert s.holds(fact), fact


@pytest.mark.parametrize("step", [
    "So first you tighten the bolt with the wrench.",
    "Okay so first you tighten the bolt with the wrench.",
    "um, so then we tighten the bolt with the wrench",
    "And so next you tighten the bolt with the wrench.",
])
def test_a_discourse_word_before_a_step_carries_nothing(step):
    s = lesson("tools", "I'm gonna teach you how to lock down the bolt, my dad did it all the time.", step,
               "And that's it!")
    assert "tightenWith" in s.scripts["lockDown"].render()


@pytest.mark.parametrize("step", ["You pick the purple long block.", "pick the purple long block please",
                                  "then you pick it"])
def test_pick_without_up_picks_up(step):
    s = lesson("blocks", "I will teach you how to flip the purple long block.",
               *(["Go to the blue table."] if "it" in step.split() else []), step, "Finish.")
    assert "graspObject" in s.scripts["flip"].render()


def test_the_arrival_a_step_waits_for_and_a_going_without_its_verb():
    s = lesson("building", "I'd like to teach you how to canvass the rooms, dear.", "First you go into the lab.",
               "And then into the office, and face west there.", "then over to the lounge",
               "And face north when you get there.", "That's canvassing the rooms.")
    assert s.scripts["canvassTheRooms"].render().split("\n")[1:] == [
        "    goTo(lab)", "    goTo(office)", "    face(270)", "    goTo(lounge)", "    face(0)"]
    s.say("Go to the kitchen.")
    s.run_until_idle(300)
    assert s.say("Canvass the rooms.") == ["OK."]
    s.run_until_idle(400)
    assert s.holds(("in", "robot", "lounge")) and s.holds(("facing", "robot", "north"))


@pytest.mark.parametrize("step", ["once you're there, face north", "when you get there you face north"])
def test_the_arrival_said_before_the_step(step):
    s = lesson("building", "Let me show you how to greet a visitor.", "Go to the front door.", step, "done")
    assert s.scripts["greetAVisitor"].render().endswith("face(0)")


@pytest.mark.parametrize("world,opening,pick,step,end,place", [
    ("kitchen", "Watch me, this is a good one.", "Pick up the grapes.", "Go over to the fries bin with them.",
     "That's called readying the grapes.", "fries_bin"),
    ("office", "Let me show you how to ferry the red block.", "Pick up the red block.",
     "then head to the beta desk with it", "That's it.", "beta_desk"),
    ("kitchen", "lemme show u how to parade the soda", "grab the soda", "go over to the plate carrying it", "done",
     "plate"),
])
def test_going_somewhere_with_what_is_held(world, opening, pick, step, end, place):
    s = lesson(world, opening, pick, step, end)
    assert any(v.render().splitlines()[-1].strip() == f"goTo({place})" for v in s.scripts.values())
    assert s.holds(("at", "robot", place)) and not s.holds(("handempty", "robot"))


@pytest.mark.parametrize("world,opening,step,place", [
    ("kitchen", "I teach you to offer the chicken.", "You go to the plate and you wait there, you don't put.",
     "plate"),
    ("office", "Let me show you how to present the red block.", "go to the beta desk and wait there, don't put it down",
     "beta_desk"),
    ("tools", "I'll show you how to show off the wrench.", "you go to the workbench, you stay there, you don't drop it",
     "bench"),
])
def test_what_is_not_to_be_done_beside_a_step_is_no_step(world, opening, step, place):
    pick = {"kitchen": "You pick up the chicken.", "office": "Pick up the red block.", "tools": "Pick up the wrench."}
    s = lesson(world, opening, pick[world], step, "Finish.")
    script = next(v for k, v in s.scripts.items() if k in ("offer", "present", "show", "showOff"))
    assert script.render().splitlines()[-1].strip() == f"goTo({place})"
    assert s.holds(("at", "robot", place)) and not s.holds(("handempty", "robot"))


@pytest.mark.parametrize("edit", ["Ah sorry, scratch that, on the white table.", "oops, undo that - on the white table",
                                  "Scratch that. On the white table, please."])
def test_a_take_back_with_the_part_meant_instead_corrects_the_step(edit):
    s = lesson("blocks", "I teach you now how to flip the purple long block.", "You pick the purple long block.",
               "You put it on the blue table.", edit, "Finish.")
    assert s.scripts["flip"].render().splitlines()[-1].strip() == "placeObject(?x, white_table)"
    assert s.holds(("on", "purple_long_block", "white_table"))


def test_it_in_the_first_step_is_the_thing_the_lesson_names():
    s = lesson("blocks", "Right, let me show you how to send the orange star block home, okay?",
               "You put it on the white table, and then you go back over to the blue table.",
               "That's it, that's all there is to it!")
    assert s.holds(("on", "orange_star_block", "white_table")) and s.holds(("at", "robot", "blue_table"))
    assert any("placeObject" in v.render() for v in s.scripts.values())


# Openings named by a label, by a pointer after the name, walked through, asked first, or with a time after.
@pytest.mark.parametrize("world,opening,steps,use,fact", [
    ("office", "Lesson: retire the red block.", ("Pick up the red block.", "Put it on the Beta desk."),
     "Retire the blue block.", ("on", "blue_block", "beta_desk")),
    ("kitchen", "New task - plate the soda", ("grab the soda", "put it on the plate"), "plate the fries",
     ("on", "fries", "plate")),
    ("map", "Patrol the bridge. Here's how.", ("Go to the bridge.", "Move west one square."), "Patrol the city.",
     ("cell", "robot", "2", "2")),  # the city's square, then one west
    ("office", "Let me walk you through how to retire the red block.", ("Pick up the red block.",
                                                                        "Put it on the Beta desk."),
     "Retire the blue block.", ("on", "blue_block", "beta_desk")),
    ("office", "Mind if I show you how to retire the red block?", ("Pick up the red block.", "Put it on the Beta desk."),
     "Retire the blue block.", ("on", "blue_block", "beta_desk")),
    ("office", "We're gonna learn how to retire the red block today.", ("Pick up the red block.",
                                                                        "Put it on the Beta desk."),
     "Retire the blue block.", ("on", "blue_block", "beta_desk")),
    ("tools", "I'll walk you through prepping the hammer.", ("Pick up the hammer.", "Go to the workbench."),
     "prep the mallet", ("holding", "robot", "mallet")),
])
def test_more_openings(world, opening, steps, use, fact):
    s = lesson(world, opening, *steps, "That's it.")
    if world == "office":
        s.say("Put the red block on the Alpha desk.")
        s.run_until_idle(300)
    assert s.say(use) == ["OK."]
    s.run_until_idle(300)
    assert s.holds(fact), sorted(f for f in s.facts() if "robot" in f)


def test_show_me_how_is_asked_of_the_robot_and_opens_no_lesson():
    s = Session("office")
    assert s.say("show me how to retire the red block") != ["OK."]
    assert "retire" not in s.scripts


@pytest.mark.parametrize("world,line,use,fact", [
    ("blocks", "When I am saying park the orange star block, I mean you take it and you put it on the white table.",
     "Please park the purple long block.", ("on", "purple_long_block", "white_table")),
    ("map", "When I say detour to the mountain, I mean go to the forest first and then go on to the mountain.",
     "Detour to the farm.", ("at", "robot", "farm")),
    ("blocks", "Inspect the green triangle block means: pick up the green triangle block and go to the blue table "
               "with it, where the light is better.", "Inspect the yellow arch block.", ("at", "robot", "blue_table")),
])
def test_a_lesson_said_in_one_line_with_steps_in_people_shapes(world, line, use, fact):
    s = Session(world)
    assert s.say(line)[0] == "OK."
    if world == "blocks":
        s.say("Put the purple long block on the blue table." if "park" in line else
              "Put the yellow arch block on the white table.")
        s.run_until_idle(300)
    assert s.say(use) == ["OK."]
    s.run_until_idle(300)
    assert s.holds(fact)


@pytest.mark.parametrize("world,steps,last", [
    ("map", ("I show you how to back away from the city.", "You go to the city, and after you move south two square."),
     "move(down, 2)"),
    ("tools", ("I'll show you how to test the hammer.", "Pick up the hammer.",
               "Then put it back on the workbench where it belongs."), "placeObject(?x, bench)"),
    ("map", ("Here's how you take the scenic route to the city.", "First go to the lake.", "And then on to the city."),
     "goTo(?x)"),
])
def test_steps_after_an_order_word_the_grammar_has_not_or_with_what_is_said_of_their_place(world, steps, last):
    s = lesson(world, *steps, "Is like this.")
    assert any(v.render().splitlines()[-1].strip() == last for v in s.scripts.values()), \
        [v.render() for v in s.scripts.values()]


def test_watch_and_a_name_said_as_its_ing_form():
    s = lesson("tools", "Watch: seating the bolt.", "Tighten the bolt with the wrench.", "Then hit it with the mallet.",
               "End.")
    assert "seat" in s.scripts


@pytest.mark.parametrize("world,lines,steps", [
    ("kitchen", ("I will teach you how to prep lunch", "the soda, grab it", "so, uh, then you put it on the plate",
                 "the fries you also put on the plate"),
     ["graspObject(soda)", "placeObject(soda, plate)", "graspObject(fries)", "placeObject(fries, plate)"]),
    ("tools", ("I will teach you how to service the bolt", "with the wrench you tighten it",
               "the mallet, you hit the bolt with it", "next the pliers, you loosen the bolt with them"),
     ["tightenWith(?x, wrench)", "hitWith(?x, mallet)", "loosenWith(?x, pliers)"]),
    ("kitchen", ("To prep lunch, the soda, grab it, then put it on the plate.",),
     ["graspObject(soda)", "placeObject(soda, plate)"]),
])
def test_the_thing_said_first_stands_where_its_pronoun_is(world, lines, steps):
    s = lesson(world, *lines, *(() if len(lines) == 1 else ("thats all folks",)))
    name = "service" if world == "tools" else "prepLunch"
    done = [line.strip() for line in s.scripts[name].render().splitlines()[1:]]
    assert [x for x in done if not x.startswith("goTo")] == steps
