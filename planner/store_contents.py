"""What a store file holds, read and checked entry by entry; a file that cannot be read is moved aside."""
from __future__ import annotations

import json
import os
import stat
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path

from planner.scripts import Script, ScriptError, parse_scripts
from sim2d.catalog import BELT_PRIMITIVES, MOTION_PRIMITIVES
from sim2d.files import Refused, TooBig, read_bytes

VERSION = 1
MAX_BYTES = 64 * 1024 * 1024  # far beyond what teaching makes (8 MB is 60,000 scripts); bigger is not a store


class StoreError(OSError):
    """A store that cannot be used or saved to: not a file, or unreadable and impossible to move aside.
    Its str is a phrase to end a sentence with: 'the store PATH is a directory, not a file'."""


class Unusable(Exception):
    """A file at the store's path that is not a store we can read (its str says why): it is moved aside."""


@dataclass
class Contents:
    """What a store file held, as far as it could be used."""

    scripts: dict[str, Script] = field(default_factory=dict)
    meals: dict[str, tuple[str, ...]] = field(default_factory=dict)
    forgotten: set[str] = field(default_factory=set)
    text: str | None = None  # the scripts as written: an unchanged store is not parsed again on save
    script_notes: list[str] = field(default_factory=list)  # the entries left out, each named
    other_notes: list[str] = field(default_factory=list)
    # Lessons that read well but cannot be applied (planner/lessons.py says why): left out of use, and written
    # back as they are, so that a later version (or a world that has what they need) can read them.
    kept: dict[str, str] = field(default_factory=dict)  # name -> the script's text
    lesson_notes: list[str] = field(default_factory=list)  # "retrieveFrom(?x): why"

    @property
    def left_out(self) -> list[str]:
        return self.script_notes + self.other_notes


# -- reading ---------------------------------------------------------------------------------------
def take(path: Path, base: Contents | None) -> tuple[Contents, str | None]:
    """What the store file at path holds, for open and save alike (under the lock). A file that cannot be
    read is moved aside: the result is then empty and the note says where it went. Raises StoreError when
    something is in the way that must be left alone (a directory, say) or cannot be moved."""
    try:
        return _read(path, base), None
    except Unusable as err:
        aside = aside_name(path)
        try:
            os.rename(path, aside)
        except OSError as move:
            raise StoreError(f"the store {path} could not be read ({err}), nor moved aside ({move.strerror})") from None
        return Contents(), f"The store {path} could not be read ({err}); it was moved to {aside} and I start afresh."


def _read(path: Path, base: Contents | None) -> Contents:
    """The store at path: empty if there is none. Raises Unusable for a file that is not a store it can
    read, StoreError for what is not a file or cannot be reached."""
    try:
        raw = read_bytes(path, MAX_BYTES)  # non-blocking and bounded: a named pipe put there is refused at once
    except FileNotFoundError:
        return Contents()
    except TooBig as err:
        raise Unusable(f"it {err}") from None
    except Refused as err:
        raise StoreError(f"the store {path} {err}") from None
    except OSError as err:
        try:
            regular = stat.S_ISREG(os.stat(path).st_mode)
        except OSError:  # the folder cannot be searched, or a part of the path is not a folder
            raise StoreError(f"the store {path} cannot be opened ({err.strerror})") from None
        if regular:  # a file it may not read (or that fails as read, EIO), in a folder it may change
            raise Unusable(err.strerror) from None
        raise StoreError(f"the store {path} cannot be opened ({err.strerror})") from None
    try:
        data = json.loads(raw.decode("utf-8"))
    except UnicodeDecodeError:
        raise Unusable("it is not text") from None
    except RecursionError:
        raise Unusable("its brackets are nested too deeply") from None
    except ValueError as err:  # json.JSONDecodeError, and a number too long to convert
        raise Unusable(str(err)) from None
    return _contents(data, base)


