"""A world label, kind or synonym made of the robot's own words ("no", "stop", "wait", "actually") could never be
reached: saying it steers the robot. It is refused at its line, naming the word; the table of those words is
sim2d/catalog.py's, and nlu's editing, cancel, resume and stop words are that very table.

Before: a blue block labelled "stop" loaded; "Pick up the stop." then stopped the robot instead."""
from __future__ import annotations

import pytest
from test_world_file_errors import BASE
from world_text import line_of

from nlu import words as W
from nlu.lexicon import Lexicon
from sim2d import catalog
from sim2d.world_file import WorldError, parse_world


def _with(old: str, new: str) -> str:
    assert old in BASE
    return BASE.replace(old, new, 1)


CASES = [  # (the world text, the line's start, the word named)
    (_with('name = "blue_block"', 'name = "blue_block"\nlabel = "stop"'), 'label = "stop"', "stop"),
    (_with('name = "blue_block"', 'name = "blue_block"\nlabel = "No"'), 'label = "No"', "no"),
    (_with('name = "red_block"', 'name = "red_block"\nlabel = "actually soda"'), 'label = "actually soda"', "actually"),
    (_with('label = "Beta desk"', 'label = "Wait desk"'), 'label = "Wait desk"', "wait"),
    (_with('label = "Beta desk"', 'label = "never mind desk"'), 'label = "never mind desk"', "never mind"),
    (_with('label = "Beta desk"', 'label = "Proceed desk"'), 'label = "Proceed desk"', "proceed"),
    (_with('kind = "block"', 'kind = "halt"'), 'kind = "halt"', "halt"),
    (BASE + '\n[synonyms]\ndesk = ["bench", "instead"]\n', 'desk = ["bench", "instead"]', "instead"),
]


@pytest.mark.parametrize("text,line,word", CASES)
def test_a_name_made_of_the_robots_own_words_is_refused_at_its_line(text, line, word):
    with pytest.raises(WorldError) as err:
        parse_world(text, "own.toml")
    assert err.value.line == line_of(text, line), str(err.value)
    assert repr(word) in str(err.value), str(err.value)


def test_names_near_the_own_words_still_load():
    text = _with('name = "blue_block"', 'name = "blue_block"\nlabel = "Stopwatch"')
    text = text.replace('label = "Beta desk"', 'label = "Nowak desk"')
    spec = parse_world(text, "near.toml")
    assert {o.label for o in spec.objects} >= {"Stopwatch"}


def test_nlus_own_words_are_the_catalogs_table():
    assert W.EDITING_TERMS is catalog.EDITING_TERMS and W.CANCEL_TERMS is catalog.CANCEL_TERMS
    assert W.RESUME_WORDS is catalog.RESUME_WORDS and W.INSTEAD == catalog.INSTEAD
    stops = {v for v, (terminal, _) in W.VERBS.items() if terminal == "V_STOP"}
    assert stops == set(catalog.STOP_VERBS)


def test_every_own_word_is_read_by_the_lexicon_as_steering_the_robot():
    """Each own word or phrase is tagged by nlu as one token of its own kind, never a thing's name."""
    lex = Lexicon([])
    for phrase in catalog.OWN_WORDS:
        kinds = [t.kind for t in lex.tag(phrase)]
        assert kinds and "UNKNOWN" not in kinds and not {"NAME", "NOUN"} & set(kinds), (phrase, kinds)
