"""The per-user store of taught scripts and meals.

Sessions may share it: a save takes a lock and merges this session's changes (what it taught, what it
forgot) into what is on disk, so one session never loses another's lessons. A save is atomic. A store
that cannot be used never stops start-up: a file that cannot be read is moved aside, anything else is
left alone and ignored, and one message says so; an entry of the wrong kind is left out, by name.
"""
from __future__ import annotations

import fcntl
import json
import os
import shutil
import stat
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from functools import cache
from pathlib import Path

from planner.scripts import Script, ScriptError, parse_scripts

VERSION = 1
MAX_BYTES = 64 * 1024 * 1024  # far beyond what teaching makes (8 MB is 60,000 scripts); bigger is not a store
LOCK_TIMEOUT = 10.0  # seconds a save waits for another session's save before giving up (with a message)
_NOTES_SHOWN = 6  # the entries a message names; the rest are counted


class StoreError(OSError):
    """A store that cannot be used or saved to: not a file, or unreadable and impossible to move aside.
    Its str is a phrase to end a sentence with: 'the store PATH is a directory, not a file'."""


class _Unusable(Exception):
    """A file at the store's path that is not a store we can read (its str says why): it is moved aside."""


@dataclass
class _Contents:
    """What a store file held, as far as it could be used."""

    scripts: dict[str, Script] = field(default_factory=dict)
    meals: dict[str, tuple[str, ...]] = field(default_factory=dict)
    forgotten: set[str] = field(default_factory=set)
    text: str | None = None  # the scripts as written: an unchanged store is not parsed again on save
    script_notes: list[str] = field(default_factory=list)  # the entries left out, each named
    other_notes: list[str] = field(default_factory=list)

    @property
    def left_out(self) -> list[str]:
        return self.script_notes + self.other_notes


@dataclass
class Store:
    """Taught knowledge that outlives a session: scripts by name and meals by number word."""

    path: Path | None
    scripts: dict[str, Script] = field(default_factory=dict)
    meals: dict[str, tuple[str, ...]] = field(default_factory=dict)
    forgotten: set[str] = field(default_factory=set)  # built-in scripts the person told the robot to forget
    # What the file held when last read or written: what this session changed since is what a save merges.
    _base: _Contents = field(default_factory=_Contents, init=False, repr=False, compare=False)

    @classmethod
    def open(cls, path: Path | None) -> tuple[Store, str | None]:
        """Load the store (an empty one if there is none). Never raises for what is on disk: a file that
        cannot be read is moved aside (never overwritten), anything else in the way is left alone, and an
        entry of the wrong kind is left out. Returns the store and the one warning to show, if any."""
        store = cls(path)
        if path is None:
            return store, None
        with _locked(path, wait=False):
            _remove_abandoned_temp_files(path)
            try:
                disk, warning = _take(path, None)
            except StoreError as err:
                return store, f"{_capital(str(err))}; I start without it, and what I am taught cannot be kept there."
        store._adopt(disk)
        if disk.left_out:
            warning = (f"The store {path} has entries I cannot use, left out: {_listing(disk.left_out)}. I go on "
                       "with the rest; when I next save, the file as it is now is kept beside it.")
        return store, warning

    def save(self) -> str | None:
        """Merge this session's changes into the store on disk, under the store's lock, and write the
        result to a temporary file in the same folder, flushed to disk, then renamed over the old store:
        a crash at any point leaves either the old store or the new one, never half of one. Raises
        OSError (StoreError among them) when it cannot save; returns a note of anything it set aside."""
        if self.path is None:
            return None
        path = self.path
        path.parent.mkdir(parents=True, exist_ok=True)
        with _locked(path, wait=True):
            disk, note = _take(path, self._base)
            moved = note is not None
            if moved:  # spoilt since it was read, and moved aside: what was read then is the best there is
                disk = self._base
            merged, scripts_changed = self._merged(disk)
            if scripts_changed or disk.text is None or disk.script_notes:
                merged.text = "\n\n".join(s.render() for s in merged.scripts.values())
            else:
                merged.text = disk.text  # as it was, comments and all
            payload = json.dumps({"version": VERSION, "scripts": merged.text,
                                  "meals": {k: list(v) for k, v in merged.meals.items()},
                                  "forgotten": sorted(merged.forgotten)}, indent=2)
            if disk.left_out and not moved:  # what was left out would be lost: the file as it was is kept too
                note = f"The store {path} as it was is kept at {_keep_copy(path)}."
            _write(path, payload)
        self._adopt(merged)
        return note

    def _merged(self, disk: _Contents) -> tuple[_Contents, bool]:
        """What is on disk with this session's changes since the last read or write applied to it (a
        change to the same entry in two sessions: the later save wins). Also whether any script changed."""
        base = self._base
        scripts = dict(disk.scripts)
        changed = False
        for name, script in self.scripts.items():
            old = base.scripts.get(name)
            if old is not script and old != script:  # taught or changed here
                changed = changed or scripts.get(name) != script
                scripts[name] = script
        for name in base.scripts.keys() - self.scripts.keys():  # forgotten here
            changed = changed or name in scripts
            scripts.pop(name, None)
        meals = dict(disk.meals)
        for number, foods in self.meals.items():
            if base.meals.get(number) != foods:
                meals[number] = foods
        for number in base.meals.keys() - self.meals.keys():
            meals.pop(number, None)
        forgotten = (disk.forgotten | (self.forgotten - base.forgotten)) - (base.forgotten - self.forgotten)
        return _Contents(scripts, meals, forgotten), changed

    def _adopt(self, contents: _Contents) -> None:
        """Take what the file now holds as this store's, and as the base later changes are measured from.
        The dicts are updated in place: whoever holds them sees the same objects."""
        self.scripts.clear()
        self.scripts.update(contents.scripts)
        self.meals.clear()
        self.meals.update(contents.meals)
        self.forgotten.clear()
        self.forgotten.update(contents.forgotten)
        self._base = _Contents(dict(contents.scripts), dict(contents.meals), set(contents.forgotten),
                               contents.text, list(contents.script_notes), list(contents.other_notes))


