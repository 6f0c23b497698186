"""'them' read as each of the things just named, in turn (nlu/plural.py)."""
from nlu import Context, Lexicon, understand
from repl.world_language import entities
from sim2d import World


def _kitchen() -> Lexicon:
    return Lexicon(entities(World.from_name("kitchen").spec))


def test_them_is_each_thing_named_in_turn():
    r = understand("Pick up the fries and the soda and put them on the plate.", _kitchen(), Context())
    assert r.problem is None
    assert [(s.action, tuple(a.symbol for a in s.args)) for s in r.steps][1::2] == [
        (r.steps[1].action, ("fries", "plate")), (r.steps[3].action, ("soda", "plate"))]
    assert len(r.steps) == 4


def test_them_after_a_comma_and_then():
    r = understand("Take the grapes and the fries, then put them on the plate.", _kitchen(), Context())
    assert [a.symbol for s in r.steps for a in s.args if a.symbol != "plate"] == ["grapes", "grapes", "fries", "fries"]


def test_them_with_nothing_named_asks_which():
    r = understand("Put them on the plate.", _kitchen(), Context())
    assert r.problem is not None and "them" in r.problem.reply and r.problem.reply.endswith("line.")
