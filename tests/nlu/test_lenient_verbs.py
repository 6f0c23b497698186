"""Every everyday verb and result word of a tool use, one row in sim2d/catalog.py, is understood as that tool use."""
from __future__ import annotations

import pytest

from nlu import understand
from repl.session import Session
from sim2d.catalog import TOOL_USES


@pytest.fixture(scope="module")
def tools():
    return Session("tools").lexicon


@pytest.mark.parametrize("use, verb", [(u, v) for u in TOOL_USES for v in u.other_verbs if " " not in v])
def test_each_other_verb_of_a_tool_use_is_that_use(tools, use, verb):
    r = understand(f"{verb} the bolt with the wrench", tools)  # parsed as the use (a wrench may be unfit for it)
    assert r.utterance is not None and r.utterance.instruction.action == use.action, r.problem


@pytest.mark.parametrize("use, word", [(u, w) for u in TOOL_USES for w in u.results])
def test_make_it_so_is_the_tool_use_that_leaves_it_so(tools, use, word):
    r = understand(f"make the bolt {word} with the wrench", tools)
    assert r.utterance is not None and r.utterance.instruction.action == use.action, r.problem
