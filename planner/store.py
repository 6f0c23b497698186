"""The per-user store of taught scripts and meals: written atomically, and moved aside if found corrupt."""
from __future__ import annotations

import json
import os
import tempfile
import time
from dataclasses import dataclass, field
from pathlib import Path

from planner.scripts import Script, ScriptError, parse_scripts

VERSION = 1


class StoreError(Exception):
    """A store that could not be read; the message says where it was moved."""


@dataclass
class Store:
    """Taught knowledge that outlives a session: scripts by name and meals by number word."""

    path: Path | None
    scripts: dict[str, Script] = field(default_factory=dict)
    meals: dict[str, tuple[str, ...]] = field(default_factory=dict)
    forgotten: set[str] = field(default_factory=set)  # built-in scripts the person told the robot to forget

    @classmethod
    def open(cls, path: Path | None) -> tuple[Store, str | None]:
        """Load the store (an empty one if there is none); a corrupt file is moved aside, never overwritten.
        Returns the store and a warning to show, if any."""
        store = cls(path)
        if path is not None:
            _remove_abandoned_temp_files(path)
        if path is None or not path.exists():
            return store, None
        try:
            data = json.loads(path.read_text(encoding="utf-8"))
            if not isinstance(data, dict) or data.get("version") != VERSION:
                raise ValueError(f"not a version {VERSION} doinstead store")
            store.scripts = parse_scripts(str(data.get("scripts", "")), str(path)) if data.get("scripts") else {}
            meals = data.get("meals", {})
            if not isinstance(meals, dict) or not all(isinstance(v, list) for v in meals.values()):
                raise ValueError("'meals' must map a number word to a list of foods")
            store.meals = {str(k): tuple(map(str, v)) for k, v in meals.items()}
            store.forgotten = set(map(str, data.get("forgotten", [])))
        except (ValueError, ScriptError, OSError) as err:
            aside = path.with_name(f"{path.name}.corrupt-{time.strftime('%Y%m%d-%H%M%S')}")
            os.replace(path, aside)
            return cls(path), f"The store {path} could not be read ({err}); it was moved to {aside} and I start afresh."
        return store, None

    def save(self) -> None:
        """Write to a temporary file in the same folder, flush it to disk, then rename over the old store:
        a crash at any point leaves either the old store or the new one, never half of one."""
        if self.path is None:
            return
        self.path.parent.mkdir(parents=True, exist_ok=True)
        text = "\n\n".join(s.render() for s in self.scripts.values())
        payload = json.dumps({"version": VERSION, "scripts": text, "meals": {k: list(v) for k, v in self.meals.items()},
                              "forgotten": sorted(self.forgotten)},
                             indent=2)
        # the writer's pid is in the name, so a later open can tell an abandoned file from one being written
        fd, tmp = tempfile.mkstemp(prefix=f".{self.path.name}.{os.getpid()}.", suffix=".tmp", dir=self.path.parent)
        try:
            with os.fdopen(fd, "w", encoding="utf-8") as f:
                f.write(payload)
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, self.path)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise


def _remove_abandoned_temp_files(path: Path) -> None:
    """Delete the temporary files of saves whose process died mid-write (killed, or the machine went
    down); a file whose writer still runs (another session sharing the store) is left alone."""
    for tmp in path.parent.glob(f".{path.name}.*.tmp"):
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
    except ProcessLookupError:
        return False
    except PermissionError:  # someone else's process
        return True
    return True
