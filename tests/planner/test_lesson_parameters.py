"""Issue 23: what a lesson learns and how it is used afterwards. Every thing, place, food or tool named in the
taught phrase is a parameter, wherever it is said in the name ("pair the chicken with soda", "inspect the
calendar and report back", "garnish with grapes"); a step refused for what it asks is mended by the correction
said next; a one-line definition understood in part swallows nothing said after it; a lesson named with a
built-in verb never takes the built-in's uses. Each is checked by its use, where only the learned task changes
the facts checked."""
import pytest

from repl.session import Session


def said(s: Session, *lines: str) -> list[list[str]]:
    out = []
    for line in lines:
        out.append(s.say(line))
        assert s.run_until_idle(300)
    return out


def cleared_plate(s: Session, *foods: str) -> None:
    for food in foods:
        said(s, f"Put the {food.replace('_', ' ')} in the {food.replace('_', ' ')} bin.")


@pytest.mark.parametrize("opening, use, new", [
    ("Let me show you how to pair the chicken with soda.", "Pair the fries with milk.", ("fries", "milk")),
    ("I'll teach you how to match the soda with fries.", "Match the chicken with milk please.", ("chicken", "milk")),
    ("ok so heres how u load up on chicken and milk", "load up on grapes and peaches", ("grapes", "peaches")),
    ("Now dear, I'd like to teach you how to double up on the soda and the fries.",
     "Would you double up on cereal and orange juice, dear?", ("cereal", "orange_juice")),
])
def test_two_foods_of_the_name_are_both_parameters(opening, use, new):
    s = Session("kitchen")
    assert said(s, opening)[0] == ["OK."]
    taught = [w for w in ("chicken", "soda", "fries", "milk") if w in opening.replace("heres", "")]
    first, second = taught[0], taught[1]
    said(s, f"Put the {first} on the plate.", f"Then put the {second} on the plate.", "That's it.")
    cleared_plate(s, first, second)
    assert said(s, use)[0] == ["OK."]
    for food in new:
        assert s.holds(("on", food, "plate"))
    assert not s.holds(("on", first, "plate")) and not s.holds(("on", second, "plate"))


def test_a_food_said_after_with_is_the_parameter():
    s = Session("kitchen")
    said(s, "To garnish with grapes, first put the grapes on the plate, then go to the peanut butter bin.", "End.")
    cleared_plate(s, "grapes")
    assert said(s, "Garnish with peaches.")[0] == ["OK."]
    assert s.holds(("on", "peaches", "plate")) and s.holds(("at", "robot", "peanut_butter_bin"))
    assert not s.holds(("on", "grapes", "plate"))


@pytest.mark.parametrize("opening, steps, use, other", [
    ("Let me show you how to inspect the calendar and report back.", ("Go to the calendar.", "Then come back to the hallway.",
                                                                      "And face west."),
     "Inspect the wooden crate and report back.", "crate"),
    ("Here's how you peek at the fire extinguisher and come back, it's a little game we play.",
     ("Go to the fire extinguisher.", "Then come back to the hallway.", "And face west."),
     "Peek at the orange cone and come back.", "cone"),
])
def test_a_place_before_and_more_words_is_the_parameter(opening, steps, use, other):
    s = Session("building")
    said(s, opening, *steps, "That's it.")
    said(s, "Go to the lab.", "Face east.")
    assert said(s, use)[0] == ["OK."]
    assert s.holds(("at", "robot", "hallway")) and s.holds(("facing", "robot", "west"))
    script = next(v for k, v in s.scripts.items() if k.startswith(use.split()[0].lower()))
    assert script.params == ("?x",) and str(script.steps[0]) == "goTo(?x)"


