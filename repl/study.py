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
        if self.task not in ("moves", "navigation"):
            return self.task
        return f"{self.task}, {self.kind if self.kind != 'none' else 'no correction'}"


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


def load_navigation() -> list[tuple[Question, float]]:
    """Our own navigation questions in the paper's style (building world), with their correction delays."""
    data = tomllib.loads(resources.files("repl").joinpath("navigation_questions.toml").read_text())
    return [(Question("navigation", q["kind"], tuple(q["say"]), q["answer"]), float(q.get("delay", 0.0)))
            for q in data["question"]]


# How close a pose must come to the normative one: metres, compass degrees.
POSE_TOLERANCE = (0.05, 2.0)


def decide_navigation(q: Question, delay: float) -> tuple[str, bool, list[str]]:
    """The pose reached (x, y, bearing), and whether it is the normative one within POSE_TOLERANCE."""
    s, replies = converse("building", q.say, lambda s, i: s.advance(delay))
    x, y, _ = s.world.robot_pose
    bearing = s.world.heading_degrees()
    said = [r for rs in replies for r in rs]
    if q.answer.startswith("at "):
        place = q.answer.removeprefix("at ")
        return f"at {place}" if s.holds(("at", "robot", place)) else f"{x:.2f},{y:.2f},{bearing:.0f}", \
            s.holds(("at", "robot", place)), said
    ax, ay, ab = (float(v) for v in q.answer.split(","))
    turn = abs((bearing - ab + 180) % 360 - 180)
    close = abs(x - ax) <= POSE_TOLERANCE[0] and abs(y - ay) <= POSE_TOLERANCE[0] and turn <= POSE_TOLERANCE[1]
    return f"{x:.2f},{y:.2f},{bearing:.0f}", close, said


def run() -> dict[str, Any]:
    rows: list[dict[str, Any]] = []
    for q in load_questions():
        decision, replies = decide(q)
        rows.append({"task": q.task, "category": q.category, "say": list(q.say), "answer": q.answer,
                     "decision": decision, "agrees": decision == q.answer, "replies": replies})
    paper = len(rows)
    for q, delay in load_navigation():
        decision, agrees, replies = decide_navigation(q, delay)
        rows.append({"task": q.task, "category": q.category, "say": list(q.say), "answer": q.answer,
                     "decision": decision, "agrees": agrees, "replies": replies})
    categories: dict[str, dict[str, Any]] = {}
    for r in rows:
        c = categories.setdefault(r["category"], {"questions": 0, "agree": 0, "paper_humans": PAPER.get(r["category"])})
        c["questions"] += 1
        c["agree"] += r["agrees"]
    for c in categories.values():
        c["agreement"] = c["agree"] / c["questions"]
    agree = sum(r["agrees"] for r in rows[:paper])
    nav = rows[paper:]
    return {
        "questions": rows,
        "categories": categories,
        # the paper's 35 questions; our navigation questions are reported beside them, not in this figure
        "overall": {"agree": agree, "questions": paper, "agreement": agree / paper,
                    "paper_humans": PAPER_OVERALL[0] / PAPER_OVERALL[1]},
        "navigation": {"agree": sum(r["agrees"] for r in nav), "questions": len(nav),
                       "agreement": sum(r["agrees"] for r in nav) / max(1, len(nav))},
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
        o, n = result["overall"], result["navigation"]
        table.add_row("overall (the paper's)", str(o["questions"]), f"{o['agreement']:.2f} ({o['agree']}/{o['questions']})",
                      f"{o['paper_humans']:.2f} ({PAPER_OVERALL[0]}/{PAPER_OVERALL[1]})")
        table.add_row("navigation (ours)", str(n["questions"]), f"{n['agreement']:.2f} ({n['agree']}/{n['questions']})", "—")
        print(to_ansi(table, color=False, width=100), end="")
        for r in result["questions"]:
            if verbose or not r["agrees"]:
                mark = "ok  " if r["agrees"] else "DIFF"
                print(f"{mark} {' / '.join(r['say'])} -> {r['decision']} (normative {r['answer']}) {r['replies']}")
    everything = result["overall"]["agree"] + result["navigation"]["agree"]
    return 0 if everything == result["overall"]["questions"] + result["navigation"]["questions"] else 1