# -- reading ---------------------------------------------------------------------------------------
def _take(path: Path, base: _Contents | None) -> tuple[_Contents, str | None]:
    """What the store file at path holds, for open and save alike (under the lock). A file that cannot be
    read is moved aside: the result is then empty and the note says where it went. Raises StoreError when
    something is in the way that must be left alone (a directory, say) or cannot be moved."""
    try:
        return _read(path, base), None
    except _Unusable as err:
        aside = _aside_name(path)
        try:
            os.rename(path, aside)
        except OSError as move:
            raise StoreError(f"the store {path} could not be read ({err}), nor moved aside ({move.strerror})") from None
        return _Contents(), f"The store {path} could not be read ({err}); it was moved to {aside} and I start afresh."


def _read(path: Path, base: _Contents | None) -> _Contents:
    """The store at path: empty if there is none. Raises _Unusable for a file that is not a store it can
    read, StoreError for what is not a file or cannot be reached."""
    try:
        # O_NONBLOCK: a named pipe put there opens at once (and is refused below), it does not wait for a writer
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC)
    except FileNotFoundError:
        return _Contents()
    except OSError as err:
        try:
            regular = stat.S_ISREG(os.stat(path).st_mode)
        except OSError:  # the folder cannot be searched, or a part of the path is not a folder
            raise StoreError(f"the store {path} cannot be opened ({err.strerror})") from None
        if regular:  # a file it may not read, in a folder it may change
            raise _Unusable(err.strerror) from None
        raise StoreError(f"the store {path} cannot be opened ({err.strerror})") from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise StoreError(f"the store {path} is {_kind(st.st_mode)}, not a file")
        if st.st_size > MAX_BYTES:
            raise _Unusable(f"it is {st.st_size / 2**20:.0f} MB, and a store is at most {MAX_BYTES // 2**20} MB")
        chunks: list[bytes] = []
        size = 0
        while True:
            try:
                chunk = os.read(fd, 1 << 20)
            except OSError as err:  # EIO, say
                raise _Unusable(err.strerror) from None
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
            if size > MAX_BYTES:  # it grew while being read
                raise _Unusable(f"it is over {MAX_BYTES // 2**20} MB, and a store is at most that")
    finally:
        os.close(fd)
    try:
        data = json.loads(b"".join(chunks).decode("utf-8"))
    except UnicodeDecodeError:
        raise _Unusable("it is not text") from None
    except RecursionError:
        raise _Unusable("its brackets are nested too deeply") from None
    except ValueError as err:  # json.JSONDecodeError, and a number too long to convert
        raise _Unusable(str(err)) from None
    return _contents(data, base)


