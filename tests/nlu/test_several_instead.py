"""A correction that names several things ('Actually, both blocks.', 'No, the soda and the grapes.') is the
corrected instruction done with each of them, the running one undone as any correction's (issue 24)."""
import pytest

from repl.session import Session


@pytest.mark.parametrize("correction", ["Actually, both blocks.", "No, the red block and the blue block.",
                                        "sorry, I meant the blue block and the red block", "Wait, all the blocks."])
def test_a_correction_naming_several_things_puts_each(correction):
    s = Session("office")
    assert s.say("Put the red block on the Beta desk.") == ["OK."]
    s.run_until_idle(3)
    assert s.say(correction)[0] == "OK."
    s.run_until_idle(200)
    assert {("on", "red_block", "beta_desk"), ("on", "blue_block", "beta_desk")} <= s.facts()


def test_in_the_kitchen_the_running_food_is_put_back_and_both_named_are_put_on():
    s = Session("kitchen")
    assert s.say("Put the fries on the plate.") == ["OK."]
    s.run_until_idle(6)
    assert s.say("No, the soda and the grapes.")[0] == "OK."
    s.run_until_idle(200)
    facts = s.facts()
    assert {("on", "soda", "plate"), ("on", "grapes", "plate")} <= facts
    assert ("on", "fries", "plate") not in facts


def test_with_nothing_said_before_a_list_is_no_correction():
    s = Session("office")
    assert s.say("No, the red block and the blue block.")[0] != "OK."
