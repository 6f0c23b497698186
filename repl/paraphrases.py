"""`doinstead study --paraphrases`: the study's questions and the paper's scenarios said in other words, and
things said mid-task that are not corrections, run through the session the way `doinstead study` runs them."""
from __future__ import annotations

import json
import re
import sys
import tomllib
from collections import Counter
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any, Union

from rich.table import Table

from repl import study
from repl.session import Session
from repl.transcript import norm_action
from repl.view import to_ansi
from repl.waiting import advance, parse_wait
from sim2d import list_worlds

CATEGORIES = ("request", "editing term", "contrast", "synonym", "number", "fragment", "no editing term", "typo",
              "sequence")
UNTIL_LIMIT = 60.0  # simulated seconds an "until ..." delay may wait before the next utterance is said anyway
_KEYS = {"source", "world", "category", "say", "delays", "answer", "facts", "actions", "started", "finished",
         "persona", "says", "never_says"}
_FACT = re.compile(r"^(not\s+)?\(\s*([a-z][a-z0-9_-]*)((?:\s+[a-z0-9_-]+)*)\s*\)$")
_UNTIL = re.compile(r"^until\s+(idle|doing|done)(?:\s+(\S.*))?$")
_SOURCE = re.compile(r"^(blocks|tools|moves|scenario) ([0-9]+)$")

Wait = Union[float, str, tuple[Union[float, str], ...]]


@dataclass(frozen=True)
class Item:
    table: str  # "item" (a paraphrase that must come out like its source) or "negative" (not a correction)
    number: int  # 1-based, within its table
    source: str | None
    world: str
    category: str
    say: tuple[str, ...]
    delays: tuple[Wait, ...]
    answer: str | None
    facts: tuple[tuple[bool, tuple[str, ...]], ...]  # (negated, fact)
    actions: tuple[str, ...] | None  # every action started, in order
    started: tuple[str, ...]  # actions that must be among those started, in order
    finished: tuple[str, ...] | None  # every action that finished, in order
    persona: str | None = None  # who says it (a set written blind in personas is tallied by them)
    says: tuple[str, ...] = ()  # each must be in some reply (case aside): an answer to a question, a named refusal
    never_says: tuple[str, ...] = ()  # none may be in a reply to the last utterance: "OK." where nothing is taken

    @property
    def group(self) -> str:
        """The study task (as `doinstead study` names it) or the scenario the item rephrases."""
        if self.source is None:
            return "negatives" if self.table == "negative" else self.world
        m = _SOURCE.match(self.source)
        assert m is not None
        if m[1] == "scenario":
            return self.source
        return study_question(self.source).category


def parse_fact(text: str) -> tuple[bool, tuple[str, ...]]:
    m = _FACT.match(text.strip())
    if m is None:
        raise ValueError(f"not a fact: {text!r} (want '(pred arg ...)' or 'not (pred arg ...)')")
    return bool(m[1]), (m[2], *m[3].split())


def _wait(value: Any, where: str) -> Wait:
    if isinstance(value, bool) or not isinstance(value, (int, float, str, list)):
        raise ValueError(f"{where}: a delay is seconds, 'until ...' or a list of those, not {value!r}")
    if isinstance(value, list):
        return tuple(_wait(v, where) for v in value)  # type: ignore[misc]
    if isinstance(value, str):
        m = _UNTIL.match(value.strip())
        if m is None or (m[1] == "idle") != (m[2] is None):
            raise ValueError(f"{where}: bad delay {value!r} (want 'until idle', 'until doing A(x)', 'until done A(x)')")
        return value.strip()
    if value < 0:
        raise ValueError(f"{where}: a negative delay")
    return float(value)


def study_question(source: str) -> study.Question:
    """The study question a source such as "blocks 3" names (the third blocks question in study_questions.toml)."""
    m = _SOURCE.match(source)
    if m is None or m[1] == "scenario":
        raise ValueError(f"not a study question: {source!r}")
    qs = [q for q in study.load_questions() if q.task == m[1]]
    n = int(m[2])
    if not 1 <= n <= len(qs):
        raise ValueError(f"{source!r}: the study has {len(qs)} {m[1]} questions")
    return qs[n - 1]


