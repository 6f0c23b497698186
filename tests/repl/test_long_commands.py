"""Long commands as people say them (issue 24): joining words with fillers between them, "after" for "then",
places said alone one after another, "then on to", a thing's place said as a clause, stops on the way."""
from __future__ import annotations

import pytest

from tests.talking import talk


@pytest.mark.parametrize("world,line,facts", [
    ("blocks", "so uh first pick up the green box, and then, like, um, put it on the white table",
     {("on", "green_box", "white_table")}),
    ("office", "Take the red block, er, then, er, put it on the Beta desk please.", {("on", "red_block", "beta_desk")}),
    ("blocks", "grab the red box, then, um, put it on the blue table, and then, uh, pick up the green box",
     {("on", "red_box", "blue_table"), ("holding", "robot", "green_box")}),
    ("map", "Go to forest, after go to city.", {("at", "robot", "city")}),
    ("building", "Go to kitchen, after go to office, after to lounge.", {("in", "robot", "lounge")}),
    ("map", "First the farm. After that the bridge. And then the city, please.", {("at", "robot", "city")}),
    ("map", "farm first. then the city. then bridge", {("at", "robot", "bridge")}),
    ("map", "the forest, um, then the farm please", {("at", "robot", "farm")}),
    ("map", "Would you go to the farm and then on to the bridge?", {("at", "robot", "bridge")}),
    ("building", "Right, could you pop into the lab, then swing by the filing cabinet, and then come back out to the "
                 "end of the hallway?", {("at", "robot", "hallway_end")}),
])
def test_a_long_command_is_done_part_by_part(world: str, line: str, facts: set) -> None:
    s, replies = talk(world, line)
    assert replies[0] == "OK."
    assert facts <= s.facts()


@pytest.mark.parametrize("world,line,thing", [
    ("office", "Please, you would take the blue brick, it's on the Beta table.", "blue_block"),
    ("office", "pick up the red block it is on the alpha desk", "red_block"),
    ("tools", "grab the mallet, which is on the bench", "mallet"),
    ("blocks", "Could you fetch me the red box, dear?", "red_box"),
])
def test_where_a_thing_is_said_as_a_clause_is_where_it_is_taken_from(world: str, line: str, thing: str) -> None:
    s, replies = talk(world, line)
    assert replies[0] == "OK."
    assert ("holding", "robot", thing) in s.facts()


def test_a_put_of_two_things_with_a_lead_in_puts_each() -> None:
    s, replies = talk("blocks", "Could you put the red square block and the blue round block on the blue table?")
    assert replies[0] == "OK."
    assert {("on", "red_square_block", "blue_table"), ("on", "blue_round_block", "blue_table")} <= s.facts()
