"""One table per concept (sim2d/catalog.py): a tool use added in one row is understood, planned, described and
listened for; number words, headings and editing kinds are each defined once and read back the same."""
from __future__ import annotations

import ast
import io
import json
import os
import re
import subprocess
import sys
import textwrap
import tokenize
from importlib import resources
from pathlib import Path

import pytest

from nlu import words as W
from nlu.numbers import as_digits
from repl.speech import grammar as G
from sim2d import catalog as C

ROOT = Path(__file__).resolve().parents[2]

# Loads the catalog by its path before anything else of the project, so the row added here is in the table
# every layer derives from when it is imported (as if it had been written in sim2d/catalog.py), then adds a
# tool use: scrubbing a pot with a brush.
_WITH_SCRUBBING = textwrap.dedent("""
    import importlib.util, json, sys
    spec = importlib.util.spec_from_file_location("sim2d.catalog", sys.argv[1])
    catalog = importlib.util.module_from_spec(spec)
    sys.modules["sim2d.catalog"] = catalog
    spec.loader.exec_module(catalog)
    catalog.TOOL_USES += (catalog.ToolUse("scrubWith", "scrub", "scrubbing", "scrubbed",
                                          other_verbs=("scour", "rub down"), heard_verbs=("scour",)),)
    import sim2d
    sim2d.catalog = catalog
""")

_LAYERS = _WITH_SCRUBBING + textwrap.dedent("""
    import re
    from nlu import Entity, Lexicon, understand
    from planner.actions import bind
    from planner.domain import Domain
    from planner.library import GOAL_PHRASES, GOALS, schemas_for
    from planner.strips import Goal, plan
    from repl.speech import grammar as G
    from repl.world_language import FACT_VOCABULARY

    things = [Entity("sink", "sink", "location", (), (), "the sink"),
              Entity("pot", "pot", "workpiece", (), ("black",), "the black pot"),
              Entity("brush", "brush", "tool", (), (), "the brush", affords=("scrubWith",)),
              Entity("hammer", "hammer", "tool", (), (), "the hammer", affords=("hitWith",))]
    lexicon = Lexicon(things)
    out = {"read": {}, "replies": {}}
    for text in ("Scrub the pot with the brush.", "Scour the black pot with the brush.",
                 "Could you rub down the pot with the brush?", "Use the brush to scrub the pot."):
        out["read"][text] = str(understand(text, lexicon).resolved)
    for text in ("Hit the pot with the brush.", "Scrub the pot with the hammer.", "Scrub the pot."):
        r = understand(text, lexicon)
        out["replies"][text] = r.problem.reply if r.problem else str(r.resolved)
    ins = understand("Scrub the pot with the brush.", lexicon).resolved
    params, templates = GOALS[ins.action]
    binding = {p: a.symbol for p, a in zip(params, ins.args)}
    goal = Goal(frozenset(f for t in templates for f in bind(t, binding)))
    objects = {"place": ["sink"], "object": ["pot", "brush", "hammer"], "tool": ["brush", "hammer"],
               "workpiece": ["pot"]}
    domain = Domain.of(schemas_for(["goTo", "graspObject", "placeObject", "hitWith", "scrubWith"]), objects)
    state = frozenset({("on", "pot", "sink"), ("on", "brush", "sink"), ("on", "hammer", "sink"),
                       ("handempty", "robot")})
    steps = plan(state, goal, domain.ground(state, goal))
    out["goal"] = sorted(" ".join(f) for f in goal.holds)
    out["plan"] = [str(s) for s in steps] if steps is not None else None
    out["undoable"] = [s.reversible for s in steps or ()]
    out["described"] = GOAL_PHRASES[ins.action].format("the black pot", "the brush")
    out["facts"] = FACT_VOCABULARY.get("scrubbed")
    heard = G.build(lexicon, grid=False)
    out["tool_verbs_heard"] = re.search(r"<T_V_TOOL> = ([^;]*);", heard.jsgf).group(1).split(" | ")
    out["words"] = heard.words
    print(json.dumps(out))
""")


def _run(script: str, *args: str) -> dict:
    done = subprocess.run([sys.executable, "-c", script, str(ROOT / "sim2d" / "catalog.py"), *args],
                          capture_output=True, text=True, cwd=ROOT, env={**os.environ, "PYTHONPATH": str(ROOT)},
                          timeout=120)
    assert done.returncode == 0, done.stderr
    return json.loads(done.stdout.strip().splitlines()[-1])


@pytest.fixture(scope="module")
def scrubbing() -> dict:
    """What each layer makes of the tool use added in the catalog alone."""
    return _run(_LAYERS)


