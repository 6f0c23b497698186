"""Negative commands said as people say them: what not to do, named by its verb or by a thing alone, alone or
followed by what to do instead; a bare "wait, don't" drops the instruction. And what must not be read so."""
from __future__ import annotations

import pytest

from talking import said_meanwhile as _after


@pytest.mark.parametrize("then", ["skip the plant", "forget the plant", "forget about the plant please",
                                  "oh, don't bother with the plant", "nah, no need for the plant",
                                  "Don't worry about the potted plant."])
def test_a_thing_alone_drops_the_part_that_has_it(then):
    replies, facts = _after("building", ["Go to the lab and then to the plant.", then], 2.0)
    assert replies == ["OK, I won't go to the potted plant."]
    assert ("at", "robot", "lab") in facts and ("at", "robot", "plant") not in facts


@pytest.mark.parametrize("then", ["skip the grapes please", "drop the grapes", "dont do the grapes"])
def test_a_food_of_a_list_is_left_out(then):
    replies, facts = _after("kitchen", ["put the chicken and the grapes on the plate", then])
    assert replies == ["OK, I won't put the grapes on the plate."]
    assert ("on", "chicken", "plate") in facts and ("on", "grapes", "grapes_bin") in facts


@pytest.mark.parametrize("then", ["Oh no, don't pick it up, just go to the desk.",
                                  "do not pick up the red block, only go to the desk",
                                  "No no. Don't grab it. Just go to the desk please."])
def test_what_not_to_do_and_what_is_kept(then):
    replies, facts = _after("office", ["Go to the Alpha desk and pick up the red block.", then], 1.5)
    assert replies == ["OK, I won't pick up the red block."]
    assert ("at", "robot", "alpha_desk") in facts and ("on", "red_block", "alpha_desk") in facts


@pytest.mark.parametrize("then", ["No, do not use the socket. Use the wrench.", "don't use the socket, use the wrench",
                                  "Please don't use socket - use wrench instead."])
def test_what_not_to_use_and_what_instead_is_one_correction(then):
    replies, facts = _after("tools", ["Please tighten the bolt with the socket.", then])
    assert replies == ["OK."]
    assert ("tightened", "bolt", "wrench") in facts and ("tightened", "bolt", "socket") not in facts


def test_what_not_to_move_and_what_to_move_instead():
    replies, facts = _after("office", ["put the red block on the beta desk",
                                       "Negative. Don't move the red block, move the blue block to the Alpha desk instead."])
    assert replies == ["OK."]
    assert ("on", "blue_block", "alpha_desk") in facts and ("on", "red_block", "alpha_desk") in facts


def test_not_to_move_the_thing_of_an_errand_drops_the_errand():
    replies, facts = _after("office", ["Take the blue block from the Beta desk to the Alpha desk.",
                                       "Negative, don't move the blue block. Move the red block to the Beta desk instead."], 2.0)
    assert replies[0] == "OK."
    assert ("on", "blue_block", "beta_desk") in facts and ("on", "red_block", "beta_desk") in facts


@pytest.mark.parametrize("then", ["wait dont", "no, don't!", "hold on, don't do it"])
def test_a_bare_dont_drops_the_instruction(then):
    replies, facts = _after("office", ["Put the blue block on the Alpha desk.", then])
    assert replies[0].startswith("OK")
    assert ("on", "blue_block", "alpha_desk") not in facts


def test_a_negative_command_on_the_map_with_what_is_kept_said_as_a_comment():
    replies, facts = _after("map", ["go to the farm then the bridge", "Oh, no need to go to the bridge, dear. The farm is enough."], 1.5)
    assert replies[0] == "OK, I won't go to the bridge."
    assert ("at", "robot", "farm") in facts and ("at", "robot", "bridge") not in facts


@pytest.mark.parametrize("world,first,then,fact", [
    # a thing that no part has: not a negative command of the task
    ("building", "Go to the lab.", "skip the plant", ("at", "robot", "lab")),
    # "don't skip the X", "don't forget the X" drop nothing
    ("building", "Go to the lab and then to the plant.", "and don't skip the plant", None),
    ("kitchen", "put the chicken and the grapes on the plate", "don't forget the grapes", None),
    # what the task keeps, said "just": no negation
    ("office", "Go to the Alpha desk.", "just go to the Alpha desk", ("at", "robot", "alpha_desk")),
])
def test_not_negative_commands(world, first, then, fact):
    replies, facts = _after(world, [first, then])
    assert not any("won't" in r for r in replies)
    assert fact is None or fact in facts
