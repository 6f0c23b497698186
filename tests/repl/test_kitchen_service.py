"""The kitchen as a service (issue 26): clearing and re-plating as goals, undone like any other; meals one after
another on the plates the belt brings; the belt's record of what was served, asked about in people's words."""
from __future__ import annotations

import pytest

from tests.talking import talk

SERVED_TWO = "Deliver meal number two."
MEAL_TWO = {("on", "peanut_butter", "plate"), ("on", "orange_juice", "plate"), ("on", "grapes", "plate")}
MEAL_THREE = {("on", "soda", "plate"), ("on", "fries", "plate"), ("on", "chicken", "plate")}
MEAL_ONE = {("on", "peaches", "plate"), ("on", "cereal", "plate"), ("on", "milk", "plate")}


def _on_plate(facts: frozenset) -> set:
    return {f for f in facts if f[0] == "on" and f[2] == "plate"}


@pytest.mark.parametrize("line", [
    "clear the plate", "Clear the plate, please.", "could you clear off the plate for me dear", "yo empty the plate",
    "take everything off the plate", "Please remove all the food from the plate.", "wipe the plate clean",
    "put it all back", "ok so empty out the dish", "Would you be so kind as to clear off that plate, dear?",
    "yo clear it", "clear plate lol", "Make plate empty please.", "Reset the plate.", "nah start over",
    "Okay so I changed my mind, can we start over?"])
def test_clearing_puts_every_food_back_in_its_bin(line: str) -> None:
    s, replies = talk("kitchen", SERVED_TWO, line)
    assert replies[-1] == "OK."
    facts = s.facts()
    assert not _on_plate(facts)
    assert {("on", "grapes", "grapes_bin"), ("on", "orange_juice", "orange_juice_bin"),
            ("on", "peanut_butter", "peanut_butter_bin")} <= facts
    assert ("room", "plate", "n4") in facts and ("at-arm", "plate_1") in facts  # the same plate, not sent on


def test_a_plate_already_clear_is_said_before_ok() -> None:
    s, replies = talk("kitchen", "clear the plate")
    assert replies == ["The plate is already clear."]


@pytest.mark.parametrize("line, food", [
    ("take the grapes off the plate", "grapes"), ("Take the grapes off the plate, please.", "grapes"),
    ("remove the orange juice from the plate", "orange_juice"), ("put the grapes back", "grapes"),
    ("Put the grapes back in their bin.", "grapes"), ("return the peanut butter", "peanut_butter"),
    ("grapes back please", "grapes"), ("Could you put the grapes back where they came from?", "grapes"),
    ("get the orange juice off the dish", "orange_juice"), ("Put the grapes back where they belong, love.", "grapes"),
    ("bruh take the grapes off", "grapes"), ("Please you remove grapes from plate.", "grapes"),
    ("Return orange juice to its bin.", "orange_juice"), ("take off the grapes", "grapes"),
    ("put back the peanut butter", "peanut_butter"),
    ("Hmm, actually just take the grapes off the plate for now", "grapes")])
def test_one_food_put_back(line: str, food: str) -> None:
    s, replies = talk("kitchen", SERVED_TWO, line)
    assert replies[-1] == "OK."
    assert _on_plate(s.facts()) == MEAL_TWO - {("on", food, "plate")}
    assert ("on", food, f"{food}_bin") in s.facts()


def test_two_foods_put_back_and_one_not_on_the_plate_is_named() -> None:
    s, replies = talk("kitchen", SERVED_TWO, "take the grapes and the orange juice off the plate",
                      "take the soda off the plate")
    assert _on_plate(s.facts()) == {("on", "peanut_butter", "plate")}
    assert replies[-1] == "The soda is not on the plate; it is on the soda bin."


@pytest.mark.parametrize("line", [
    "make room for meal three", "serve meal three, clear the plate first", "Clear the plate and then serve meal three.",
    "clear the plate then deliver meal three", "empty the plate and make meal three"])
def test_a_meal_with_a_clearing_step_goes_on_the_plate_at_the_arm(line: str) -> None:
    s, replies = talk("kitchen", SERVED_TWO, line)
    assert replies[-1] == "OK."
    assert _on_plate(s.facts()) == MEAL_THREE
    assert ("at-arm", "plate_1") in s.facts() and not any(f[0] == "served" for f in s.facts())


@pytest.mark.parametrize("line", ["start over", "let's start over", "Start again from scratch.", "begin again please"])
def test_start_over_mid_meal_drops_it_and_clears_the_plate(line: str) -> None:
    from repl.session import Session
    s = Session("kitchen")
    s.say("Deliver meal number one.")
    s.advance(12)  # the peaches are on the plate by now
    assert s.say(line)[0] == "OK."
    s.run_until_idle(300)
    assert not _on_plate(s.facts()) and ("handempty", "robot") in s.facts()
    assert ("on", "peaches", "peaches_bin") in s.facts()


