"""Replay .transcript files against a Session: run, diff, update, and the `replay` command."""

from __future__ import annotations

import difflib
import shutil
import sys
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable

from planner.store import Store
from repl.guard import report
from repl.session import Session
from repl.waiting import Wait, advance
from sim2d import WorldError
from sim2d.files import read_text, shown, why_unread
from repl.transcript import (
    Line,
    Step,
    Transcript,
    TranscriptError,
    action_line,
    annotate,
    norm_action,
    norm_reply,
    parse,
    render,
    reply_line,
)

Out = tuple[str, str]  # a rendered line: (content, line ending)


@dataclass
class ReplayResult:
    path: str
    passed: bool
    expected: str
    actual: str
    diff: str
    messages: list[str] = field(default_factory=list)
    updated: bool = False  # update=True rewrote the file


MAX_TRANSCRIPT_BYTES = 8 << 20  # the longest shipped transcript is a few KB


def replay_file(
    path: str | Path, session_factory: Callable[..., Any] = Session, update: bool = False, watch: Any = None
) -> ReplayResult:
    """Run one transcript; raises TranscriptError if it is unreadable, malformed or names an unknown world.
    A `watch` (repl.pictures.Recorder) sees the run begin, every physics step and every step's end; it only
    looks, so the result is the same with or without it."""
    path = str(path)
    try:
        # bytes decoded as they are keep \r\n, so a passing run can reproduce the file byte for byte; bounded
        # and non-blocking, so a named pipe or /dev/zero given as a transcript is refused at once
        expected = read_text(path, MAX_TRANSCRIPT_BYTES)
    except FileNotFoundError:
        raise TranscriptError(path, None, "no such file") from None
    except (OSError, UnicodeDecodeError) as e:
        raise TranscriptError(path, None, why_unread(path, e)) from None
    transcript = parse(expected, path)
    with tempfile.TemporaryDirectory(prefix="doinstead-replay-") as folder:
        return _replay(transcript, expected, session_factory, update, watch, folder)


def _replay(transcript: Transcript, expected: str, session_factory: Callable[..., Any], update: bool, watch: Any,
            folder: str) -> ReplayResult:
    path = transcript.path
    store, said = _open_store(transcript, folder)
    try:
        session = session_factory(world=transcript.world_source(), seed=transcript.seed, **store)
    except WorldError as e:  # says what is wrong with the world; any other error is a bug, for the guard
        # A world file's own FILE:LINE comes after the header's, so both lines are there to open.
        raise TranscriptError(path, transcript.world_line, f"cannot open world {shown(transcript.world)!r}: {e}") from e
    _check_vocabulary(transcript, session)
    run = _Run(transcript, session, update, watch)
    if watch is not None:
        watch.begin(transcript, session)
    out: list[Out] = run.prelude(said)
    for step in transcript.steps:
        start = len(session.log)
        try:
            out += run.step(step)
        except Exception as e:  # a bug in the session: reported at the line that met it, and the replay goes on
            run.fail(step.line, report(f"replaying {path}:{step.line.number}", e, session))
            out += [(ln.raw, ln.eol) for ln in (step.line, *step.body)]
        if watch is not None:
            watch.after(step.line, session, session.log[start:])
    actual = render(out)
    result = ReplayResult(path, not run.messages, expected, actual, unified_diff(expected, actual, path), run.messages)
    if update and actual != expected:
        with open(path, "w", encoding="utf-8", newline="") as f:
            f.write(actual)
        result.updated = True
    return result


def _open_store(transcript: Transcript, folder: str) -> tuple[dict[str, Store], list[str]]:
    """The transcript's `# store:`, copied into `folder` (the file itself is never written) and opened as
    start-up opens one: what to give the session, and what the robot says at start-up, one line each (the
    store named as the transcript names it)."""
    source = transcript.store_source()
    if source is None:
        return {}, []
    copy = Path(folder) / Path(source).name
    try:
        shutil.copyfile(source, copy)
    except OSError as e:
        raise TranscriptError(transcript.path, transcript.store_line,
                              f"cannot open store {transcript.store!r}: {e.strerror or e}") from None
    store, warning = Store.open(copy)
    said = warning.replace(str(copy), str(transcript.store)).split("\n") if warning else []
    return {"store": store}, said


def unified_diff(expected: str, actual: str, path: str) -> str:
    shown = str(path).lstrip("/")  # "a//tmp/x" reads badly for an absolute path
    lines = difflib.unified_diff(
        expected.splitlines(keepends=True), actual.splitlines(keepends=True), f"a/{shown}", f"b/{shown}"
    )
    # difflib leaves a missing final newline unmarked, which would glue two diff lines together.
    return "".join(ln if ln.endswith("\n") else ln + "\n\\ No newline at end of file\n" for ln in lines)


