"""On a grid map the compass words are the grid's steps (sim2d/catalog.py's GridStep): north is up (+y), east right."""
from __future__ import annotations

import pytest

from nlu import understand
from repl.session import Session
from sim2d.catalog import GRID_STEPS


@pytest.fixture(scope="module")
def lexicon():
    return Session("map").lexicon


@pytest.mark.parametrize("step", GRID_STEPS, ids=[s.compass for s in GRID_STEPS])
def test_each_grid_steps_compass_word_moves_that_way(lexicon, step):
    for text in (f"Go {step.compass} two squares.", f"Two steps {step.compass}.", f"head {step.compass}"):
        r = understand(text, lexicon)
        assert r.problem is None, text
        assert r.resolved.action == "move" and r.resolved.args[0].symbol == step.word, text


def test_compass_moves_in_a_sequence_and_by_squares(lexicon):
    r = understand("Go one square north, then two east.", lexicon)
    assert [(i.args[0].symbol, i.args[1].symbol) for i in r.steps] == [("up", "1"), ("right", "2")]


def test_a_world_steered_by_compass_still_reads_north_as_a_heading():
    r = understand("Go north two metres.", Session("building").lexicon)
    assert r.problem is None and r.resolved.action == "driveHeading"
