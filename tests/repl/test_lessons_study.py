"""`doinstead study --lessons FILE`: a lesson counts as learnt only when its use leaves the expected facts."""
from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from repl.lessons_study import LessonsError, load, run

ROOT = Path(__file__).resolve().parents[2]

_LESSON = '''
[[lesson]]
id = "office-retrieve-01"
world = "office"
persona = "tester"
frame = "I will teach you how to"
teach = ["I will teach you how to retrieve the red block from the Alpha desk.", "Go to the Alpha desk.",
         "Pick up the red block.", "That is how you retrieve the red block from the Alpha desk."]
use = ["Retrieve the blue block from the Beta desk."]
expect = ["holding robot blue_block"]
expect_not = ["on blue_block beta_desk"]
'''


def test_a_lesson_used_with_other_arguments_counts_only_when_the_facts_say_so(tmp_path):
    wrong = _LESSON.replace('id = "office-retrieve-01"', 'id = "wrong"').replace(
        'expect = ["holding robot blue_block"]', 'expect = ["holding robot red_block"]')
    path = tmp_path / "lessons.toml"
    path.write_text(_LESSON + wrong)
    result = run(path)
    assert (result["lessons"], result["learnt"]) == (2, 1)
    missed = next(o for o in result["outcomes"] if o["id"] == "wrong")
    assert missed["missing"] == ["holding robot red_block"]
    assert result["groups"]["world"]["office"] == {"items": 2, "learnt": 1}


def test_a_malformed_lessons_file_is_named_and_exits_2(tmp_path):
    path = tmp_path / "bad.toml"
    path.write_text('[[lesson]]\nid = "x"\nworld = "office"\nteach = "not a list"\nuse = []\n')
    try:
        load(path)
    except LessonsError as err:
        assert "lesson 1 (x): 'teach' must be a list of strings" in str(err)
    else:
        raise AssertionError("a bad lessons file was read")
    out = subprocess.run([sys.executable, "-m", "repl", "study", "--lessons", str(path)], capture_output=True,
                         text=True, cwd=ROOT, timeout=60)
    assert out.returncode == 2 and "bad.toml" in out.stdout
    out = subprocess.run([sys.executable, "-m", "repl", "study", "--lessons", str(tmp_path / "none.toml")],
                         capture_output=True, text=True, cwd=ROOT, timeout=60)
    assert out.returncode == 2 and "cannot read it" in out.stdout
