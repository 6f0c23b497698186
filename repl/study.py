"""`doinstead study`: the paper's user study (§5) answered by the robot through the same session a person uses."""
from __future__ import annotations

import json
import tomllib
from dataclasses import dataclass
from typing import Any, Callable, Sequence
from importlib import resources

from rich.table import Table

from repl.session import Session
from repl.view import to_ansi

# The paper's figures: how often its 30 participants agreed with the normative answer (§5.2).
PAPER = {"blocks": 0.95, "tools": 0.99, "moves, absolute": 0.97, "moves, relative": 0.79}
PAPER_OVERALL = (997, 1080)
WORLDS = {"blocks": "blocks", "tools": "tools", "moves": "map"}
CORRECTION_DELAY = 1.5  # simulated seconds between the instruction and its correction in the moves task
LIMIT = 120.0


@dataclass(frozen=True)
class Question:
    task: str
    kind: str
    say: tuple[str, ...]
    answer: str

    @property
    def category(self) -> str:
        return self.task if self.task != "moves" else f"moves, {self.kind if self.kind != 'none' else 'no correction'}"


def load_questions() -> list[Question]:
    data = tomllib.loads(resources.files("repl").joinpath("study_questions.toml").read_text())
    return [Question(q["task"], q["kind"], tuple(q["say"]), q["answer"]) for q in data["question"]]


def converse(world: str, say: Sequence[str], wait: Callable[[Session, int], None]) -> tuple[Session, list[list[str]]]:
    """Say each utterance in a fresh world, `wait(session, i)` before the i-th after the first, then run
    until idle; the session and the replies to each utterance."""
    s = Session(world)
    replies: list[list[str]] = []
    for i, text in enumerate(say):
        if i:
            wait(s, i)
        replies.append(s.say(text))
    s.run_until_idle(LIMIT)
    return s, replies


def decision(s: Session, on_grid: bool) -> str:
    """The study's decision read off the world: the grid cell reached, or the object held."""
    if on_grid:
        cell = s.world.grid_position()
        return f"{cell[0]},{cell[1]}" if cell else "?"
    held = [f[2] for f in s.facts() if f[:2] == ("holding", "robot")]
    return held[0] if held else "nothing"


def decide(q: Question) -> tuple[str, list[str]]:
    """Run one question in a fresh world; the decision is read off the world state afterwards."""
    delay = CORRECTION_DELAY if q.task == "moves" else 0.0  # in moves the correction arrives mid-move
    s, replies = converse(WORLDS[q.task], q.say, lambda s, i: s.advance(delay))
    return decision(s, q.task == "moves"), [r for rs in replies for r in rs]


def run() -> dict[str, Any]:
    rows: list[dict[str, Any]] = []
    for q in load_questions():
        decision, replies = decide(q)
        rows.append({"task": q.task, "category": q.category, "say": list(q.say), "answer": q.answer,
                     "decision": decision, "agrees": decision == q.answer, "replies": replies})
    categories: dict[str, dict[str, Any]] = {}
    for r in rows:
        c = categories.setdefault(r["category"], {"questions": 0, "agree": 0, "paper_humans": PAPER.get(r["category"])})
        c["questions"] += 1
        c["agree"] += r["agrees"]
    for c in categories.values():
        c["agreement"] = c["agree"] / c["questions"]
    agree = sum(r["agrees"] for r in rows)
    return {
        "questions": rows,
        "categories": categories,
        "overall": {"agree": agree, "questions": len(rows), "agreement": agree / len(rows),
                    "paper_humans": PAPER_OVERALL[0] / PAPER_OVERALL[1]},
    }


def main(as_json: bool = False, verbose: bool = False) -> int:
    result = run()
    if as_json:
        print(json.dumps(result, indent=2))
    else:
        table = Table(title="doinstead study: agreement with the normative answer (paper §5)")
        for col in ("task", "questions", "doinstead", "paper's participants"):
            table.add_column(col, justify="left" if col == "task" else "right")
        for name, c in result["categories"].items():
            paper = f"{c['paper_humans']:.2f}" if c["paper_humans"] is not None else "—"
            table.add_row(name, str(c["questions"]), f"{c['agreement']:.2f}", paper)
        o = result["overall"]
        table.add_row("overall", str(o["questions"]), f"{o['agreement']:.2f} ({o['agree']}/{o['questions']})",
                      f"{o['paper_humans']:.2f} ({PAPER_OVERALL[0]}/{PAPER_OVERALL[1]})")
        print(to_ansi(table, color=False, width=100), end="")
        for r in result["questions"]:
            if verbose or not r["agrees"]:
                mark = "ok  " if r["agrees"] else "DIFF"
                print(f"{mark} {' / '.join(r['say'])} -> {r['decision']} (normative {r['answer']}) {r['replies']}")
    return 0 if result["overall"]["agree"] == result["overall"]["questions"] else 1