def test_a_new_tool_use_is_understood(scrubbing):
    assert scrubbing["read"] == {
        "Scrub the pot with the brush.": "scrubWith(pot,brush)",
        "Scour the black pot with the brush.": "scrubWith(pot,brush)",
        "Could you rub down the pot with the brush?": "scrubWith(pot,brush)",
        "Use the brush to scrub the pot.": "scrubWith(pot,brush)",
    }
    # what the world says of its tools is said with the new use's verb and gerund
    assert scrubbing["replies"] == {
        "Hit the pot with the brush.": "The brush is not for hitting; I can scrub with it.",
        "Scrub the pot with the hammer.": "The hammer is not for scrubbing; I can hit with it.",
        "Scrub the pot.": "What should I use?",
    }


def test_a_new_tool_use_is_planned_and_described(scrubbing):
    assert scrubbing["goal"] == ["holding robot brush", "scrubbed pot brush"]
    assert scrubbing["plan"] == ["goTo(sink)", "graspObject(brush)", "scrubWith(pot,brush)"]
    assert scrubbing["undoable"][-1] is False  # what a tool did cannot be undone
    assert scrubbing["described"] == "scrub the black pot with the brush"
    assert scrubbing["facts"] == 2  # ("scrubbed", workpiece, tool) is a fact the world reads off


def test_a_new_tool_use_is_listened_for(scrubbing):
    heard = scrubbing["tool_verbs_heard"]
    assert "scrub" in heard and "scour" in heard  # its verb and the other verb common enough to be heard
    assert "rub" not in heard and "rub down" not in " ".join(heard)  # understood when typed only
    assert {"turn", "hit", "tighten", "loosen", "tap"} <= set(heard)  # the old ones still are
    assert "scrub" in scrubbing["words"]


_CARRIED_OUT = _WITH_SCRUBBING + textwrap.dedent("""
    from repl.session import Session
    s = Session(sys.argv[2])
    said = s.say("Scrub the pot with the brush.")
    done = s.run_until_idle(60)
    print(json.dumps({"said": said, "done": done, "scrubbed": s.holds(("scrubbed", "pot", "brush"))}))
""")

_SINK_WORLD = """
name = "sink"
description = "A sink with a pot and the brush to scrub it."
[robot]
x = 0.0
y = 0.0
heading = 90
[[place]]
name = "bench"
label = "sink"
kind = "sink"
x = 0.0
y = 1.5
width = 2.4
depth = 0.8
zone = { x = 0.0, y = 0.6, radius = 0.15 }
[[object]]
name = "pot"
kind = "pot"
type = "workpiece"
colour = "black"
size = 0.1
on = "bench"
x = 0.0
y = 1.2
[[object]]
name = "brush"
kind = "brush"
type = "tool"
affords = ["scrub"]
size = 0.1
on = "bench"
x = -0.2
y = 1.2
"""


def test_a_new_tool_use_is_carried_out(tmp_path):
    world = tmp_path / "sink.toml"
    world.write_text(_SINK_WORLD)
    out = _run(_CARRIED_OUT, str(world))
    assert out["said"] == ["OK."]
    assert out["done"] and out["scrubbed"]


# Words only the catalog may spell out as a string; the files that still hold their own tables until the sim2d
# split is merged and wired to it are listed apart.
_ONLY_IN_CATALOG = {
    *(u.action for u in C.TOOL_USES), *(u.gerund for u in C.TOOL_USES), *(u.past for u in C.TOOL_USES if u.past != u.verb),
    *(v for u in C.TOOL_USES for v in u.verbs if v not in ("turn", "hit")),  # "turn" is a motion, "hit" a fact too
    *(w for h in C.HEADINGS for w in (h.word, *h.spoken)),
    *C.ONES[2:], *C.TENS.values(), *C.SCALES,
}
_NOT_YET_WIRED: set[str] = set()


def _strings(path: Path) -> list[tuple[int, str]]:
    out = []
    for tok in tokenize.generate_tokens(io.StringIO(path.read_text()).readline):
        if tok.type == tokenize.STRING:
            try:
                value = ast.literal_eval(tok.string)
            except (ValueError, SyntaxError):  # an f-string
                continue
            if isinstance(value, str):
                out.append((tok.start[0], value))
    return out


def test_each_word_of_a_table_is_written_in_the_catalog_only():
    found = []
    for path in sorted(p for layer in ("nlu", "planner", "sim2d", "repl") for p in (ROOT / layer).rglob("*.py")):
        name = path.relative_to(ROOT).as_posix()
        if name == "sim2d/catalog.py" or name in _NOT_YET_WIRED:
            continue
        found += [f"{name}:{line}: {value!r}" for line, value in _strings(path) if value in _ONLY_IN_CATALOG]
    assert not found, "spelled out again outside sim2d/catalog.py:\n" + "\n".join(found)


def test_the_catalog_is_a_leaf():
    tree = ast.parse((ROOT / "sim2d" / "catalog.py").read_text())
    imported = {a.name.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.Import) for a in n.names}
    imported |= {n.module.split(".")[0] for n in ast.walk(tree) if isinstance(n, ast.ImportFrom) and n.module}
    assert imported <= {"__future__", "dataclasses"}, imported


