"""A store written by an older version with a lesson this one cannot apply (issue 23, item 6): named at start-up,
one line each on stderr; the session runs, exits as before, and the store keeps the lesson as it was."""
from __future__ import annotations

import json
import shutil
import subprocess

from test_cli import ROOT, doinstead

OLD = ROOT / "transcripts" / "office" / "stores" / "older_fetch_lesson.json"


def test_a_bad_lesson_is_one_line_at_start_up_and_the_exit_code_is_unchanged(tmp_path):
    store = tmp_path / "store.json"
    shutil.copyfile(OLD, store)
    out = doinstead("--store", str(store), stdin="Retrieve the blue block from the Beta desk.\n"
                                                "Forget how to approach something.\n")
    assert out.returncode == 0
    lines = [ln for ln in out.stderr.splitlines() if ln]
    assert lines == [f"doinstead: The store {store} has a lesson I cannot use, retrieveFrom(?x): it is named like "
                     "the built-in retrieveFrom, which takes 2 things, and it takes 1. I leave it out; the store keeps "
                     "it as it is."]
    assert "done: retrieve the blue block from the Beta desk" in out.stdout  # the built-in, as it was built
    saved = json.loads(store.read_text())
    assert saved["forgotten"] == ["approach"]  # it saved ...
    assert saved["scripts"] == json.loads(OLD.read_text())["scripts"]  # ... and left the lesson as it was


def test_a_store_of_good_lessons_says_nothing_at_start_up(tmp_path):
    store = tmp_path / "store.json"
    store.write_text(json.dumps({"version": 1, "scripts": "visit(?x):\n    goTo(?x)\n", "meals": {}}))
    out = doinstead("--store", str(store), stdin="Go to the Beta desk.\n")
    assert out.returncode == 0 and out.stderr == ""


def test_the_transcripts_of_old_stores_pass_and_leave_their_stores_alone():
    before = {p: p.read_bytes() for p in OLD.parent.iterdir()}
    run = subprocess.run([*doinstead_args(), "replay", *map(str, sorted(OLD.parent.parent.glob("store_*.transcript")))],
                         capture_output=True, text=True, cwd=ROOT, timeout=120)
    assert run.returncode == 0, run.stdout
    assert "2 passed, 0 failed" in run.stdout
    assert {p: p.read_bytes() for p in OLD.parent.iterdir()} == before


def test_a_start_up_line_that_differs_fails_the_replay(tmp_path):
    shutil.copyfile(OLD, tmp_path / "old.json")
    t = tmp_path / "t.transcript"
    t.write_text("# world: office\n# store: old.json\n< Nothing wrong.\n> Go to the Beta desk.\n")
    out = doinstead("replay", str(t))
    assert out.returncode == 1 and "start-up replies differ" in out.stdout
    assert "+< The store old.json has a lesson I cannot use, retrieveFrom(?x)" in out.stdout


def doinstead_args() -> list[str]:
    import sys

    return [sys.executable, "-m", "repl"]
