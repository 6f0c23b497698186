"""`:hear FILE.wav` off the prompt's loop: decoding a long recording takes seconds, in which the world and the prompt
go on (decoding reads neither); the toolbar shows how far it got, and Ctrl-C (which cancels the task) stops it.
What it heard is queued at the end and said as speech always is, by the ticker."""
from __future__ import annotations

import asyncio
import threading
import time
from pathlib import Path

from repl.session import Session


class Hearing:
    """One recording being decoded in a thread, at most."""

    def __init__(self) -> None:
        self.name: str | None = None
        self.done = self.total = 0
        self.since = 0.0
        self.stop = threading.Event()

    @property
    def busy(self) -> bool:
        return self.name is not None

    def progress(self) -> str | None:
        """'decoding long.wav: 2 of 6 utterances … 3.1 s (Ctrl-C stops it)', or None when nothing is decoded."""
        if self.name is None:
            return None
        return (f"decoding {self.name}: {self.done} of {self.total or '?'} utterances \u2026 "
                f"{time.monotonic() - self.since:.1f} s (Ctrl-C stops it)")

    def _told(self, done: int, total: int) -> None:
        self.done, self.total = done, total

    def _decode(self, session: Session, path: str) -> str:
        from repl.speech import SpeechError, speech_for

        try:
            return speech_for(session).hear_file(path, progress=self._told, stop=self.stop)
        except SpeechError as err:  # an unreadable recording, no engine: said, and the session goes on
            return str(err)

    async def run(self, session: Session, path: str) -> str:
        """Decode `path` in a thread; what was done, to show. Cancelled (Ctrl-C), it stops at the next utterance."""
        self.name, self.done, self.total, self.since = Path(path).name, 0, 0, time.monotonic()
        self.stop.clear()
        thread = asyncio.ensure_future(asyncio.to_thread(self._decode, session, path))
        try:
            return await asyncio.shield(thread)
        except asyncio.CancelledError:
            self.stop.set()
            task = asyncio.current_task()
            if task is not None:
                task.uncancel()
            return await thread  # the utterance under way is finished, then it stops
        finally:
            self.name = None