def _item(table: str, number: int, d: dict[str, Any]) -> Item:
    where = f"paraphrases.toml: [[{table}]] {number}"
    extra = set(d) - _KEYS
    if extra:
        raise ValueError(f"{where}: unknown key(s) {sorted(extra)}")
    if table == "item" and "source" in d:
        source = d.get("source")
        m = _SOURCE.match(source) if isinstance(source, str) else None
        if m is None or (m[1] == "scenario" and not 1 <= int(m[2]) <= 5):
            raise ValueError(f"{where}: source must be 'blocks N', 'tools N', 'moves N' or 'scenario 1'..'scenario 5'")
        if m[1] != "scenario":
            study_question(source)
        if d.get("category") not in CATEGORIES:
            raise ValueError(f"{where}: category must be one of {CATEGORIES}")
    elif "source" in d:
        raise ValueError(f"{where}: a negative rephrases nothing: no source")
    elif table == "item" and not d.get("facts") and not d.get("says") and not d.get("answer"):
        raise ValueError(f"{where}: an item without a source checks facts, says or answer")
    if not isinstance(d.get("category"), str) or not d["category"]:
        raise ValueError(f"{where}: no category")
    if d.get("world") not in list_worlds():
        raise ValueError(f"{where}: unknown world {d.get('world')!r}")
    say = d.get("say")
    if not isinstance(say, list) or not say or not all(isinstance(s, str) and s.strip() for s in say):
        raise ValueError(f"{where}: say must be a non-empty list of utterances")
    if "delays" in d:
        if not isinstance(d["delays"], list) or len(d["delays"]) != len(say) - 1:
            raise ValueError(f"{where}: delays needs one entry per utterance after the first ({len(say) - 1})")
        delays = tuple(_wait(v, where) for v in d["delays"])
    else:  # as in the study: on the map the correction arrives mid-move
        delays = (study.CORRECTION_DELAY if d["world"] == study.WORLDS["moves"] else 0.0,) * (len(say) - 1)
    answer = d.get("answer")
    if answer is not None and not isinstance(answer, str):
        raise ValueError(f"{where}: answer is a string")
    try:
        facts = tuple(parse_fact(f) for f in d.get("facts", []))
    except ValueError as err:
        raise ValueError(f"{where}: {err}") from None
    lists = {}
    for key in ("says", "never_says"):
        v = d.get(key, [])
        if not isinstance(v, list) or not all(isinstance(a, str) and a for a in v):
            raise ValueError(f"{where}: {key} is a list of words a reply must (or must not) contain")
    if d.get("persona") is not None and not isinstance(d["persona"], str):
        raise ValueError(f"{where}: persona is a string")
    for key in ("actions", "started", "finished"):
        v = d.get(key)
        if v is not None and (not isinstance(v, list) or not all(isinstance(a, str) for a in v)):
            raise ValueError(f"{where}: {key} is a list of actions such as 'goTo(alpha_desk)'")
        lists[key] = None if v is None else tuple(v)
    if answer is None and not facts and lists["actions"] is None and lists["finished"] is None and not d.get("says"):
        raise ValueError(f"{where}: nothing to check: give answer, facts, actions, finished or says")
    return Item(table, number, d.get("source"), d["world"], d["category"], tuple(say), delays, answer, facts,
                lists["actions"], lists["started"] or (), lists["finished"], d.get("persona"),
                tuple(d.get("says", [])), tuple(d.get("never_says", [])))


def _subsequence(wanted: tuple[str, ...], seen: list[str]) -> bool:
    it = iter(norm_action(a) for a in seen)
    return all(norm_action(w) in it for w in wanted)


def load(text: str | None = None) -> tuple[list[Item], list[Item]]:
    """The paraphrase items and the negatives of repl/paraphrases.toml (or of `text`, another set's file)."""
    if text is None:
        text = resources.files("repl").joinpath("paraphrases.toml").read_text()
    data = tomllib.loads(text)
    extra = set(data) - {"item", "negative"}
    if extra:
        raise ValueError(f"paraphrases.toml: unknown table(s) {sorted(extra)}")
    items = [_item("item", i, d) for i, d in enumerate(data.get("item", []), 1)]
    negatives = [_item("negative", i, d) for i, d in enumerate(data.get("negative", []), 1)]
    return items, negatives


# -- running -------------------------------------------------------------------------------------------
def _until(s: Session, spec: str) -> str | None:
    """Step until the condition of an "until ..." delay holds; None when it did, else why not."""
    why = advance(s, parse_wait(spec), UNTIL_LIMIT)
    return None if why is None else f"{spec}: {why}"


def _delay(s: Session, wait: Wait, missed: list[str]) -> None:
    if isinstance(wait, tuple):
        for w in wait:
            _delay(s, w, missed)
    elif isinstance(wait, str):
        if (why := _until(s, wait)) is not None:
            missed.append(why)
    else:
        s.advance(wait)


