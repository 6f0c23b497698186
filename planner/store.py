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
import tempfile
import time
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path

from planner.scripts import Script
# MAX_BYTES and StoreError are the store's limits and error, imported from here (what a file holds and how it
# is read and checked is planner/store_contents.py)
from planner.store_contents import MAX_BYTES, VERSION, Contents, StoreError, aside_name, take  # noqa: F401

LOCK_TIMEOUT = 10.0  # seconds a save waits for another session's save before giving up (with a message)
_NOTES_SHOWN = 6  # the entries a message names; the rest are counted


@dataclass
class Store:
    """Taught knowledge that outlives a session: scripts by name and meals by number word."""

    path: Path | None
    scripts: dict[str, Script] = field(default_factory=dict)
    meals: dict[str, tuple[str, ...]] = field(default_factory=dict)
    forgotten: set[str] = field(default_factory=set)  # built-in scripts the person told the robot to forget
    # What the file held when last read or written: what this session changed since is what a save merges.
    _base: Contents = field(default_factory=Contents, init=False, repr=False, compare=False)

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
                disk, warning = take(path, None)
            except StoreError as err:
                return store, f"{_capital(str(err))}; I start without it, and what I am taught cannot be kept there."
        store._adopt(disk)
        if disk.left_out:
            warning = (f"The store {path} has entries I cannot use, left out: {_listing(disk.left_out)}. I go on "
                       "with the rest; when I next save, the file as it is now is kept beside it.")
        lessons = [f"The store {path} has a lesson I cannot use, {note}. I leave it out; the store keeps it as it is."
                   for note in disk.lesson_notes[:_NOTES_SHOWN]]  # one line each: which lesson, why, the file
        if len(disk.lesson_notes) > _NOTES_SHOWN:
            lessons.append(f"The store {path} has {len(disk.lesson_notes) - _NOTES_SHOWN} more lessons I cannot use, "
                           "left out and kept in the store as they are.")
        if lessons:
            warning = "\n".join([*([warning] if warning else []), *lessons])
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
            disk, note = take(path, self._base)
            moved = note is not None
            if moved:  # spoilt since it was read, and moved aside: what was read then is the best there is
                disk = self._base
            merged, scripts_changed = self._merged(disk)
            # a lesson left out is written back as it was, unless one of its name was taught since
            merged.kept = {name: text for name, text in disk.kept.items() if name not in merged.scripts}
            merged.lesson_notes = [n for n in disk.lesson_notes if n.split("(", 1)[0] in merged.kept]
            if scripts_changed or disk.text is None or disk.script_notes:
                merged.text = "\n\n".join([*(s.render() for s in merged.scripts.values()), *merged.kept.values()])
            else:
                merged.text = disk.text  # as it was, comments and all
            payload = json.dumps({"version": VERSION, "scripts": merged.text,
                                  "meals": {k: list(v) for k, v in merged.meals.items()},
                                  "forgotten": sorted(merged.forgotten)}, indent=2)
            replaced = disk.kept.keys() - merged.kept.keys()  # a lesson left out, taught again since
            if (disk.left_out or replaced) and not moved:  # what was left out would be lost: the file is kept too
                note = f"The store {path} as it was is kept at {_keep_copy(path)}."
            _write(path, payload)
        self._adopt(merged)
        return note

    def _merged(self, disk: Contents) -> tuple[Contents, bool]:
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
        return Contents(scripts, meals, forgotten), changed

    def _adopt(self, contents: Contents) -> None:
        """Take what the file now holds as this store's, and as the base later changes are measured from.
        The dicts are updated in place: whoever holds them sees the same objects."""
        self.scripts.clear()
        self.scripts.update(contents.scripts)
        self.meals.clear()
        self.meals.update(contents.meals)
        self.forgotten.clear()
        self.forgotten.update(contents.forgotten)
        self._base = Contents(dict(contents.scripts), dict(contents.meals), set(contents.forgotten),
                               contents.text, list(contents.script_notes), list(contents.other_notes),
                               dict(contents.kept), list(contents.lesson_notes))


def _capital(text: str) -> str:
    return text[:1].upper() + text[1:]


def _listing(notes: list[str]) -> str:
    shown = "; ".join(notes[:_NOTES_SHOWN])
    return shown if len(notes) <= _NOTES_SHOWN else f"{shown}; and {len(notes) - _NOTES_SHOWN} more"


# -- writing ---------------------------------------------------------------------------------------
def _write(path: Path, payload: str) -> None:
    # A store that is a symlink (kept in a dotfiles folder, say) is written through: the file it names is
    # replaced, never the link, which a rename onto the link's own path would swap for a regular file.
    path = Path(os.path.realpath(path))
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


def _keep_copy(path: Path) -> Path:
    aside = aside_name(path)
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