@pytest.mark.parametrize("n", [n for n in range(0, 101) if n != 1])
def test_number_words_are_read_back_as_they_are_written(n):
    # "one" alone stays a word: it is also the anaphor ("the red one")
    said = C.number_in_words(n)
    assert as_digits(said.split())[0] == [str(n)]
    assert G.spoken((str(n),)) == tuple(said.split())  # and listened for in the same words


def test_small_numbers_are_written_back_in_the_words_they_are_read_from():
    for n in range(1, C.SMALL_NUMBER_LIMIT + 1):
        word = C.small_number(n)
        assert W.NUMBERS[word] == n and word == C.number_in_words(n)
    assert C.small_number(12) == "12" and C.small_number("3") == "three"
    assert set(C.NUMBER_WORDS) >= set(W.NUMBERS)


def test_headings_are_one_table():
    assert C.COMPASS_WORDS == ("north", "northeast", "east", "southeast", "south", "southwest", "west", "northwest")
    assert [C.BEARINGS[w] for w in C.COMPASS_WORDS] == list(range(0, 360, 45))  # clockwise, 45 degrees apart
    assert W.COMPASS["north west"] == W.COMPASS["northwest"] == 315
    assert {w for w, kind in W.MOTION_WORDS.items() if kind == "COMPASS"} == set(C.HEADING_WORDS)


def test_grid_directions_are_one_table():
    # the grid's own words and, on a grid, the compass words for its steps (north is up), all from GRID_STEPS
    assert {w for w, kind in W.FUNCTION_WORDS.items() if kind in ("DIRECTION", "UP", "DOWN")} == set(C.GRID_WORDS)
    assert set(C.GRID_WORDS.values()) == set(C.DIRECTIONS)
    assert sum(abs(dx) + abs(dy) for dx, dy in C.DIRECTIONS.values()) == len(C.DIRECTIONS)  # one cell each
    assert {(dx, dy) for dx, dy in C.DIRECTIONS.values()} == {(0, 1), (0, -1), (-1, 0), (1, 0)}


def test_every_tool_use_has_its_verbs_schema_goal_and_phrase():
    from planner.library import GOAL_PHRASES, GOALS, PRIMITIVES
    from repl.world_language import FACT_VOCABULARY

    for use in C.TOOL_USES:
        assert all(W.VERBS[v] == ("V_TOOL", use.action) for v in use.verbs)
        assert PRIMITIVES[use.action].add == (use.goal_fact,) and not PRIMITIVES[use.action].reversible
        assert use.goal_fact in GOALS[use.action][1]
        assert GOAL_PHRASES[use.action].startswith(use.verb + " ")
        assert FACT_VOCABULARY[use.past] == 2
    assert {a for _, a in W.VERBS.values() if a.endswith("With")} == {u.action for u in C.TOOL_USES}


def test_every_motion_has_its_goal_phrase():
    from planner.library import GOAL_PHRASES

    assert all(GOAL_PHRASES[m.action] == m.goal_phrase for m in C.MOTIONS)
    assert set(C.RELATIVE_MOTIONS) < set(C.MOTION_ACTIONS)


def test_the_editing_kinds_are_the_grammars():
    lark = resources.files("nlu").joinpath("grammar.lark").read_text()
    declared = {w for line in lark.splitlines() if line.startswith("%declare") for w in line.split()[1:]}
    assert set(W.EDITING_KINDS) - {"SAID"} <= declared  # "I said ..." is taken out by the repair, before parsing
    edit_rule = re.search(r"^\?edit: (.*)$", lark, re.M).group(1)
    assert set(edit_rule.split(" | ")) == set(W.EDIT_KINDS)  # what `edits` may be made of
    assert set(W.editing_kinds("term")) == {"EDIT", *W.OWN_TERMINAL.values()}


def test_the_grid_words_planning_writes_and_the_relative_actions_are_the_catalogs():
    from nlu.semantics import Instruction
    from planner.tasking import _AXES

    assert [[C.DIRECTIONS[w] for w in axis] for axis in _AXES] == [[(1, 0), (-1, 0)], [(0, 1), (0, -1)]]
    actions = {*C.MOTION_ACTIONS, C.GRID_MOVE, "goTo", "deliver"}
    assert {a for a in actions if Instruction(a, ()).relative} == {C.GRID_MOVE, *C.RELATIVE_MOTIONS}


def test_the_simulator_carries_out_exactly_the_primitives_the_planner_and_the_catalog_name():
    # A script step is checked against these names when a store is read (planner/store_contents.py), without
    # the simulator: they must be the simulator's primitives, no more and no fewer.
    from planner.library import PRIMITIVES as PLANNED, VARIANTS
    from sim2d.primitives import PRIMITIVES as SIMULATED

    assert set(SIMULATED) == (set(PLANNED) | set(VARIANTS) | set(C.MOTION_PRIMITIVES) | set(C.BELT_PRIMITIVES))