def _fact_text(negated: bool, fact: tuple[str, ...]) -> str:
    return f"{'not ' if negated else ''}({' '.join(fact)})"


def check(item: Item) -> dict[str, Any]:
    """Run one item in a fresh world and compare the world afterwards with what it expects."""
    missed: list[str] = []
    last = [0]  # where the log stood when the last utterance was said: never_says is about what it got

    def wait(s: Session, i: int) -> None:
        _delay(s, item.delays[i - 1], missed)
        last[0] = len(s.log)

    try:
        s, replies = study.converse(item.world, item.say, wait)
    except Exception as err:  # a bug in the robot is this item's failure, not the end of the whole run
        return _row(item, "crash", [f"crashed: {type(err).__name__}: {err}".rstrip(": ")], missed, [], [])
    problems: list[str] = []
    decision = study.decision(s, s.world.spec.grid is not None)
    if item.answer is not None and decision != item.answer:
        problems.append(f"decided {decision}, not {item.answer}")
    facts = s.facts()
    for negated, fact in item.facts:
        if (fact in facts) == negated:
            problems.append(f"{_fact_text(negated, fact)} does not hold")
    started = [e.text for e in s.log if e.kind == "started"]
    if (item.actions is not None and [norm_action(a) for a in started] != [norm_action(a) for a in item.actions]) or (
            not _subsequence(item.started, started)):
        problems.append(f"started {' → '.join(started) or 'nothing'}")
    finished = [e.text for e in s.log if e.kind == "finished"]
    if item.finished is not None and [norm_action(a) for a in finished] != [norm_action(a) for a in item.finished]:
        problems.append(f"finished {' → '.join(finished) or 'nothing'}")
    # what it said at any time, a picture's report as it is taken too; and what it said to the last utterance
    said = [e.text for e in s.log if e.kind == "reply"]
    said_last = [e.text for e in s.log[last[0]:] if e.kind == "reply"]
    for words in item.says:
        if not any(words.lower() in x.lower() for x in said):
            problems.append(f"never said {words!r}")
    for words in item.never_says:
        if any(words in x for x in said_last):
            problems.append(f"said {words!r} to {item.say[-1]!r}")
    if not s.idle() and s.waiting_on() is None:  # halted on a question it asked is waiting, as for piped input
        problems.append(f"still busy after {study.LIMIT:g}s")
    return _row(item, decision, problems, missed, replies, started)


def _row(item: Item, decision: str, problems: list[str], missed: list[str], replies: list[list[str]],
         started: list[str]) -> dict[str, Any]:
    return {
        "table": item.table, "number": item.number, "source": item.source, "group": item.group,
        "world": item.world, "category": item.category, "persona": item.persona or "—", "say": list(item.say),
        "expected": {"answer": item.answer, "facts": [_fact_text(n, f) for n, f in item.facts],
                     "actions": None if item.actions is None else list(item.actions),
                     "started": list(item.started), "finished": None if item.finished is None else list(item.finished)},
        "decision": decision, "agrees": not problems, "problems": problems, "delays_missed": missed,
        "replies": replies, "started": started,
    }


def _tally(rows: list[dict[str, Any]], key: str) -> dict[str, dict[str, Any]]:
    out: dict[str, dict[str, Any]] = {}
    for r in rows:
        c = out.setdefault(r[key], {"items": 0, "agree": 0})
        c["items"] += 1
        c["agree"] += r["agrees"]
    for c in out.values():
        c["agreement"] = c["agree"] / c["items"]
    return out


def _pattern(reply: str) -> str:
    """A reply with the words it quotes or cannot do blanked out, so the same kind of failure counts once."""
    reply = re.sub(r'"[^"]*"', '"…"', reply)
    reply = re.sub(r"(?<![A-Za-z])'[^']*'", "'…'", reply)  # not the apostrophe of "don't"
    return re.sub(r"^(I don't know how to) \S+?\.$", r"\1 ….", reply)