def _check_vocabulary(transcript: Transcript, session: Any) -> None:
    # Checked before running so a typo in a fact is reported as such, not as "does not hold".
    vocabulary: dict[str, int] = session.fact_vocabulary()
    known = ", ".join(f"{p}/{n}" for p, n in sorted(vocabulary.items()))
    for ln in transcript.lines:
        if ln.kind != "check":
            continue
        pred, args = ln.fact[0], len(ln.fact) - 1
        if pred not in vocabulary:
            raise TranscriptError(transcript.path, ln.number, f"unknown fact {pred!r}; known: {known}")
        if vocabulary[pred] != args:
            raise TranscriptError(
                transcript.path, ln.number, f"{pred!r} takes {vocabulary[pred]} arguments, not {args}"
            )


class _Run:
    """Runs steps in order against one session, collecting failure messages."""

    def __init__(self, transcript: Transcript, session: Any, update: bool, watch: Any = None) -> None:
        self.t, self.s, self.update, self.watch = transcript, session, update, watch
        self.messages: list[str] = []

    def _advance(self) -> None:
        self.s.step()
        if self.watch is not None:
            self.watch.tick(self.s)

    def prelude(self, said: list[str]) -> list[Out]:
        """The lines before the first step, with its `<` lines (what was said at start-up) checked as a step's."""
        lines = self.t.startup
        written = [ln for ln in lines if ln.text]
        same = [norm_reply(ln.text) for ln in written] == [norm_reply(a) for a in said]
        if lines and not same and not self.update:
            self.fail(lines[0], f"start-up replies differ: expected {[ln.text for ln in written]}, got {said}")
        block = [(reply_line(a), "\n") for a in said] or [("<", "\n")]
        out: list[Out] = []
        for ln in self.t.prelude:
            if ln.kind != "reply" or same:
                out.append((ln.raw, ln.eol))
            elif ln is lines[0]:  # the whole actual block replaces the first start-up line
                out += block
        if not lines and said and self.update:
            out += block
        return out

    def fail(self, line: Line, message: str) -> None:
        self.messages.append(f"{self.t.path}:{line.number}: {message}")

    def step(self, step: Step) -> list[Out]:
        """Run one step and its `?` checks; return its rendering."""
        line = step.line
        start = len(self.s.log)
        head = (line.raw, line.eol)
        if line.kind == "say":
            from repl.speech.feed import say_heard_text, say_typed

            if line.confidence is not None:
                say_heard_text(self.s, line.text, line.confidence)
            else:
                say_typed(self.s, line.text)  # an answer to "Did you say ...?" when one was asked
        elif line.kind == "wait":
            advance(self.s, Wait(seconds=line.seconds), step=self._advance)
        elif line.kind == "fault":
            done = self.s.inject(line.text)
            if done.startswith("No fault"):
                self.fail(line, done)
                if not self.update:
                    head = (annotate(line.raw, done), line.eol)
        elif (why := self._until(line, start)) is not None:
            self.fail(line, f"{line.raw.split('#', 1)[0].strip()}: {why}")
            if not self.update:  # update leaves `~` lines as written
                head = (annotate(line.raw, why), line.eol)
        events = self.s.log[start:]
        replies = [e.text for e in events if e.kind == "reply"]
        started = [e.text for e in events if e.kind == "started"]
        eol = line.eol or "\n"
        reply_block = self._block(step, "reply", replies, norm_reply, reply_line, "replies", eol)
        action_block = self._block(step, "action", started, norm_action, action_line, "actions", eol)

        out: list[Out] = [head]
        has_replies, has_actions = bool(step.of_kind("reply")), bool(step.of_kind("action"))
        if reply_block is not None and not has_replies:
            out += reply_block
        reply_end = len(out)  # new `+` lines go after the step's `<` lines
        placed = {"reply": False, "action": False}
        for ln in step.body:
            block = {"reply": reply_block, "action": action_block}.get(ln.kind)
            if block is not None:
                if not placed[ln.kind]:  # the whole actual block replaces the step's first such line
                    out += block
                    placed[ln.kind] = True
            elif ln.kind == "check":
                out.append(self._check(ln))
            else:
                out.append((ln.raw, ln.eol))
            if ln.kind == "reply":
                reply_end = len(out)
        if action_block is not None and not has_actions:
            out[reply_end:reply_end] = action_block
        return out

    def _block(
        self,
        step: Step,
        kind: str,
        actual: list[str],
        norm: Callable[[str], str],
        fmt: Callable[[str], str],
        what: str,
        eol: str,
    ) -> list[Out] | None:
        """The lines to render for the step's `<` (or `+`) block, or None to keep the file's own."""
        lines = step.of_kind(kind)
        if not lines:
            # Only update writes new blocks; `<` are added to `>` steps only, `+` to any step.
            wanted = self.update and actual and (kind == "action" or step.line.kind == "say")
            return [(fmt(a), eol) for a in actual] if wanted else None
        written = [ln for ln in lines if ln.text]  # a bare `<` / `+` expects none
        if [norm(ln.text) for ln in written] == [norm(a) for a in actual]:
            return None
        if not self.update:
            self.fail(lines[0], f"{what} differ: expected {[ln.text for ln in written]}, got {actual}")
        if not actual:
            return [(lines[0].raw.strip()[0], eol)]  # keep saying "none" rather than drop the check
        # Keep the person's own spelling wherever a line still matches in place.
        return [
            (written[i].raw, written[i].eol) if i < len(written) and norm(written[i].text) == norm(a) else (fmt(a), eol)
            for i, a in enumerate(actual)
        ]

    def _until(self, line: Line, start: int) -> str | None:
        """Step until the condition holds; None if reached, else why not."""
        return advance(self.s, Wait(until=line.until, action=line.text), self.t.limit, start, step=self._advance)

    def _check(self, ln: Line) -> Out:
        if bool(self.s.holds(ln.fact)) != ln.negated:
            return (ln.raw, ln.eol)
        why = "holds" if ln.negated else "does not hold"
        self.fail(ln, f"{ln.raw.split('#', 1)[0].strip()}: {why}")
        return (ln.raw, ln.eol) if self.update else (annotate(ln.raw, why), ln.eol)


