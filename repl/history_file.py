"""The REPL's history file: read bounded and non-blocking, written until writing fails, never a hang.

prompt-toolkit's FileHistory reads the whole file at start-up and appends to it after each line. Given
/dev/full or /dev/zero it read for ever (1 GB in 2 s, and the prompt never came back); given a named pipe it
waited for a writer. A path that is no regular file is refused with a word, a file over MAX_BYTES is not
loaded (new lines are still added), and a write that fails (a full disk) stops the writing, said once."""
from __future__ import annotations

import os
import stat
import sys
from collections.abc import Iterable
from pathlib import Path

from prompt_toolkit.history import FileHistory, History, InMemoryHistory

from sim2d.files import TooBig, kind_of, read_bytes, shown, why_unread

MAX_BYTES = 8 << 20  # years of typing; more is not loaded


def _say(text: str) -> None:
    print(f"doinstead: {text}", file=sys.stderr)


class BoundedFileHistory(FileHistory):
    """FileHistory reading through the bounded reader, and going quiet (in memory) when a write fails."""

    def __init__(self, filename: Path) -> None:
        super().__init__(str(filename))
        self.writing = True

    def load_history_strings(self) -> Iterable[str]:
        try:
            raw = read_bytes(self.filename, MAX_BYTES)  # type: ignore[arg-type]
        except FileNotFoundError:
            return []
        except TooBig as err:
            _say(f"history {shown(self.filename)} {err}: its old lines are not offered (new ones are added)")
            return []
        except (OSError, UnicodeDecodeError) as err:
            _say(f"history {shown(self.filename)} {why_unread(self.filename, err)}: its old lines are not offered")
            return []
        strings: list[str] = []
        lines: list[str] = []
        for line in raw.decode("utf-8", errors="replace").splitlines(keepends=True):
            if line.startswith("+"):
                lines.append(line[1:])
            elif lines:
                strings.append("".join(lines)[:-1])
                lines = []
        if lines:
            strings.append("".join(lines)[:-1])
        return reversed(strings)

    def store_string(self, string: str) -> None:
        if not self.writing:
            return
        try:
            super().store_string(string)
        except OSError as err:
            self.writing = False
            _say(f"history {shown(self.filename)} cannot be written ({err.strerror}); it is kept for this session only")


def history_at(path: Path | None) -> History:
    """The history kept in `path` (None: in memory only). What is no regular file is refused with a word."""
    if path is None:
        return InMemoryHistory()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        try:
            mode = os.stat(path).st_mode
        except FileNotFoundError:
            path.touch()
            mode = os.stat(path).st_mode
        if not stat.S_ISREG(mode):
            _say(f"history not kept ({shown(path)} is {kind_of(mode)}, not a file)")
            return InMemoryHistory()
        return BoundedFileHistory(path)
    except OSError as err:
        _say(f"history not kept ({err.strerror or err}: {shown(path)})")
        return InMemoryHistory()