@pytest.mark.parametrize("line", ["undo that", "take that back", "Undo what you did."])
def test_undo_after_a_clear_puts_the_meal_back_and_after_a_meal_takes_it_off(line: str) -> None:
    s, replies = talk("kitchen", SERVED_TWO, "clear the plate", line)
    assert replies[-2:] == ["OK.", "I'll put the grapes, the orange juice and the peanut butter back."]
    assert _on_plate(s.facts()) == MEAL_TWO
    s, replies = talk("kitchen", SERVED_TWO, line)
    assert not _on_plate(s.facts())


@pytest.mark.parametrize("line", ["serve meals one and three", "Deliver meal number one and meal number three.",
                                  "serve meal one, then meal three", "make meal one and then meal three please"])
def test_several_meals_in_a_line_each_on_its_own_plate(line: str) -> None:
    s, replies = talk("kitchen", line)
    assert replies == ["OK."]
    facts = s.facts()
    assert ("served", "meal_one") in facts and ("served-on", "peaches", "plate_1") in facts
    assert _on_plate(facts) == MEAL_THREE and ("at-arm", "plate_2") in facts


def test_a_meal_twice_and_another_one_go_on_new_plates() -> None:
    s, _ = talk("kitchen", "serve meal two twice", "another one")
    facts = s.facts()
    assert ("at-arm", "plate_3") in facts and _on_plate(facts) == MEAL_TWO
    assert {("served-on", "grapes", "plate_1"), ("served-on", "grapes", "plate_2")} <= facts
    assert ("empty", "grapes_bin") in facts


def test_a_meal_asked_for_while_another_is_under_way_goes_on_the_next_plate() -> None:
    from repl.session import Session
    s = Session("kitchen")
    s.say("Deliver meal number one.")
    s.advance(1)  # nothing on the plate yet
    assert s.say("Deliver meal number three.") == ["OK, after I deliver meal number one."]
    s.run_until_idle(400)
    assert ("served", "meal_one") in s.facts() and _on_plate(s.facts()) == MEAL_THREE


def test_serve_the_next_meal_and_after_the_last() -> None:
    s, replies = talk("kitchen", "Deliver meal number two.", "serve the next meal", "next meal please")
    assert _on_plate(s.facts()) == MEAL_THREE
    assert replies[-1] == "That was the last meal I know. Which meal should I serve next?"


def test_an_empty_bin_is_said_before_ok_for_a_meal_a_food_and_a_correction() -> None:
    s, replies = talk("kitchen", "serve meal two three times", "Deliver meal number one.", "Deliver meal number two.")
    assert replies[-1] == ("I cannot deliver meal number two: the grapes bin, the orange juice bin and the peanut "
                           "butter bin are empty.")
    s, replies = talk("kitchen", "serve meal two three times", "Deliver meal number one.", "put the grapes on the plate")
    assert replies[-1].startswith("I cannot put the grapes on the plate: the grapes bin is empty")
    s, replies = talk("kitchen", "serve meal two three times", "Deliver meal number one.", "No, I said meal two.")
    assert "empty" in replies[-1] and not replies[-1].startswith("OK")


def test_the_service_asked_about() -> None:
    s, replies = talk("kitchen", "Deliver meal number two.", "Deliver meal number one.", "what have you served?",
                      "which meals are done?", "have you served meal two?", "is meal three done?",
                      "which plate is at the arm?", "what was on the first plate?", "what's left in the bins?",
                      "how many plates are left?", "what did you serve so far")
    served = ("I have served one plate: plate 1, meal number two (the peanut butter, the orange juice and the grapes). "
              "On plate 2, at the arm: meal number one (the peaches, the cereal and the milk).")
    assert replies[2:] == [
        served, served, "Yes, meal number two went out on plate 1.", "No, I have not served meal number three yet.",
        "Plate 2 is at the arm, with meal number one (the peaches, the cereal and the milk).",
        "Plate 1 carried meal number two (the peanut butter, the orange juice and the grapes).",
        "Every bin has two left, but the chicken bin has three, the fries bin has three and the soda bin has three.",
        "The belt brings a new plate for each meal: one has gone on, and plate 2 is at the arm, with meal number one "
        "(the peaches, the cereal and the milk).", served]
    facts = s.facts()
    assert ("served", "meal_two") in facts and ("stock", "grapes_bin", "n2") in facts


def test_a_correction_after_the_plate_moved_on_changes_the_plate_at_the_arm() -> None:
    s, replies = talk("kitchen", "Deliver meal number one.", "Deliver meal number three.", "no, I said meal two")
    assert replies[-2:] == ["OK.", "First I'll put the chicken, the fries and the soda back."]
    facts = s.facts()
    assert ("served", "meal_one") in facts and ("at-arm", "plate_2") in facts and _on_plate(facts) == MEAL_TWO


