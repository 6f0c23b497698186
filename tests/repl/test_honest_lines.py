"""'OK.' is a promise, checked on lines people write (issue 24): each line below, in several personas and every
world, fresh or while a task runs or after one finished, goes through the real Session; an 'OK.' after which no
goal was taken, no correction applied and no stop done fails (repl/honesty.py). The lines found saying 'OK.' or a
dead end with nothing done get their true reply asserted."""
from __future__ import annotations

import pytest

from repl.honesty import said_honestly
from repl.session import Session

# (world, what was said before: "~" lets a second pass, "!" runs until idle, line)
LINES = [
    ("office", (), "go back the way you came"), ("office", (), "no no no no"), ("office", (), "No, no, that's wrong."),
    ("office", (), "do 2 bunny hops"), ("office", (), "Would you be so kind as to fetch my spectacles?"),
    ("office", (), "hop over to the Beta desk real quick"), ("office", (), "Kindly return to your original position."),
    ("office", (), "undo that"), ("office", (), "never mind"), ("office", (), "same again please"),
    ("office", ("Go to the Beta desk.", "!"), "now go back"), ("office", ("Go to the Beta desk.", "!"), "retrace your steps pls"),
    ("office", ("Go to the Beta desk.", "~"), "no, not there"), ("office", ("Go to the Beta desk.", "~"), "do 2 bunny hops"),
    ("office", ("Pick up the red block.", "!"), "drop it"), ("office", (), "keep going"), ("office", (), "try again"),
    ("office", (), "Stop!"), ("office", (), "wait wait wait"), ("office", (), "hold on a sec"),
    ("blocks", (), "grab the thing"), ("blocks", (), "stack them all up"), ("blocks", (), "swap the red box and the green box"),
    ("blocks", ("Pick up the red box.", "~"), "nah forget it"), ("blocks", ("Pick up the red box.", "!"), "put it back where it was"),
    ("blocks", (), "skip the red box"), ("blocks", (), "don't touch the green box"), ("blocks", (), "Perform a cartwheel."),
    ("tools", (), "no need to use the hammer"), ("tools", ("Hit the bolt with the hammer.", "~"), "gentler please"),
    ("tools", ("Hit the bolt with the hammer.", "~"), "harder!"), ("tools", ("Hit the bolt with the hammer.", "!"), "one more time"),
    ("tools", (), "can u do a backflip lol"), ("tools", (), "no no NO"),
    ("map", (), "go back the way you came"), ("map", (), "head home"), ("map", (), "walk around the lake"),
    ("map", ("Go to the lake.", "~"), "no no no"), ("map", ("Go to the lake.", "!"), "back to where you started"),
    ("map", (), "move three squares"), ("map", (), "Do some jumping jacks, please."), ("map", (), "stop it"),
    ("building", (), "go back the way you came"), ("building", (), "no no no no"), ("building", (), "do 2 bunny hops"),
    ("building", ("Go to the kitchen.", "~"), "do 2 bunny hops"), ("building", (), "take me to the boss"),
    ("building", (), "go the other way"), ("building", ("Go to the lab.", "!"), "head back to where you started"),
    ("building", (), "Could you do a little dance for me?"), ("building", (), "halt"),
    ("kitchen", (), "skip the milk"), ("kitchen", (), "Skip the chicken this time, please."), ("kitchen", (), "no fries"),
    ("kitchen", (), "don't put the soda on"), ("kitchen", (), "leave out the grapes"), ("kitchen", (), "extra milk please"),
    ("kitchen", ("Deliver meal number one.", "~"), "skip the soda"), ("kitchen", ("Deliver meal number one.", "~"), "no no no"),
    ("kitchen", (), "serve dinner"), ("kitchen", (), "the usual please"), ("kitchen", (), "omit the peaches"),
]


def _said(world: str, before: tuple[str, ...]) -> Session:
    s = Session(world)
    for line in before:
        s.advance(1.0) if line == "~" else s.run_until_idle(60) if line == "!" else s.say(line)
    return s


@pytest.mark.parametrize(("world", "before", "line"), LINES, ids=[f"{w}:{l}" for w, _, l in LINES])
def test_no_ok_without_a_change_for_lines_people_wrote(world: str, before: tuple[str, ...], line: str) -> None:
    s = _said(world, before)
    replies, dishonest = said_honestly(s, line)
    assert replies and dishonest is None, replies