def _contents(data: object, base: _Contents | None) -> _Contents:
    """A store's JSON checked field by field: what has the wrong type is left out, with a note naming it."""
    if not isinstance(data, dict) or type(data.get("version")) is not int or data["version"] != VERSION:
        raise _Unusable(f"not a version {VERSION} doinstead store")
    out = _Contents()
    text = data.get("scripts", "")
    if not isinstance(text, str):
        out.other_notes.append(f"'scripts' (not text but {_show(text)})")
    elif base is not None and base.text is not None and text == base.text:  # unchanged since last read
        out.scripts, out.text, out.script_notes = dict(base.scripts), text, list(base.script_notes)
    else:
        out.scripts, out.script_notes = _read_scripts(text)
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
    """Every primitive the robot has: the simulator's and the planner's (sim2d does not import the
    planner, so this is no cycle; it is imported here, not at the top, to keep the planner usable alone)."""
    from planner.library import PRIMITIVES, VARIANTS
    from sim2d.primitives import PRIMITIVES as SIMULATED

    return frozenset(PRIMITIVES) | frozenset(VARIANTS) | frozenset(SIMULATED)


def _show(value: object) -> str:
    """A value from the file as a message shows it: short."""
    if isinstance(value, dict):
        return "a table"
    if isinstance(value, list):
        return "a list"
    return _short(json.dumps(value, ensure_ascii=False))


def _capital(text: str) -> str:
    return text[:1].upper() + text[1:]


def _short(text: str) -> str:
    return text if len(text) <= 40 else text[:37] + "..."


def _listing(notes: list[str]) -> str:
    shown = "; ".join(notes[:_NOTES_SHOWN])
    return shown if len(notes) <= _NOTES_SHOWN else f"{shown}; and {len(notes) - _NOTES_SHOWN} more"


def _kind(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a directory"
    if stat.S_ISFIFO(mode):
        return "a named pipe"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


# -- writing -----------------------------------------------------------------------------------------
def _write(path: Path, payload: str) -> None:
    # the writer's pid is in the name, so a later open can tell an abandoned file from one being written
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.{os.getpid()}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as f:
            f.write(payload)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def _aside_name(path: Path) -> Path:
    """A name beside the store that nothing has yet: store.json.corrupt-20250101-120000 (then -2, -3 ...)."""
    stem = f"{path.name}.corrupt-{time.strftime('%Y%m%d-%H%M%S')}"
    aside, n = path.with_name(stem), 1
    while os.path.lexists(aside):
        n += 1
        aside = path.with_name(f"{stem}-{n}")
    return aside


def _keep_copy(path: Path) -> Path:
    aside = _aside_name(path)
    try:
        os.link(path, aside)  # the same file under a second name: instant, and the rename below leaves it be
    except OSError:
        shutil.copy2(path, aside)
    return aside


@contextmanager
def _locked(path: Path, wait: bool) -> Iterator[None]:
    """Hold the store's lock (an flock on store.json.lock beside it) while reading and writing it. A save
    (wait=True) needs it, and raises OSError if it cannot be had within LOCK_TIMEOUT; opening takes it if
    it can (a read-only folder has none to take) and reads anyway, since every save is atomic."""
    fd = _open_lock(path.with_name(f"{path.name}.lock"), create=wait)
    if fd is None:  # opening without the lock
        yield
        return
    try:
        deadline = time.monotonic() + LOCK_TIMEOUT
        pause = 0.001
        while True:
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
                break
            except BlockingIOError:
                if time.monotonic() > deadline:
                    if wait:
                        raise StoreError(f"the store {path} is kept locked by another session") from None
                    break
                time.sleep(pause)
                pause = min(pause * 2, 0.02)
        yield
    finally:
        os.close(fd)  # and with it the lock


def _open_lock(lock: Path, create: bool) -> int | None:
    """The lock file, opened; None if there is none to open and create is False. Raises OSError if
    create is True and it cannot be made."""
    try:
        return os.open(lock, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
    except OSError:
        if create:
            raise
    try:
        return os.open(lock, os.O_RDONLY | os.O_CLOEXEC)  # flock works on a file opened for reading too
    except OSError:
        return None


def _remove_abandoned_temp_files(path: Path) -> None:
    """Delete the temporary files of saves whose process died mid-write (killed, or the machine went
    down); a file whose writer still runs (another session sharing the store) is left alone."""
    try:
        temps = list(path.parent.glob(f".{path.name}.*.tmp"))
    except OSError:  # a folder that cannot be listed: nothing to tidy that could be tidied
        return
    for tmp in temps:
        pid = tmp.name[len(path.name) + 2 :].split(".", 1)[0]
        if not pid.isdigit() or _alive(int(pid)):
            continue
        try:
            tmp.unlink()
        except OSError:  # gone already, or not ours to delete: harmless either way
            pass


def _alive(pid: int) -> bool:
    if pid == os.getpid():
        return True
    try:
        os.kill(pid, 0)
    except (ProcessLookupError, OverflowError):  # no such process; a number no process has
        return False
    except PermissionError:  # someone else's process
        return True
    return True