def run(text: str | None = None) -> dict[str, Any]:
    items, negatives = load(text)
    rows = [check(it) for it in items]
    neg_rows = [check(it) for it in negatives]
    categories = _tally(rows, "category")
    ordered = {c: categories[c] for c in CATEGORIES if c in categories}
    ordered.update({c: v for c, v in sorted(categories.items()) if c not in ordered})
    groups = _tally(rows, "group")
    for name, g in groups.items():
        g["paper_humans"] = study.PAPER.get(name)
    failing = [r for r in rows + neg_rows if not r["agrees"]]
    # What the robot said where it went wrong: the commonest kinds of failure, with examples.
    said: Counter[str] = Counter()
    examples: dict[str, Counter[str]] = {}
    for r in failing:
        for x in (x for rs in r["replies"] for x in rs if x != "OK."):
            said[_pattern(x)] += 1
            examples.setdefault(_pattern(x), Counter())[x] += 1
    agree = sum(r["agrees"] for r in rows)
    neg_pass = sum(r["agrees"] for r in neg_rows)
    return {
        "items": rows,
        "negatives": neg_rows,
        "categories": ordered,
        "groups": groups,
        "negative_categories": _tally(neg_rows, "category"),
        "personas": _tally(rows + neg_rows, "persona"),
        "paraphrases": {"agree": agree, "items": len(rows), "agreement": agree / len(rows) if rows else 1.0},
        "negatives_summary": {"pass": neg_pass, "items": len(neg_rows),
                              "agreement": neg_pass / len(neg_rows) if neg_rows else 1.0},
        "overall": {"agree": agree + neg_pass, "items": len(rows) + len(neg_rows),
                    "agreement": (agree + neg_pass) / max(1, len(rows) + len(neg_rows))},
        "failure_replies": [{"reply": k, "count": n, "examples": [e for e, _ in examples[k].most_common(4)]}
                            for k, n in said.most_common()],
    }


def main(path: str | None = None, as_json: bool = False, verbose: bool = False) -> int:
    if path is not None:
        try:
            text = Path(path).read_text(encoding="utf-8")
        except OSError as err:
            print(f"doinstead study: cannot read {path}: {err.strerror or err}", file=sys.stderr)
            return 2
    try:
        result = run(None if path is None else text)
    except (ValueError, tomllib.TOMLDecodeError) as err:
        print(f"doinstead study: {path or 'paraphrases.toml'}: {err}", file=sys.stderr)
        return 2
    if as_json:
        print(json.dumps(result, indent=2, ensure_ascii=False))
    else:
        table = Table(title="doinstead study --paraphrases: agreement with the normative answer")
        for col in ("phenomenon / study task", "items", "doinstead", "paper's participants"):
            table.add_column(col, justify="left" if col.startswith("phen") else "right")
        for name, c in result["categories"].items():
            table.add_row(name, str(c["items"]), f"{c['agreement']:.2f}", "—")
        table.add_section()
        for name, g in result["groups"].items():
            paper = f"{g['paper_humans']:.2f}" if g["paper_humans"] is not None else "—"
            table.add_row(name, str(g["items"]), f"{g['agreement']:.2f}", paper)
        if len(result["personas"]) > 1:
            table.add_section()
            for name, c in result["personas"].items():
                table.add_row(f"persona: {name}", str(c["items"]), f"{c['agreement']:.2f}", "—")
        table.add_section()
        p, n, o = result["paraphrases"], result["negatives_summary"], result["overall"]
        table.add_row("paraphrases", str(p["items"]), f"{p['agreement']:.2f} ({p['agree']}/{p['items']})",
                      f"{study.PAPER_OVERALL[0] / study.PAPER_OVERALL[1]:.2f} (study)")
        table.add_row("negatives (not corrections)", str(n["items"]), f"{n['agreement']:.2f} ({n['pass']}/{n['items']})",
                      "—")
        table.add_row("overall", str(o["items"]), f"{o['agreement']:.2f} ({o['agree']}/{o['items']})", "—")
        print(to_ansi(table, color=False, width=100), end="")
        for r in result["items"] + result["negatives"]:
            if verbose or not r["agrees"]:
                mark = "ok  " if r["agrees"] else "DIFF"
                where = r["source"] or "negative"
                said = [x for rs in r["replies"] for x in rs]
                print(f"{mark} [{r['category']}; {where}] {' / '.join(r['say'])} -> "
                      f"{'; '.join(r['problems'] + r['delays_missed']) or r['decision']} {said}")
        if result["failure_replies"]:
            print("commonest replies where it went wrong:")
            for f in result["failure_replies"][:10]:
                shown = "" if f["examples"] == [f["reply"]] else f"  e.g. {' | '.join(f['examples'])}"
                print(f"  {f['count']:4d}  {f['reply']}{shown}")
    everything = result["overall"]
    return 0 if everything["agree"] == everything["items"] else 1