def collect(paths: list[str]) -> list[str]:
    """Files as given, directories expanded to their *.transcript files (recursive, sorted)."""
    found: list[str] = []
    for p in paths:
        if Path(p).is_dir():
            found += [str(f) for f in sorted(Path(p).rglob("*.transcript"))]
        else:
            found.append(p)  # a missing file is reported by replay_file
    return found


def replay_main(paths: list[str], update: bool = False, frames: str | None = None, gif: str | None = None) -> int:
    """The `replay` command: run each transcript, print PASS/FAIL and a summary; 0 if all passed.
    `frames` DIR gets a PNG per step, `gif` FILE an animated GIF of the run (repl.pictures); they only
    watch, so what passes and fails is the same."""
    passed = failed = 0
    files = collect(paths)
    if frames is not None or gif is not None:
        from repl.pictures import check_outputs

        problem = check_outputs(frames, gif, len(files))
        if problem is not None:
            print(f"doinstead: {problem}", file=sys.stderr)
            return 2
    for path in files:
        try:
            result = _replay_watched(path, update, frames, gif, len(files))
        except TranscriptError as e:
            print(f"FAIL {path}\n{e}")
            failed += 1
            continue
        except Exception as e:  # a bug outside any step (the session would not start): one line, go on
            print(f"FAIL {path}\n{path}: {report(f'replaying {path}', e)}")
            failed += 1
            continue
        if result.passed:
            print(f"PASS {path}" + (" (updated)" if result.updated else ""))
            passed += 1
        else:
            print(f"FAIL {path}" + (" (updated)" if result.updated else ""))
            if result.diff:
                print(result.diff, end="")
            print("\n".join(result.messages))
            failed += 1
    print(f"{passed} passed, {failed} failed")
    return 0 if failed == 0 else 1


def _replay_watched(path: str, update: bool, frames: str | None, gif: str | None, count: int) -> ReplayResult:
    """replay_file, with the pictures asked for written as it runs; what was written is said after it."""
    if frames is None and gif is None:
        return replay_file(path, update=update)
    from repl.pictures import recorder_for

    watch = recorder_for(path, frames, gif, count)
    result = replay_file(path, update=update, watch=watch)
    written = watch.finish() if watch is not None else []
    if watch is not None and watch.problem:  # the replay's verdict stands; the missing picture is said
        print(f"doinstead: {watch.problem}", file=sys.stderr)
    pngs = [w for w in written if w.suffix == ".png"]
    if pngs:
        print(f"wrote {len(pngs)} frames in {pngs[0].parent}")
    if gif is not None and any(w.suffix == ".gif" for w in written):
        print(f"wrote {gif}")
    return result