def _contents(data: object, base: Contents | None) -> Contents:
    """A store's JSON checked field by field: what has the wrong type is left out, with a note naming it."""
    if not isinstance(data, dict) or type(data.get("version")) is not int or data["version"] != VERSION:
        raise Unusable(f"not a version {VERSION} doinstead store")
    out = Contents()
    text = data.get("scripts", "")
    if not isinstance(text, str):
        out.other_notes.append(f"'scripts' (not text but {_show(text)})")
    elif base is not None and base.text is not None and text == base.text:  # unchanged since last read
        out.scripts, out.text, out.script_notes = dict(base.scripts), text, list(base.script_notes)
        out.kept, out.lesson_notes = dict(base.kept), list(base.lesson_notes)
    else:
        out.scripts, out.script_notes = _read_scripts(text)
        out.kept, out.lesson_notes = _set_aside_unusable(out.scripts)
        out.text = text
    meals = data.get("meals", {})
    if not isinstance(meals, dict):
        out.other_notes.append(f"'meals' (not a table of meals but {_show(meals)})")
    else:
        for number, foods in meals.items():
            if isinstance(foods, list) and foods and all(isinstance(f, str) and f for f in foods):
                out.meals[number] = tuple(foods)
            else:
                out.other_notes.append(f"meal {_show(number)} (not a list of foods but {_show(foods)})")
    forgotten = data.get("forgotten", [])
    if not isinstance(forgotten, list):
        out.other_notes.append(f"'forgotten' (not a list of script names but {_show(forgotten)})")
    else:
        for name in forgotten:
            if isinstance(name, str):
                out.forgotten.add(name)
            else:
                out.other_notes.append(f"{_show(name)} in 'forgotten' (not a script name)")
    return out


def _read_scripts(text: str) -> tuple[dict[str, Script], list[str]]:
    """The scripts in a store's text, without those that are malformed or named like a primitive (a script
    would hide the primitive): each of those is left out with a note."""
    notes: list[str] = []
    try:
        scripts = parse_scripts(text, "scripts")
    except ScriptError:  # read them one by one to keep all but the bad ones
        scripts = {}
        for first_line, chunk in _chunks(text):
            try:
                found = parse_scripts(chunk, "scripts", first_line)
            except ScriptError as err:
                notes.append(f"{_named(chunk)} ({err})")
                continue
            for name, script in found.items():
                if name in scripts:
                    notes.append(f"script {_short(name)} (scripts:{first_line}: defined twice)")
                else:
                    scripts[name] = script
    primitives = _primitive_names()
    for name in [n for n in scripts if n in primitives]:
        del scripts[name]
        notes.append(f"script {name} (it is named like the primitive {name}, which it would hide)")
    return scripts, notes


def _set_aside_unusable(scripts: dict[str, Script]) -> tuple[dict[str, str], list[str]]:
    """The lessons that cannot be applied, taken out of `scripts`: their text (to be written back as it is) and
    a note for each, naming it and saying why."""
    from planner.lessons import unusable

    kept: dict[str, str] = {}
    notes: list[str] = []
    for name, why in unusable(scripts).items():
        script = scripts.pop(name)
        kept[name] = script.render()
        notes.append(f"{script.name}({', '.join(script.params)}): {why}")
    return kept, notes


def _chunks(text: str) -> Iterator[tuple[int, str]]:
    """The text cut before every line that looks like a script head (it ends in ':'), with the number of
    each piece's first line: one bad script is then one bad piece."""
    lines = text.split("\n")
    start = 0
    for i, line in enumerate(lines):
        if i > start and line.split("#", 1)[0].rstrip(" \t\r").endswith(":"):
            yield start + 1, "\n".join(lines[start:i])
            start = i
    yield start + 1, "\n".join(lines[start:])


def _named(chunk: str) -> str:
    """What a piece of the scripts is called in a message: 'script NAME', from its first line."""
    for line in chunk.split("\n"):
        line = line.split("#", 1)[0].strip()
        if line:
            name = line.split("(", 1)[0].strip()
            return f"script {_short(name)}" if name else "a script"
    return "a script"


@cache
def _primitive_names() -> frozenset[str]:
    """Every primitive the robot has: the planner's, and the motions the simulator carries out as they are
    (the catalog's; tests/structure/test_catalog.py checks they are the simulator's primitives)."""
    from planner.library import PRIMITIVES, VARIANTS

    return frozenset(PRIMITIVES) | frozenset(VARIANTS) | frozenset(MOTION_PRIMITIVES) | frozenset(BELT_PRIMITIVES)


def _show(value: object) -> str:
    """A value from the file as a message shows it: short."""
    if isinstance(value, dict):
        return "a table"
    if isinstance(value, list):
        return "a list"
    return _short(json.dumps(value, ensure_ascii=False))


def _short(text: str) -> str:
    return text if len(text) <= 40 else text[:37] + "..."


def aside_name(path: Path) -> Path:
    """A name beside the store that nothing has yet: store.json.corrupt-20250101-120000 (then -2, -3 ...)."""
    stem = f"{path.name}.corrupt-{time.strftime('%Y%m%d-%H%M%S')}"
    aside, n = path.with_name(stem), 1
    while os.path.lexists(aside):
        n += 1
        aside = path.with_name(f"{stem}-{n}")
    return aside
