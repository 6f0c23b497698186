"""A lesson's motion step in a form this version cannot carry out (issue 23, item 6), and one in its own form
(a number: turn(-180), drive(1.5)) kept through the store."""
from __future__ import annotations

from planner.lessons import unusable
from planner.scripts import Call, Script, parse_scripts


def test_a_turn_said_with_a_side_and_a_heading_that_is_none_are_left_out_with_why():
    bad = unusable({"spin": Script("spin", (), (Call("turn", ("right", "180")),)),
                    "peek": Script("peek", (), (Call("face", ("sideways",)),)),
                    "hop": Script("hop", (), (Call("move", ("north", "2")),))})
    assert bad["spin"] == "its step turn(right,180) takes 1 thing, not 2"
    assert bad["peek"] == "its step face(sideways) needs a compass heading where it has 'sideways'"
    assert "a grid direction" in bad["hop"]


def test_motion_steps_in_this_versions_forms_are_usable_and_read_back_from_the_store():
    text = "spin():\n    turn(-180)\n\nscoot():\n    drive(1.5)\n    face(north)\n\nhop():\n    move(up, 2)\n"
    scripts = parse_scripts(text)
    assert scripts["spin"].steps == (Call("turn", ("-180",)),)
    assert unusable(scripts) == {}