def test_a_definitions_object_is_a_parameter_and_its_place_stays_as_said():
    s = Session("office")
    said(s, "Shelve the blue block means: pick up the blue block, put it on the Beta desk, then go to the Alpha desk.",
         "That's the definition.", "Go to the Beta desk.")
    assert said(s, "Shelve the red block.")[0] == ["OK."]
    assert s.holds(("on", "red_block", "beta_desk")) and s.holds(("at", "robot", "alpha_desk"))


def test_a_definition_in_the_blocks_world_moves_the_thing_it_is_used_with():
    s = Session("blocks")
    said(s, "Retire the green box means pick up the green box and put it on the white table.")
    assert said(s, "Retire the blue box.")[0] == ["OK."]
    assert s.holds(("on", "blue_box", "white_table")) and s.holds(("on", "green_box", "blue_table"))


@pytest.mark.parametrize("wrong, fix", [
    ("Then you turn the bolt with the hammer.", "Oh no, not the hammer, with the wrench."),
    ("Then turn the bolt with the mallet.", "No, with the wrench."),
])
def test_a_step_refused_for_its_tool_is_mended_by_the_correction_next(wrong, fix):
    s = Session("tools")
    said(s, "I'd like to show you how to free the bolt with the wrench, dear.", "You loosen the bolt with the wrench.")
    refused = said(s, wrong)[0][0]
    assert "is not for turning" in refused
    assert said(s, fix)[0] == ["OK."]
    assert s.holds(("turned", "bolt", "wrench"))  # shown while doing: the step mended is done
    said(s, "That's how you free it.")
    assert said(s, "Could you free the bolt with the pliers, dear?")[0] == ["OK."]
    assert s.holds(("loosened", "bolt", "pliers")) and s.holds(("turned", "bolt", "pliers"))


@pytest.mark.parametrize("world, definition, then, fact", [
    ("office", "When I say tidy up, I mean put the red block on the Beta desk and frobnicate the rest.",
     "Go to the Alpha desk.", ("at", "robot", "alpha_desk")),
    ("kitchen", "When I say brekkie, I mean the cereal and the milk, you know, the usual wibble.",
     "Put the soda on the plate.", ("on", "soda", "plate")),
    ("building", "When I say patrol, I mean go to the lab and then zork around a bit.",
     "Go to the lounge.", ("in", "robot", "lounge")),
])
def test_a_definition_not_understood_swallows_nothing_said_next(world, definition, then, fact):
    s = Session(world)
    reply = said(s, definition)[0][0]
    assert "I did not understand" in reply and "have not learnt" in reply
    assert said(s, then)[0] == ["OK."]
    assert s.holds(fact)


def test_a_definition_understood_in_part_keeps_what_was_understood_and_closes_on_a_command():
    s = Session("kitchen")
    reply = said(s, "A fruit salad means you put the grapes on the plate, then you put the kiwi on the plate.")[0][0]
    assert reply.startswith("I'll learn how to fruit salad, but I did not understand")
    said(s, "Go to the milk bin.")  # no step of it: the lesson is kept as understood, and this is done
    assert s.holds(("at", "robot", "milk_bin"))
    assert [str(c) for c in s.scripts["fruitSalad"].steps][-1] == "placeObject(grapes,plate)"


@pytest.mark.parametrize("opening, use, fact", [
    ("I'll teach you how to tighten the bolt.", "Tighten the bolt with the socket.", ("tightened", "bolt", "socket")),
    ("Let me show you how to hit the bolt.", "Hit the bolt with the mallet.", ("hit", "bolt", "mallet")),
])
def test_a_lesson_named_with_a_built_in_verb_leaves_the_built_in_its_uses(opening, use, fact):
    s = Session("tools")
    said(s, opening, "Loosen the bolt with the wrench.", "That's it.")
    assert said(s, use)[0] == ["OK."]
    assert s.holds(fact)


