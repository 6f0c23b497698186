"""The real REPL in a pseudo-terminal, read as a person sees it: pyte (a terminal emulator) keeps the screen
that the REPL's output draws, and answers prompt-toolkit's cursor-position requests as a terminal does (which
is what lets prompt-toolkit draw its bottom toolbar, where the live view is)."""
from __future__ import annotations

import re
import sys
import time
from pathlib import Path

import pexpect
import pyte

ROOT = Path(__file__).resolve().parents[1]


class Terminal:
    def __init__(self, args: list[str], home: Path, rows: int = 24, columns: int = 80, env: dict[str, str] | None = None) -> None:
        self.rows, self.columns = rows, columns
        environment = {"TERM": "xterm", "PATH": "/usr/bin:/bin", "HOME": str(home)} | (env or {})
        self.child = pexpect.spawn(sys.executable, ["-m", "repl", *args], env=environment, encoding="utf-8",
                                   dimensions=(rows, columns), timeout=30, cwd=str(ROOT))
        terminal = self

        class Screen(pyte.Screen):
            def write_process_input(self, data: str) -> None:  # a cursor-position report, back to the REPL
                terminal.child.send(data)

        self.screen = Screen(columns, rows)
        self.stream = pyte.Stream(self.screen)
        self.raw: list[str] = []

    def read(self, seconds: float = 0.2) -> None:
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            try:
                data = self.child.read_nonblocking(65536, timeout=0.05)
            except pexpect.TIMEOUT:
                continue
            except pexpect.EOF:
                return
            self.raw.append(data)
            self.stream.feed(data)

    def lines(self) -> list[str]:
        return [line.rstrip() for line in self.screen.display]

    def text(self) -> str:
        return "\n".join(self.lines())

    def wait_for(self, *patterns: str, timeout: float = 20.0) -> str:
        """Read until the screen shows every one of `patterns` (regular expressions) at once; the screen's text.
        (A screen being redrawn shows part of the old drawing and part of the new.)"""
        end = time.monotonic() + timeout
        while time.monotonic() < end:
            self.read(0.1)
            if all(re.search(p, self.text()) for p in patterns):
                return self.text()
            if not self.child.isalive():
                break
        raise AssertionError(f"{patterns!r} not on the screen:\n{self.text()}")

    def type(self, line: str) -> None:
        self.child.sendline(line)

    def close(self) -> None:
        self.child.terminate(force=True)


def colour_codes(raw: str) -> set[str]:
    """The SGR escape sequences in `raw` that set a colour (foreground or background, any depth)."""
    found = set()
    for m in re.finditer(r"\x1b\[([0-9;:]*)m", raw):
        for p in (int(p) for p in re.split(r"[;:]", m.group(1)) if p):
            if p in (38, 48) or 30 <= p <= 37 or 40 <= p <= 47 or 90 <= p <= 97 or 100 <= p <= 107:
                found.add(m.group(0))
                break
    return found
