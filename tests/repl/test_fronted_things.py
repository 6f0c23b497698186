"""A thing said first and taken up by "it" ("Also cereal, put it on the plate.", "The red block, pick it up."),
and a part after a comma or a sentence's end opened by a word that fills no slot ("Also put ...", "Now pick up
..."): each is a step of its own, in any world (issue 24)."""
from __future__ import annotations

import pytest

from repl.session import Session


@pytest.mark.parametrize(("world", "line", "facts"), [
    ("kitchen", "Put grapes on the plate. Put milk on the plate. Also cereal, put it on the plate.",
     [("on", "grapes", "plate"), ("on", "milk", "plate"), ("on", "cereal", "plate")]),
    ("kitchen", "and the milk, put it on the plate too", [("on", "milk", "plate")]),
    ("office", "The red block, pick it up.", [("holding", "robot", "red_block")]),
    ("tools", "that hammer, grab it pls", [("holding", "robot", "hammer")]),
    ("blocks", "Blue box, move it to the white table.", [("on", "blue_box", "white_table")]),
    ("blocks", "The green box - could you put it on the white table?", [("on", "green_box", "white_table")]),
    ("office", "Pick up the red block. The blue block, put it on the Alpha desk.",
     [("on", "blue_block", "alpha_desk")]),
    ("kitchen", "Put grapes on the plate. Also put cereal on the plate.", [("on", "grapes", "plate"), ("on", "cereal", "plate")]),
    ("office", "Go to the Beta desk. Now pick up the blue block.", [("holding", "robot", "blue_block")]),
    ("office", "pick up the red block, please put it on the beta desk", [("on", "red_block", "beta_desk")]),
])
def test_every_step_said_is_done(world: str, line: str, facts: list[tuple[str, ...]]) -> None:
    s = Session(world)
    assert s.say(line)[0] == "OK."
    s.run_until_idle(180)
    assert all(f in s.facts() for f in facts), sorted(s.facts())


def test_a_line_of_leads_with_no_comma_is_read_at_once():
    """'and and and ...' once split between the leads and the phrase in exponentially many ways (the suite's
    hostile fuzz hung on it); now it is simply no fronted thing."""
    from nlu.fronted_things import fronted_said_plainly

    lexicon = Session("office").lexicon
    assert fronted_said_plainly("and " * 60 + "then", lexicon) is None
    assert fronted_said_plainly("so " * 60 + "the red block, pick it up", lexicon) == "so " * 60 + "pick the red block up"
