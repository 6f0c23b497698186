"""The shape of repl/paraphrases.toml: enough items for every study question and scenario, every category used,
enough negatives, and checks that name real worlds, things and facts. Whether the robot passes them is not
asserted here (the parser is being rewritten); `doinstead study --paraphrases` reports that."""
from __future__ import annotations

import subprocess
import sys
from collections import Counter

import pytest

from repl import paraphrases
from repl.paraphrases import CATEGORIES, load, parse_fact, study_question
from repl.study import WORLDS, load_questions
from repl.world_language import FACT_VOCABULARY
from sim2d import list_worlds
from sim2d.world_file import load_world_spec

ITEMS, NEGATIVES = load()
SCENARIO_WORLDS = {1: "office", 2: "office", 3: "office", 4: "kitchen", 5: "kitchen"}


def _sources() -> list[str]:
    counts = Counter(q.task for q in load_questions())
    return [f"{t} {n}" for t in ("blocks", "tools", "moves") for n in range(1, counts[t] + 1)] + [
        f"scenario {n}" for n in SCENARIO_WORLDS]


def test_enough_items_and_negatives():
    assert len(ITEMS) >= 200
    assert len(NEGATIVES) >= 25


def test_at_least_five_rephrasings_of_every_study_question_and_scenario():
    per_source = Counter(it.source for it in ITEMS)
    assert len(_sources()) == 40
    short = {s: per_source[s] for s in _sources() if per_source[s] < 5}
    assert short == {}
    assert set(per_source) <= set(_sources())


def test_every_category_is_used():
    used = Counter(it.category for it in ITEMS)
    assert {c for c in CATEGORIES if used[c] == 0} == set()
    assert set(used) <= set(CATEGORIES)


def test_items_are_in_their_sources_world_with_its_answer():
    for it in ITEMS:
        assert it.world in list_worlds()
        task, n = it.source.split()
        if task == "scenario":
            assert it.world == SCENARIO_WORLDS[int(n)], it
            assert it.facts, it  # a scenario is checked on the facts
        else:
            q = study_question(it.source)
            assert it.world == WORLDS[task], it
            assert it.answer == q.answer, it


def test_utterances_are_not_copies_of_their_source():
    """A rephrasing says something the study question does not."""
    for it in ITEMS:
        if not it.source.startswith("scenario"):
            assert it.say != study_question(it.source).say, it


def test_checks_name_real_things():
    specs = {w: load_world_spec(w) for w in list_worlds()}
    for it in ITEMS + NEGATIVES:
        spec = specs[it.world]
        names = {p.name for p in spec.places} | {o.name for o in spec.objects} | {"robot"}
        for _negated, fact in it.facts:
            assert FACT_VOCABULARY.get(fact[0]) == len(fact) - 1, (it, fact)
            assert all(a in names or a.lstrip("-").isdigit() for a in fact[1:]), (it, fact)
        if it.answer is not None:
            if spec.grid is not None:
                x, y = it.answer.split(",")
                int(x), int(y)
            else:
                assert it.answer in names | {"nothing"}, it
        assert len(it.delays) == len(it.say) - 1


def test_moves_keep_the_studys_timing():
    for it in ITEMS + NEGATIVES:
        if it.world == "map":
            assert all(d == 1.5 for d in it.delays), it


def test_bad_entries_are_refused():
    good = '[[item]]\nsource = "blocks 1"\nworld = "blocks"\ncategory = "typo"\nsay = ["a", "b"]\nanswer = "x"\n'
    assert len(load(good)[0]) == 1
    for bad in (good.replace("blocks 1", "blocks 99"), good.replace('"typo"', '"spelling"'),
                good.replace('world = "blocks"', 'world = "moon"'), good.replace('answer = "x"', ""),
                good + "delays = [1, 2]\n", good + "colour = 1\n", good + 'delays = ["until later"]\n'):
        with pytest.raises(ValueError):
            load(bad)
    assert parse_fact("not (on soda plate)") == (True, ("on", "soda", "plate"))


def test_cli_accepts_paraphrases():
    out = subprocess.run([sys.executable, "-m", "repl", "study", "--help"], capture_output=True, text=True, check=True)
    assert "--paraphrases" in out.stdout
    assert callable(paraphrases.main)


def test_a_set_of_another_file_checks_what_the_robot_says_and_tallies_personas(tmp_path):
    """A set written blind in personas: an item passes only when its replies hold what it expects."""
    f = tmp_path / "set.toml"
    f.write_text('[[item]]\nworld = "office"\ncategory = "question"\npersona = "nurse"\n'
                 'say = ["go to the beta desk"]\nsays = ["no such words in any reply"]\n\n'
                 '[[item]]\nworld = "office"\ncategory = "command"\npersona = "engineer"\n'
                 'say = ["go to the beta desk"]\nfacts = ["(at robot beta_desk)"]\nnever_says = ["Sorry"]\n')
    result = paraphrases.run(f.read_text())
    assert [r["agrees"] for r in result["items"]] == [False, True]
    assert result["items"][0]["problems"] == ["never said 'no such words in any reply'"]
    assert result["personas"]["nurse"]["agree"] == 0 and result["personas"]["engineer"]["agree"] == 1
    assert paraphrases.main(str(tmp_path / "missing.toml")) == 2
