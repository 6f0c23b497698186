"""Corrections people make next (issue 24): a food of a meal left out, one part of a running task dropped, a
negative with nothing of it under way, a verb-less thing-and-place correction, a whole instruction with a reason
or a "wait there" after it, and an answer that picks a place by what is in it."""
from __future__ import annotations

import pytest

from repl.session import Session
from tests.talking import said_meanwhile, talk


@pytest.mark.parametrize("lines,kept,left", [
    (["Serve meal one.", "Skip the milk."], {"peaches", "cereal"}, {"milk"}),
    (["do meal one", "skip the peaches"], {"milk"}, {"peaches"}),
    (["Can you serve meal three please?", "oh and no fries, thanks"], {"chicken", "soda"}, {"fries"}),
    (["Serve meal two.", "Actually, no grapes, and no orange juice either."], {"peanut_butter"},
     {"grapes", "orange_juice"}),
    (["make meal three", "skip the soda this time"], {"chicken"}, {"soda"}),
    (["serve meal one without the milk"], {"peaches"}, {"milk"}),
    (["Serve meal one, but hold the milk, dear."], {"cereal"}, {"milk"}),
])
def test_a_food_left_out_of_a_meal_stays_in_its_bin(lines: list[str], kept: set, left: set) -> None:
    replies, facts = said_meanwhile("kitchen", lines, wait=3.0)
    assert replies[0] == "OK."
    assert all(("on", f, "plate") in facts for f in kept)
    assert all(("on", f, f"{f}_bin") in facts for f in left)


def test_the_meal_left_without_a_food_is_said_so() -> None:
    s = Session("kitchen")
    s.say("Serve meal two.")
    s.say("no grapes and no orange juice")
    assert [t.description for t in s.goals.pending()] == \
        ["deliver meal number two without the grapes or the orange juice"]


def test_dont_forget_the_milk_leaves_nothing_out() -> None:
    s = Session("kitchen")
    s.say("Serve meal one.")
    s.say("don't forget the milk")
    assert all("without" not in t.description for t in s.goals.pending())


@pytest.mark.parametrize("world,lines,facts,not_facts", [
    ("blocks", ["Could you put the red square block and the blue round block on the blue table?",
                "Actually, you know what, no need to move the blue one."],
     {("on", "red_square_block", "blue_table")}, {("on", "blue_round_block", "blue_table")}),
    ("map", ["Would you go to the farm and then on to the bridge?", "Oh, no need to go to the bridge, dear. The farm "
             "is enough."], {("at", "robot", "farm")}, set()),
])
def test_no_need_to_drops_the_part_it_names(world: str, lines: list[str], facts: set, not_facts: set) -> None:
    _, end = said_meanwhile(world, lines, wait=0.5)
    assert facts <= end and not (not_facts & end)


@pytest.mark.parametrize("world,line,says", [
    ("office", "Don't go to the Beta desk.", "go to the Beta desk"),
    ("office", "please don't pick up the red block", "pick up the red block"),
])
def test_a_negative_with_nothing_of_it_under_way_is_no_ok(world: str, line: str, says: str) -> None:
    s = Session(world)
    replies = s.say(line)
    assert not any(r.startswith("OK") for r in replies)
    assert says in replies[0]


@pytest.mark.parametrize("world,lines,facts", [
    ("office", ["Bring the red block to the Beta desk.", "No, I think the blue block to the Alpha desk."],
     {("on", "blue_block", "alpha_desk")}),
    ("office", ["go to the alpha desk", "no the red block to the beta desk"], {("on", "red_block", "beta_desk")}),
    ("office", ["Bring the red block to the Beta desk.", "No, I think the blue block to the Alpha desk.",
                "Sorry, what I said first was right."], {("on", "red_block", "beta_desk")}),
    ("kitchen", ["Let's do meal one today, okay?", "Oh hold on, no, serve meal three instead, my husband wants his "
                 "chicken"], {("on", "chicken", "plate"), ("on", "soda", "plate")}),
    ("kitchen", ["Serve meal two please.", "Oh no, serve meal one instead, my granddaughter loves peaches"],
     {("on", "peaches", "plate")}),
    ("office", ["Could you take the blue block over to the Alpha desk?", "Oh wait, no, just go to the Beta desk and "
                "wait there, don't touch anything"], {("at", "robot", "beta_desk"), ("handempty", "robot")}),
    ("kitchen", ["Put the milk on the plate.", "No, please you put the fries on the plate."], {("on", "fries", "plate")}),
    ("kitchen", ["Put the soda on the plate.", "No, you put the chicken on the plate please."],
     {("on", "chicken", "plate")}),
])
def test_a_correction_said_the_way_people_say_it(world: str, lines: list[str], facts: set) -> None:
    _, end = said_meanwhile(world, lines, wait=0.5)
    assert facts <= end


@pytest.mark.parametrize("answer,bin_", [
    ("The one with the peaches in it.", "peaches_bin"), ("the one with the milk", "milk_bin"),
    ("The bin that has the soda in it.", "soda_bin"), ("uh the one containing cereal please", "cereal_bin"),
    ("the one where the grapes are", "grapes_bin"),
])
def test_which_bin_is_answered_by_what_is_in_it(answer: str, bin_: str) -> None:
    s, replies = talk("kitchen", "Would you go over to the bin, please?", answer)
    assert replies[0].startswith("Which bin")
    assert ("at", "robot", bin_) in s.facts()
