"""Saying things to the robot off the REPL's event loop, so a long plan freezes neither the prompt nor the clock.

While an utterance is understood and planned in the worker thread, the ticker leaves the world alone (it
waits, in simulated time, so nothing moves that the plan did not see), the toolbar shows "planning … 2.1 s",
and a correction or a "stop" typed meanwhile stops the planning (nlu/interrupt.py decides which lines do).
Lines typed meanwhile are handled in order once it ends. What is heard (the microphone, `:hear`) is said the
same way, and a stop or a correction heard meanwhile stops the planning as a typed one does."""
from __future__ import annotations

import asyncio
import time
from typing import Callable

from nlu.interrupt import heard_interrupts, interrupts
from repl.hearing import Hearing
from repl.session import Session
from repl.speech.feed import say_typed

FRAME = 1 / 30  # a plan quicker than this is not worth a word in the toolbar
SAY_AFTER = 0.5  # seconds: a plan longer than this is also said above the prompt, once


class Worker:
    """Runs `Session.say` in a thread, one utterance at a time."""

    def __init__(self, session: Session) -> None:
        self.session = session
        self.line: str | None = None  # what is being said (understood and planned) now
        self.since = 0.0
        self._said = False
        self._ended: float | None = None  # how long an announced plan took, until said
        self.hearing = Hearing()  # `:hear FILE.wav` decoded in a thread of its own, while the world goes on

    @property
    def busy(self) -> bool:
        return self.line is not None

    def progress(self) -> str | None:
        """'planning "Go to the Beta desk." … 2.1 s' once a plan takes longer than a frame, else None."""
        if self.line is None:
            return None
        took = time.monotonic() - self.since
        return f"planning \u201c{self.line[:50]}\u201d \u2026 {took:.1f} s (a correction or \u201cstop\u201d stops it)" \
            if took >= FRAME else None

    def announce(self) -> str | None:
        """Once per utterance whose planning takes longer than SAY_AFTER: the line to show above the prompt
        (the toolbar, which not every terminal draws, counts the seconds)."""
        if self.line is None or self._said or time.monotonic() - self.since < SAY_AFTER:
            return None
        self._said = True
        return "planning … (a correction or “stop” stops it)"

    def ended(self) -> str | None:
        """Once, after a plan that was announced: the line that closes the announcement, so the "planning …"
        above the prompt is not left standing as if it still went on."""
        took, self._ended = self._ended, None
        return None if took is None else f"planning done after {took:.1f} s"

    def typed(self, line: str) -> bool:
        """A line typed while busy: a correction, a stop or `:quit` stops the planning. Returns whether it did."""
        said = line.strip()
        leaving = said.lower().split(" ")[0] == ":quit"
        if self.busy and (leaving or not said.startswith(":") and interrupts(said, self.session.lexicon)):
            self.session.goals.interrupt.set()
            return True
        return False

    def heard(self, text: str, confidence: float | None) -> bool:
        """An utterance heard while busy: a stop, or a correction heard surely, stops the planning."""
        if self.busy and heard_interrupts(text, confidence, self.session.lexicon):
            self.session.goals.interrupt.set()
            return True
        return False

    async def say(self, line: str) -> None:
        await self.run(line, lambda: say_typed(self.session, line))

    async def run(self, line: str, saying: Callable[[], object]) -> None:
        """`saying` (which says `line` to the session: typed, or heard and perhaps asked about) in the thread."""
        self.session.goals.interrupt.clear()  # a stop meant for the utterance before this one
        self.line, self.since, self._said = line, time.monotonic(), False
        try:
            await asyncio.to_thread(saying)
        finally:
            if self._said:
                self._ended = time.monotonic() - self.since
            self.line = None


def hear_argument(line: str) -> str | None:
    """The recording of a typed `:hear FILE.wav`, unquoted; None for any other line (and `:hear` alone)."""
    words = line.strip().split(maxsplit=1)
    if len(words) == 2 and words[0].lower() == ":hear":
        return words[1].strip().strip("'\"")
    return None