def test_do_the_same_with_two_other_foods_fills_both_slots():
    s = Session("kitchen")
    said(s, "Let me show you how to twin the milk with cereal.", "Put the milk on the plate.",
         "Then put the cereal on the plate.", "Done.")
    cleared_plate(s, "milk", "cereal")
    said(s, "Twin the soda with fries.")
    assert said(s, "Do the same with grapes and peaches.")[0] == ["OK."]
    for food in ("soda", "fries", "grapes", "peaches"):
        assert s.holds(("on", food, "plate"))
    assert not s.holds(("on", "milk", "plate"))


def test_a_definition_not_understood_is_then_shown_or_said_again():
    s = Session("blocks")
    said(s, "Staging the red box means you pick up the red box and hold it at the blue table.")
    said(s, "Pick up the red box.", "Go to the blue table.")
    assert said(s, "Done.")[0] == ["OK."]
    said(s, "Put the red box on the white table.")
    assert said(s, "Stage the yellow arch block.")[0] == ["OK."]
    assert s.holds(("holding", "robot", "yellow_arch_block")) and s.holds(("at", "robot", "blue_table"))
    b = Session("building")
    said(b, "When I say patrol, I mean go to the lab and then zork around a bit.")
    assert said(b, "When I say patrol, I mean go to the lab and then go to the lounge.")[0] == ["OK."]
    said(b, "Go to the kitchen.")
    assert said(b, "Patrol.")[0] == ["OK."]
    assert b.holds(("at", "robot", "lounge"))


@pytest.mark.parametrize("world, opening, skipped, steps, use, fact", [
    ("map", "Here's how you sightsee around here.", "around here", ("Go to the bridge.", "Then go to the lake."),
     "Let's sightsee, please.", ("at", "robot", "lake")),
    ("office", "Okay, I'll show you how to tidy up in here.", "in here", ("Go to the Beta desk.",),
     "Can you tidy up, please?", ("at", "robot", "beta_desk")),
    ("building", "Let me teach you how to water the potted plant every morning.", "every morning",
     ("You go to the potted plant.", "Then you face south."), "Would you water the office chair?",
     ("at", "robot", "office_chair")),
    ("office", "Now then, I'd like to show you how to present the red block to me.", "to me",
     ("You pick up the red block.", "Then go to the Beta desk."), "Would you present the blue block now, please?",
     ("holding", "robot", "blue_block")),
    ("kitchen", "I'll teach you how to serve up the soda to a patient.", "to a patient",
     ("Put the soda on the plate.", "Then go to the milk bin."), "Serve up the peaches.", ("on", "peaches", "plate")),
])
def test_where_when_and_for_whom_a_lesson_is_said_is_no_part_of_its_name(world, opening, skipped, steps, use, fact):
    s = Session(world)
    assert said(s, opening)[0] == ["OK.", f"(I skipped '{skipped}'.)"]
    said(s, *steps, "That's it.")
    if world == "office":
        said(s, "Go to the Alpha desk.")
    assert said(s, use)[0] == ["OK."]
    assert s.holds(fact)


@pytest.mark.parametrize("name, opening, steps, use, script, fact", [
    ("air", "Let me show you how to air the kitchen.", ("Go to its doorway.", "Then go into the kitchen."), "Air the lab.",
     ["goTo(?x_doorway)", "goTo(?x)"], ("at", "robot", "lab")),
    ("bounce", "lemme show u how to bounce from the lab", ("go into the lab", "then leave through the way out",
                                                 "then go to the front door"), "bounce from the lounge",
     ["goTo(?x)", "goThrough(?x_doorway)", "goTo(front_door)"], ("at", "robot", "front_door")),
])
def test_a_step_by_the_rooms_doorway_is_tied_to_the_room_it_is_used_on(name, opening, steps, use, script, fact):
    s = Session("building")
    said(s, opening, *steps, "That's it.")
    assert [str(c) for c in s.scripts[name].steps] == script
    said(s, "Go to the front door." if name == "air" else "Go to the kitchen.")
    assert said(s, use)[0] == ["OK."]
    assert s.holds(fact)
