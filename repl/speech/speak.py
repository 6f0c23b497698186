"""`--say`: the robot's replies spoken aloud by espeak-ng, for a hands-free session.

espeak-ng is a program, not a Python package (Debian: apt-get install espeak-ng); without it `--say` is one
message and the session goes on silent. Replies are spoken one after another by a thread of their own, so
neither the prompt nor the physics waits for the speech.
"""
from __future__ import annotations

import queue
import shutil
import subprocess
import threading
from weakref import WeakKeyDictionary

VOICE = "en-us"
MISSING = "speech: --say needs espeak-ng, which is not installed (Debian: apt-get install espeak-ng); replies are shown only."


class Speaker:
    """Speaks texts in order with espeak-ng."""

    def __init__(self, program: str, voice: str = VOICE) -> None:
        self.program, self.voice = program, voice
        self._texts: queue.Queue[str | None] = queue.Queue()
        self._thread = threading.Thread(target=self._run, daemon=True)
        self._thread.start()

    def say(self, text: str) -> None:
        self._texts.put(text)

    def close(self) -> None:
        self._texts.put(None)

    def _run(self) -> None:
        while (text := self._texts.get()) is not None:
            try:
                subprocess.run([self.program, "-v", self.voice, "--", text], stdin=subprocess.DEVNULL,
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, timeout=60, check=False)
            except (OSError, subprocess.TimeoutExpired):  # no sound device, a hung synthesiser: stay silent
                pass


_SPEAKERS: WeakKeyDictionary[object, Speaker] = WeakKeyDictionary()


def start_saying(session: object, program: str | None = None) -> str | None:
    """Speak the session's replies from now on; a message when it cannot (no espeak-ng), else None."""
    found = program or shutil.which("espeak-ng")
    if found is None:
        return MISSING
    _SPEAKERS[session] = Speaker(found)
    return None


def speaker_of(session: object) -> Speaker | None:
    return _SPEAKERS.get(session)
