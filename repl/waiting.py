"""Letting simulated time pass until a condition: a transcript's `~` lines and the REPL's `:wait` share it."""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any, Callable

DEFAULT_LIMIT = 120.0  # simulated seconds an `until` may wait before it fails
MAX_WAIT = 3600.0  # simulated seconds a timed wait (or a transcript's `# limit:`) may ask for

ACTION = re.compile(r"[A-Za-z_]\w*\s*\([^()#]*\)")
# "2s", and as people type it: "2", "2 s", "2 seconds" (issue 29: `:wait 2` was refused)
_SECONDS = re.compile(r"(\d+(?:\.\d+)?|\.\d+)\s*(?:s|secs?|seconds?)?", re.IGNORECASE)
_UNTIL = re.compile(r"(?:until\s+)?(idle)|until\s+(doing|done)\s+(.*)")


class WaitError(ValueError):
    """Words that are no wait ("soon", "until forever"), or a wait too long; str() says which."""


class WaitTooLong(WaitError):
    """A timed wait longer than MAX_WAIT."""


@dataclass(frozen=True)
class Wait:
    """`2s`, `until idle`, `until doing ACTION(ARGS)` or `until done ACTION(ARGS)`."""

    seconds: float = 0.0  # a timed wait, when `until` is ""
    until: str = ""  # "", "idle", "doing" or "done"
    action: str = ""  # the action of `until doing` / `until done`, as written


def parse_wait(text: str) -> Wait:
    """Read a wait; raises WaitError."""
    body = text.strip()
    if m := _SECONDS.fullmatch(body):
        if float(m.group(1)) > MAX_WAIT:
            raise WaitTooLong(f"a wait of {m.group(1)}s is longer than {MAX_WAIT:g}s")
        return Wait(seconds=float(m.group(1)))
    m = _UNTIL.fullmatch(body)
    if m and m.group(1):
        return Wait(until="idle")
    if m and ACTION.fullmatch(m.group(3).strip()):
        return Wait(until=m.group(2), action=m.group(3).strip())
    raise WaitError(f"{body!r} is no wait")


def norm_action(text: str) -> str:
    """Actions compare ignoring case, spaces and final punctuation: `goTo( a )` == `goto(a)`."""
    return "".join(text.split()).rstrip(".!?").lower()


class Until:
    """The condition of an `until` wait, checked between physics steps; `done` counts only an action that
    finishes after the log had `start` events."""

    def __init__(self, session: Any, wait: Wait, start: int | None = None) -> None:
        self.s, self.wait = session, wait
        self.target = norm_action(wait.action)
        self.seen = len(session.log) if start is None else start

    def reached(self) -> bool:
        if self.wait.until == "idle":
            return bool(self.s.idle())
        if self.wait.until == "doing":
            running = self.s.running()
            return running is not None and norm_action(running) == self.target
        log = self.s.log
        found = any(e.kind == "finished" and norm_action(e.text) == self.target for e in log[self.seen :])
        self.seen = len(log)
        return found


def now(session: Any) -> str:
    """What the robot is doing, for a wait that ran out."""
    running = session.running()
    return f"running {running}" if running else ("idle" if session.idle() else "busy, no action running")


def not_reached(session: Any, limit: float) -> str:
    return f"not reached after {limit:g}s (now: {now(session)})"


def advance(session: Any, wait: Wait, limit: float = DEFAULT_LIMIT, start: int | None = None,
            step: Callable[[], None] | None = None) -> str | None:
    """Step the session through the wait at once: None when it is over (its time passed, its condition came),
    else why not (the condition did not come within `limit` simulated seconds). `step`: one physics step
    (a replay's also lets its pictures look), by default the session's."""
    step = step or session.step
    if not wait.until:
        for _ in range(round(wait.seconds / session.dt)):
            step()
        return None
    until = Until(session, wait, start)
    steps = round(limit / session.dt)
    for i in range(steps + 1):
        if until.reached():
            return None
        if i < steps:
            step()
    return not_reached(session, limit)


# -- the REPL's `:wait` ---------------------------------------------------------------------------------

USAGE = "Say :wait 2s, :wait until idle, or :wait until done (or doing) ACTION(ARGS)."


def is_wait_command(line: str) -> bool:
    words = line.strip().split(maxsplit=1)
    return bool(words) and words[0].lower() == ":wait"


def wait_of(arg: str) -> Wait | str:
    """The wait `:wait ARG` asks for, or the reply saying what is wrong with ARG."""
    if not arg.strip():
        return USAGE
    try:
        return parse_wait(arg)
    except WaitTooLong as err:
        return f"{str(err)[:1].upper()}{str(err)[1:]}; wait in parts, or use :wait until idle."
    except WaitError:
        return f"Not a wait: {arg.strip()!r}. {USAGE}"


def outcome(wait: Wait, why: str | None, elapsed: float) -> str:
    """The reply once a wait is over: how long it took, or why it stopped."""
    if why is not None:
        return f"Stopped waiting {describe(wait)}: {why}."
    if not wait.until:
        return f"Waited {wait.seconds:g}s."
    what = {"idle": "Idle", "doing": f"{wait.action} running", "done": f"{wait.action} done"}[wait.until]
    return f"{what} after {elapsed:.1f}s."


def describe(wait: Wait) -> str:
    return f"for {wait.seconds:g}s" if not wait.until else f"until {wait.until} {wait.action}".rstrip()


def pointless(session: Any, wait: Wait) -> str | None:
    """Why a wait for an action could only run out (the robot is idle: it starts nothing by itself), or None."""
    if wait.until in ("doing", "done") and session.idle():
        return f"Nothing to wait for: the robot is idle, so {wait.action} will not {'run' if wait.until == 'doing' else 'finish'}."
    return None


def wait_for(session: Any, arg: str) -> Wait | str:
    """The wait `:wait ARG` asks of this session now, or the reply why there is none to do."""
    wait = wait_of(arg)
    return wait if isinstance(wait, str) else pointless(session, wait) or wait


def wait_now(session: Any, arg: str, limit: float = DEFAULT_LIMIT) -> str:
    """`:wait ARG` where nothing else keeps time (piped input): step the session through it at once."""
    wait = wait_for(session, arg)
    if isinstance(wait, str):
        return wait
    began = session.time
    why = advance(session, wait, limit)
    return outcome(wait, why, session.time - began)
