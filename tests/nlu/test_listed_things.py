"""Things listed with commas, or with 'both' before them: each put in turn, in the order said (issue 24)."""
import pytest

from nlu import understand
from repl.session import Session


@pytest.mark.parametrize("text", ["Put the peanut butter, the orange juice, the grapes, and the fries on the plate.",
                                  "put the peanut butter, the orange juice, the grapes and the fries on the plate please",
                                  "could you place the peanut butter, orange juice, grapes and fries on the plate"])
def test_a_list_with_commas_is_each_thing_put_in_turn(text):
    r = understand(text, Session("kitchen").lexicon)
    assert r.problem is None, r.problem
    assert [s.args[0].symbol for s in r.steps] == ["peanut_butter", "orange_juice", "grapes", "fries"]
    assert {s.args[-1].symbol for s in r.steps} == {"plate"}


@pytest.mark.parametrize("text", ["Put both the fries and the soda on the plate.", "put both of the fries and the soda on the plate",
                                  "Put all of the fries and the soda on the plate."])
def test_both_before_things_named_is_those_things(text):
    r = understand(text, Session("kitchen").lexicon)
    assert r.problem is None, r.problem
    assert [(s.args[0].symbol, s.args[-1].symbol) for s in r.steps] == [("fries", "plate"), ("soda", "plate")]


def test_the_whole_list_is_carried_out():
    s = Session("office")
    assert s.say("Put the blue block, and the red block, on the Alpha desk.")[0] == "OK."
    s.run_until_idle(200)
    assert {("on", "red_block", "alpha_desk"), ("on", "blue_block", "alpha_desk")} <= s.facts()


@pytest.mark.parametrize("text", ["done that's every and not skip put them let north metres tidy", "put all and",
                                  "both , and", "every", "all of the", "the two and three"])
def test_a_quantifier_with_nothing_after_it_is_a_reply_not_a_crash(text):
    r = understand(text, Session("office").lexicon)
    assert r.problem is not None or r.talk or r.resolved is not None or r.utterance is not None