@pytest.mark.parametrize("line, reply", [
    ("whats left in the bins", "Every bin has two left, but the cereal bin has three, the milk bin has three and the "
                               "peaches bin has three."),
    ("Which meals you have served?", "I have served one plate: plate 1, meal number two"),
    ("Has meal two gone out yet?", "Yes, meal number two went out on plate 1."),
    ("So what have you made so far, then?", "I have served one plate: plate 1, meal number two"),
    ("what plate are you on?", "Plate 2 is at the arm, with meal number three"),
    ("How many plate is left?", "The belt brings a new plate for each meal: one has gone on, and plate 2"),
    ("any soda left?", "The soda bin has two left."), ("are we out of grapes?", "No, the grapes bin has two left."),
    ("is the soda bin empty?", "No, the soda bin has two left."),
    ("what's on plate 1?", "Plate 1 carried meal number two"),
    ("what did the first plate have on it?", "Plate 1 carried meal number two")])
def test_the_service_asked_in_other_words(line: str, reply: str) -> None:
    _, replies = talk("kitchen", "Deliver meal number two.", "Deliver meal number three.", line)
    assert replies[-1].startswith(reply)


def test_a_series_the_bins_cannot_serve_is_refused_before_ok() -> None:
    s, replies = talk("kitchen", "serve meal two four times")
    assert replies == ["I cannot do all of that: the grapes bin, the orange juice bin and the peanut butter bin have "
                       "only three left."]
    assert not _on_plate(s.facts()) and ("at-arm", "plate_1") in s.facts()


@pytest.mark.parametrize("line", ["no, meal two instead of meal one", "I meant meal two, not meal one",
                                  "I said meal two not meal one"])
def test_rejecting_a_meal_that_went_out_serves_the_new_one_and_keeps_the_plate_at_the_arm(line: str) -> None:
    s, replies = talk("kitchen", "Deliver meal number one.", "Deliver meal number three.", line)
    assert replies[-2:] == ["OK.", "Meal number one went out already, on plate 1, so I'll serve meal number two on the "
                                   "next plate and keep meal number three."]
    facts = s.facts()
    assert {("served", "meal_one"), ("served", "meal_three"), ("at-arm", "plate_3")} <= facts
    assert _on_plate(facts) == MEAL_TWO


@pytest.mark.parametrize("line, kept", [("no, just the grapes", "grapes"), ("only the orange juice", "orange_juice"),
                                        ("I meant the grapes", "grapes")])
def test_a_clearing_corrected_to_some_foods_puts_the_others_back_on_the_plate(line: str, kept: str) -> None:
    from repl.session import Session
    s = Session("kitchen")
    s.say(SERVED_TWO)
    s.run_until_idle(300)
    s.say("clear the plate")
    s.advance(6)  # the peanut butter is back in its bin by now
    assert s.say(line)[0] == "OK."
    s.run_until_idle(300)
    assert _on_plate(s.facts()) == MEAL_TWO - {("on", kept, "plate")}


@pytest.mark.parametrize("line", ["send the plate on", "next plate please", "Bring me a fresh plate.", "run the belt"])
def test_sending_the_plate_on_by_hand(line: str) -> None:
    s, replies = talk("kitchen", SERVED_TWO, line, line)
    assert replies[-2:] == ["OK.", "Nothing is on the plate yet: it stays at the arm."]
    assert {("served", "meal_two"), ("at-arm", "plate_2"), ("room", "plate", "n4")} <= s.facts()


@pytest.mark.parametrize("line, plates, meal", [
    ("Let's have meal one twice.", 3, MEAL_ONE), ("Another meal two, please.", 2, MEAL_TWO),
    ("two meal threes please", 3, MEAL_THREE), ("Do meal 2 again.", 2, MEAL_TWO), ("Same again please.", 2, MEAL_TWO),
    ("And one more of those, love.", 2, MEAL_TWO), ("meal one, meal two and meal three", 4, MEAL_THREE),
    ("Can I get meal one and meal three please?", 3, MEAL_THREE)])
def test_new_meals_said_every_way_go_on_new_plates(line: str, plates: int, meal: set) -> None:
    s, replies = talk("kitchen", SERVED_TWO, line)
    assert replies == ["OK.", "OK."]
    assert ("at-arm", f"plate_{plates}") in s.facts() and _on_plate(s.facts()) == meal
    assert ("served", "meal_two") in s.facts()


def test_plates_carried_on_are_drawn_with_their_food_one_behind_another() -> None:
    from sim2d.render import ascii_map
    s, _ = talk("kitchen", "serve meal two", "serve meal one", "serve meal three")
    plates = s.world.served_plates()
    assert [sorted(n for n, *_ in riding) for _, _, riding in plates] == [
        ["grapes", "orange_juice", "peanut_butter"], ["cereal", "milk", "peaches"]]
    (x1, _, _), (x2, _, _) = plates
    assert x1 - x2 >= 0.8 - 1e-6 and x2 > 0.5  # past the station, a plate's width apart (they used to overlap)
    belt_rows = [row for row in ascii_map(s.world).splitlines() if "===" in row]
    drawn = "".join(belt_rows)
    assert all(mark in drawn for mark in "pogerm")  # each food riding a served plate, on the belt
