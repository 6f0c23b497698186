"""`doinstead study --lessons [FILE]`: lessons of verbs the robot has never heard, each taught through the
session, then used; a lesson counts as learnt when its use leaves the world as its expected facts say."""
from __future__ import annotations

import json
import tomllib
from collections import Counter, defaultdict
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any

from rich.table import Table

from repl.session import Session
from repl.view import to_ansi

STEP_LIMIT = 120.0  # simulated seconds each utterance may take to be carried out before the next is said
_KEYS = {"id", "world", "persona", "frame", "correction", "teach", "setup", "use", "expect", "expect_not"}


class LessonsError(ValueError):
    """A lessons file that cannot be read: the message names the file and, where it can, the lesson."""


@dataclass(frozen=True)
class Lesson:
    id: str
    world: str
    persona: str
    frame: str
    correction: bool
    teach: tuple[str, ...]
    setup: tuple[str, ...]
    use: tuple[str, ...]
    expect: tuple[tuple[str, ...], ...]
    expect_not: tuple[tuple[str, ...], ...]


@dataclass(frozen=True)
class Outcome:
    lesson: Lesson
    learnt: bool
    missing: tuple[str, ...]  # expected facts that do not hold, and facts that hold but should not
    replies: tuple[str, ...]


def _strings(raw: dict[str, Any], key: str, where: str) -> tuple[str, ...]:
    value = raw.get(key, [])
    if not isinstance(value, list) or not all(isinstance(v, str) for v in value):
        raise LessonsError(f"{where}: '{key}' must be a list of strings")
    return tuple(value)


def _lesson(raw: dict[str, Any], where: str) -> Lesson:
    unknown = set(raw) - _KEYS
    if unknown:
        raise LessonsError(f"{where}: unknown key '{sorted(unknown)[0]}' (keys: {', '.join(sorted(_KEYS))})")
    for key in ("id", "world", "teach", "use"):
        if key not in raw:
            raise LessonsError(f"{where}: '{key}' is missing")
    facts = {k: tuple(tuple(f.split()) for f in _strings(raw, k, where)) for k in ("expect", "expect_not")}
    return Lesson(str(raw["id"]), str(raw["world"]), str(raw.get("persona", "")), str(raw.get("frame", "")),
                  bool(raw.get("correction", False)), _strings(raw, "teach", where), _strings(raw, "setup", where),
                  _strings(raw, "use", where), facts["expect"], facts["expect_not"])


def load(path: Path | None = None) -> list[Lesson]:
    """The lessons of `path`, or the committed set (repl/lessons.toml)."""
    name = str(path) if path is not None else "repl/lessons.toml"
    try:
        text = path.read_text() if path is not None else resources.files("repl").joinpath("lessons.toml").read_text()
        data = tomllib.loads(text)
    except (OSError, UnicodeDecodeError) as err:
        raise LessonsError(f"{name}: cannot read it: {err}") from None
    except tomllib.TOMLDecodeError as err:
        raise LessonsError(f"{name}: {err}") from None
    lessons = data.get("lesson", [])
    if not isinstance(lessons, list) or not all(isinstance(x, dict) for x in lessons):
        raise LessonsError(f"{name}: expected [[lesson]] tables")
    return [_lesson(raw, f"{name}: lesson {k + 1} ({raw.get('id', '?')})") for k, raw in enumerate(lessons)]


def _say_all(session: Session, lines: tuple[str, ...], replies: list[str]) -> None:
    for line in lines:
        replies.extend(session.say(line))
        session.run_until_idle(STEP_LIMIT)


def try_lesson(lesson: Lesson) -> Outcome:
    """Teach, set up, use; then read the facts off the world."""
    session = Session(lesson.world)
    replies: list[str] = []
    _say_all(session, lesson.teach, replies)
    _say_all(session, lesson.setup, replies)
    _say_all(session, lesson.use, replies)
    facts = session.facts()
    missing = [" ".join(f) for f in lesson.expect if f not in facts]
    missing += ["not " + " ".join(f) for f in lesson.expect_not if f in facts]
    return Outcome(lesson, not missing, tuple(missing), tuple(replies))


def run(path: Path | None = None) -> dict[str, Any]:
    outcomes = [try_lesson(lesson) for lesson in load(path)]
    groups: dict[str, dict[str, Counter[str]]] = defaultdict(lambda: defaultdict(Counter))
    for o in outcomes:
        for by, value in (("world", o.lesson.world), ("frame", o.lesson.frame), ("persona", o.lesson.persona),
                          ("correction inside", "yes" if o.lesson.correction else "no")):
            groups[by][value]["items"] += 1
            groups[by][value]["learnt"] += o.learnt
    return {
        "lessons": len(outcomes),
        "learnt": sum(o.learnt for o in outcomes),
        "groups": {by: {k: dict(v) for k, v in sorted(values.items())} for by, values in groups.items()},
        "outcomes": [{"id": o.lesson.id, "learnt": o.learnt, "missing": list(o.missing), "replies": list(o.replies)}
                     for o in outcomes],
    }


def main(path: str | None = None, as_json: bool = False, verbose: bool = False) -> int:
    try:
        result = run(Path(path) if path else None)
    except LessonsError as err:
        print(f"doinstead study --lessons: {err}")
        return 2
    if as_json:
        print(json.dumps(result, indent=2, ensure_ascii=False))
        return 0
    table = Table(title="doinstead study --lessons: new verbs taught, then used")
    for col in ("by", "group", "lessons", "learnt"):
        table.add_column(col, justify="left" if col in ("by", "group") else "right")
    for by, values in result["groups"].items():
        for name, c in values.items():
            table.add_row(by, name or "—", str(c["items"]), f"{c['learnt'] / c['items']:.2f} ({c['learnt']})")
        table.add_section()
    table.add_row("overall", "", str(result["lessons"]),
                  f"{result['learnt'] / max(1, result['lessons']):.2f} ({result['learnt']})")
    print(to_ansi(table, color=False, width=100), end="")
    for o in result["outcomes"]:
        if verbose or not o["learnt"]:
            mark = "ok  " if o["learnt"] else "MISS"
            print(f"{mark} {o['id']}: {'; '.join(o['missing']) or 'as expected'} | {' / '.join(o['replies'][-4:])}")
    return 0