@pytest.mark.parametrize("world", ["office", "blocks", "building", "map", "kitchen"])
@pytest.mark.parametrize("line", ["no no no no", "Stop.", "wait", "No!"])
def test_a_stop_with_nothing_under_way_says_so(world: str, line: str) -> None:
    s = Session(world)
    replies = s.say(line)
    assert replies == ["I wasn't doing anything, so there is nothing to stop. What would you like me to do?"]
    assert s.say("Go to the lake." if world == "map" else "Go to the kitchen." if world == "building"
                 else "Serve meal two." if world == "kitchen" else "Pick up the red box." if world == "blocks"
                 else "Go to the Beta desk.") == ["OK."], "the next instruction is taken as ever"


@pytest.mark.parametrize("world", ["office", "blocks", "tools", "map", "building"])
@pytest.mark.parametrize("line", ["go back the way you came", "Kindly return to your starting point.",
                                  "retrace your steps pls", "could you head back to where you started"])
def test_going_back_before_going_anywhere_says_there_is_no_way_back(world: str, line: str) -> None:
    replies = Session(world).say(line)
    assert replies == ["I have not gone anywhere yet, so there is no way back to take. Where should I go?"]


@pytest.mark.parametrize(("world", "start"), [("office", "Go to the Beta desk."), ("blocks", "Pick up the red box."),
                                              ("tools", "Pick up the hammer.")])
def test_going_back_to_a_start_at_no_place_names_the_places_there_are(world: str, start: str) -> None:
    s = _said(world, (start, "!"))
    facts = s.facts()
    replies = s.say("go back the way you came")
    assert replies[0].startswith("I began at no place I can go back to. I can go to the ")
    assert "OK." not in replies and s.facts() == facts and not s.goals.pending()


def test_going_back_on_a_map_goes_square_by_square_to_the_start() -> None:
    s = _said("map", ("Go to the lake.", "!"))
    assert ("at", "robot", "lake") in s.facts()
    assert s.say("Go back the way you came, please.") == ["OK."]
    s.run_until_idle(60)
    assert ("cell", "robot", "0", "0") in s.facts()


@pytest.mark.parametrize(("line", "food", "meal"), [("skip the milk", "milk", "one"),
                                                   ("Skip the chicken this time, please.", "chicken", "three"),
                                                   ("leave out the grapes", "grapes", "two"),
                                                   ("omit the peaches pls", "peaches", "one")])
def test_leaving_a_food_out_with_no_meal_asked_says_how_to_ask(line: str, food: str, meal: str) -> None:
    s = Session("kitchen")
    facts = s.facts()
    assert s.say(line) == [f"No meal is asked for yet, so I cannot leave out the {food}. Say the meal with it: "
                           f"'serve meal number {meal} without the {food}'."]
    assert s.facts() == facts and not s.goals.pending()


@pytest.mark.parametrize("line", ["skip the soda", "leave out the fries please", "omit the chicken"])
def test_leaving_out_a_food_the_meal_has_not_says_what_the_meal_is(line: str) -> None:
    s = _said("kitchen", ("Deliver meal number one.", "~"))
    replies = s.say(line)
    assert replies[0].startswith("Meal number one has no ") and replies[0].endswith(
        "to leave out: it is the peaches, the cereal and the milk.")
    assert s.goals.pending(), "meal one goes on"


@pytest.mark.parametrize(("world", "line", "named", "one"), [
    ("office", "do 2 bunny hops", "do 2 bunny hops", "bunny hop"),
    ("building", "Could you do a little dance for me?", "do a little dance", "little dance"),
    ("blocks", "Perform a cartwheel.", "perform a cartwheel", "cartwheel"),
    ("tools", "can u do a backflip lol", "do a backflip", "backflip"),
    ("map", "Do some jumping jacks, please.", "do some jumping jacks", "jumping jack"),
])
def test_an_activity_it_has_no_word_for_is_named_with_how_to_teach_it(world: str, line: str, named: str,
                                                                      one: str) -> None:
    s = Session(world)
    assert s.say(line) == [f"I don't know how to {named}. You can teach me: say 'watch, this is a {one}', then the "
                           f"steps, then 'that's a {one}'."]
    assert not s.goals.pending()
