"""The paper's user study, answered through the session: every answer must be the normative one."""
from __future__ import annotations

import json
import subprocess
import sys

from repl.study import load_questions, run


def test_question_counts_match_the_paper():
    qs = load_questions()
    by_task = {t: [q for q in qs if q.task == t] for t in ("blocks", "tools", "moves")}
    assert [len(by_task[t]) for t in ("blocks", "tools", "moves")] == [14, 9, 12]
    assert sum(q.kind == "none" for q in by_task["tools"]) == 3
    assert [sum(q.kind == k for q in by_task["moves"]) for k in ("none", "relative", "absolute")] == [4, 4, 4]
    said = " ".join(" ".join(q.say) for q in by_task["blocks"]).lower()
    for term in ("no", "sorry", "i'm sorry", "wait", "excuse me", "oops", "i mean", "that is", "well", "actually", "i guess"):
        assert term in said


def test_every_decision_is_the_normative_one():
    result = run()
    wrong = [q for q in result["questions"] if not q["agrees"]]
    assert wrong == []
    assert result["overall"]["agreement"] == 1.0


def test_study_command_prints_json():
    out = subprocess.run([sys.executable, "-m", "repl", "study", "--json"], capture_output=True, text=True, check=True)
    data = json.loads(out.stdout)
    assert data["categories"]["moves, relative"]["paper_humans"] == 0.79
