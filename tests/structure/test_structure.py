"""The code's shape, as .ci/sizes.py and .ci/imports.py measure it: sizes within limits, imports in one direction."""
from __future__ import annotations

import importlib.util
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]


def _script(name: str):
    spec = importlib.util.spec_from_file_location(f"ci_{name}", ROOT / ".ci" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up while the class is made
    spec.loader.exec_module(module)
    return module


sizes = _script("sizes")
imports = _script("imports")


def _run(name: str, *args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, str(ROOT / ".ci" / f"{name}.py"), *args], capture_output=True,
                          text=True, timeout=120)


def _tree(root: Path, files: dict[str, str]) -> Path:
    for path, text in files.items():
        (root / path).parent.mkdir(parents=True, exist_ok=True)
        (root / path).write_text(textwrap.dedent(text))
    return root


# --- the scripts measure what they say (on small made-up trees) ---

def test_sizes_names_a_long_function_and_a_long_module(tmp_path):
    long_body = "".join(f"    x{i} = {i}\n" for i in range(60))
    _tree(tmp_path, {
        "nlu/__init__.py": "",
        "nlu/big.py": "class C:\n    def method(self):\n" + long_body.replace("    ", "        ") + "\n" * 400,
        "planner/small.py": "def f():\n" + long_body[: -len("    x59 = 59\n")],
        "tests/test_huge.py": "def test():\n" + long_body * 10,
    })
    out = _run("sizes", "--root", str(tmp_path))
    assert out.returncode == 1
    assert "modules: 3" in out.stdout  # tests/ is not product code
    assert "nlu/big.py 462" in out.stdout and "nlu/big.py:C.method 61" in out.stdout
    assert "planner/small.py:f" not in out.stdout  # 60 lines is within the limit


def test_sizes_passes_a_tree_within_the_limits(tmp_path):
    _tree(tmp_path, {"repl/a.py": "def f():\n    return 1\n", "sim2d/b.py": "X = 1\n"})
    out = _run("sizes", "--root", str(tmp_path))
    assert out.returncode == 0 and "functions over 60 lines: 0" in out.stdout


def test_imports_finds_a_circle_hidden_in_a_type_only_import_and_a_function(tmp_path):
    _tree(tmp_path, {
        "sim2d/__init__.py": "",
        "sim2d/world.py": "from .body import Body\n",
        "sim2d/body.py": """
            from typing import TYPE_CHECKING
            if TYPE_CHECKING:
                from sim2d.world import World
            """,
        "nlu/__init__.py": "",
        "nlu/a.py": "def f():\n    from nlu import b\n",
        "nlu/b.py": "import nlu.a\n",
    })
    out = _run("imports", "--root", str(tmp_path))
    assert out.returncode == 1
    assert "import circles: 2" in out.stdout
    assert "sim2d.body, sim2d.world" in out.stdout and "nlu.a, nlu.b" in out.stdout


def test_imports_finds_a_layer_importing_one_above_it(tmp_path):
    _tree(tmp_path, {
        "repl/__init__.py": "", "repl/session.py": "X = 1\n",
        "planner/__init__.py": "", "planner/store.py": "def f():\n    from repl.session import X\n",
        "nlu/__init__.py": "", "nlu/words.py": "import planner.store\nfrom sim2d.catalog import X\n",
        "nlu/lexicon.py": "from sim2d.world import World\n",
        "sim2d/__init__.py": "", "sim2d/catalog.py": "X = 1\n", "sim2d/world.py": "World = 1\n",
    })
    out = _run("imports", "--root", str(tmp_path))
    assert out.returncode == 1
    assert "planner.store:2 -> repl.session" in out.stdout and "nlu.words:1 -> planner.store" in out.stdout
    assert "nlu.lexicon:1 -> sim2d.world" in out.stdout  # understanding reads no world ...
    assert "-> sim2d.catalog" not in out.stdout  # ... but may read the vocabulary every layer shares


# --- the repository itself ---

def test_the_median_module_is_short():
    assert sizes.measure().median <= sizes.MAX_MEDIAN


def test_no_module_is_over_400_lines():
    assert [(m.path, m.lines) for m in sizes.measure().long_modules] == []


def test_no_function_is_over_60_lines():
    assert [(f.path, f.name, f.lines) for f in sizes.measure().long_functions] == []


def test_the_sizes_script_passes():
    out = _run("sizes")
    assert out.returncode == 0, out.stdout


def test_no_import_circle():
    assert imports.circles(imports.import_graph()) == []


def test_no_layer_imports_one_above_it():
    assert imports.layer_breaches(imports.import_graph()) == []


def test_the_imports_script_passes():
    out = _run("imports")
    assert out.returncode == 0, out.stdout


# --- pieces split apart still read one table each ---

def test_the_speech_grammar_is_tuned_by_its_own_tables(monkeypatch):
    """The lark rules are converted in repl/speech/jsgf_rules.py, but weighed by grammar.py's tables: a
    weight changed there is heard in the grammar made."""
    from nlu.lexicon import Lexicon
    from repl.speech import grammar as G

    lexicon = Lexicon([])
    before = G.build(lexicon).jsgf
    monkeypatch.setitem(G.ALTERNATIVE_WEIGHTS, "teaching", 0.123)
    monkeypatch.setattr(G, "MAX_REPEAT", 3)
    after = G.build(lexicon).jsgf
    assert "/0.123/" not in before and "/0.123/" in after
    repeat = f"<NULL> | /{G.REPEAT_WEIGHT:g}/"  # each time more a repeated part may be said
    assert after.count(repeat) > before.count(repeat) > 0


def test_names_imported_from_the_split_modules_are_where_they_were():
    from planner.store import LOCK_TIMEOUT, MAX_BYTES, VERSION, Store, StoreError  # noqa: F401
    from repl.app import EventPrinter, _tick, feed_speech, handle, run_plain, say_heard_in, start_listening  # noqa: F401
    from repl.speech.engines import Heard, PocketsphinxEngine, VoskEngine, make_engine, shared_engine  # noqa: F401
    from repl.speech.engines import vosk_model_dir  # noqa: F401

    assert issubclass(StoreError, OSError) and LOCK_TIMEOUT > 0
