"""The one guard around every loop a person's input reaches (the physics ticker, plain mode, replay, speech):
an unexpected exception is reported in one line, its traceback is written to a crash file, the robot is
brought to a safe halt, and the session goes on."""
from __future__ import annotations

import os
import time
import traceback
from pathlib import Path
from typing import TYPE_CHECKING

from platformdirs import user_data_dir

if TYPE_CHECKING:
    from repl.session import Session


def data_dir() -> Path:
    """Where doinstead keeps its files: DOINSTEAD_DATA_DIR, else the user's data directory."""
    return Path(os.environ.get("DOINSTEAD_DATA_DIR") or user_data_dir("doinstead"))


def write_crash(where: str, err: BaseException) -> Path | None:
    """The full traceback, in a new file under data_dir()/crashes; None when it cannot be written."""
    folder = data_dir() / "crashes"
    stamp = time.strftime("%Y%m%d-%H%M%S")
    try:
        folder.mkdir(parents=True, exist_ok=True)
        path = folder / f"crash-{stamp}-{os.getpid()}-{time.monotonic_ns() % 1_000_000:06d}.txt"
        text = "".join(traceback.format_exception(type(err), err, err.__traceback__))
        path.write_text(f"doinstead crash in {where}, {time.strftime('%Y-%m-%d %H:%M:%S')}\n\n{text}", encoding="utf-8")
        return path
    except OSError:
        return None


def safe_halt(session: Session) -> None:
    """Stop the robot and drop what it was doing: after an internal error its goals cannot be trusted."""
    try:
        session.goals.cancel_all()
    finally:
        session.world.halt()


def report(where: str, err: BaseException, session: Session | None = None) -> str:
    """Handle an unexpected exception caught by a guard: crash file, safe halt; returns the one-line message."""
    path = write_crash(where, err)
    halted = ""
    if session is not None:
        try:
            safe_halt(session)
            halted = " The robot stopped."
        except Exception as again:  # the halt itself failed: say so, the session still goes on
            halted = f" The robot could not be stopped cleanly ({type(again).__name__})."
    detail = f" Details: {path}" if path is not None else " (no crash file could be written)"
    first = str(err).splitlines()[0] if str(err) else ""
    return f"internal error in {where}: {type(err).__name__}{': ' + first[:200] if first else ''}.{halted}{detail}"
