"""The interactive REPL: a prompt-toolkit prompt beside a ticker that keeps the physics running in real time."""
from __future__ import annotations

import asyncio
import os
import sys
import time
from pathlib import Path

from prompt_toolkit import PromptSession, print_formatted_text
from prompt_toolkit.completion import Completer, WordCompleter
from prompt_toolkit.formatted_text import ANSI
from prompt_toolkit.history import FileHistory, History, InMemoryHistory
from prompt_toolkit.patch_stdout import patch_stdout

from rich.text import Text

from repl.commands import COMMANDS, Quit, dispatch
from repl.guard import report
from repl.session import Session
from repl.speech.feed import HEARD_PROMPT, Item, feed, heard_text, say_heard_text
from repl.speech.speak import speaker_of
from repl.view import event_text, to_ansi
from sim2d.render import describe

TICK = 1 / 30  # how often the ticker wakes; the physics itself always steps at Session.dt


class EventPrinter:
    """Prints the session's log as it grows, so replies and progress appear above the prompt."""

    def __init__(self, session: Session, color: bool = True) -> None:
        self.session = session
        self.color = color
        self.seen = len(session.log)

    def flush(self) -> None:
        log = self.session.log
        speaker = speaker_of(self.session)  # --say
        for e in log[self.seen :]:
            shown = event_text(e)
            if shown is not None:
                emit(shown, self.color)
            if speaker is not None and e.kind == "reply":
                speaker.say(e.text)
        self.seen = len(log)


def emit(renderable: object, color: bool = True) -> None:
    text = to_ansi(renderable, color=color)  # type: ignore[arg-type]
    if color:
        print_formatted_text(ANSI(text), end="")
    else:
        sys.stdout.write(text)
        sys.stdout.flush()


def handle(session: Session, line: str, printer: EventPrinter, realtime: bool = False) -> None:
    """One typed line: a meta-command or something said to the robot. Raises Quit to leave.
    What a command heard (`:hear FILE.wav`) is said next: at once, simulated time advancing by the gaps
    between utterances, unless `realtime`, when the REPL's ticker says it as the wall clock passes."""
    if line.strip().startswith(":"):
        emit(dispatch(session, line), printer.color)
    else:
        session.say(line)
    printer.flush()
    if not realtime:
        feed_speech(session, printer)


def say_heard(session: Session, item: Item, printer: EventPrinter) -> None:
    """An utterance heard is shown marked as speech and said like a typed line; a speech message is shown."""
    if item.kind == "heard":
        text = heard_text(session, item)  # the n-best re-ranked by what the session understands now
        emit(Text(HEARD_PROMPT, style="dim") + Text(text), printer.color)
        say_heard_text(session, text, item.confidence)  # asked about first when heard unsurely
    else:
        emit(Text(item.text, style="problem"), printer.color)
    printer.flush()


def feed_speech(session: Session, printer: EventPrinter) -> int:
    """Say everything heard and waiting, advancing simulated time by the gaps between utterances."""

    def advance(seconds: float) -> None:
        session.advance(seconds)
        printer.flush()

    return feed(session, lambda item: say_heard(session, item, printer), advance=advance)


class _LiveCompleter(Completer):
    """Completes the robot's words and the meta-commands, read from the session each time."""

    def __init__(self, session: Session) -> None:
        self.session = session

    def get_completions(self, document, complete_event):  # type: ignore[no-untyped-def]
        words = self.session.lexicon.vocabulary() + [f":{c}" for c in COMMANDS]
        yield from WordCompleter(words, ignore_case=True, sentence=False).get_completions(document, complete_event)


def history_at(path: Path | None) -> History:
    if path is None:
        return InMemoryHistory()
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
        path.touch()
        return FileHistory(str(path))
    except OSError as err:
        print(f"doinstead: history not kept ({err})", file=sys.stderr)
        return InMemoryHistory()


async def _tick(session: Session, printer: EventPrinter) -> None:
    """Step the physics to keep pace with the wall clock while the prompt waits for typing; say what was
    heard (microphone, `--wav`, `:hear`) when its time comes."""
    last = time.monotonic()
    owed = 0.0
    heard_at = [time.monotonic()]  # when the last heard utterance was said

    def due(item: Item) -> bool:
        return item.kind != "heard" or time.monotonic() - heard_at[0] >= item.gap

    def say(item: Item) -> None:
        if item.kind == "heard":
            heard_at[0] = time.monotonic()
        try:
            say_heard(session, item, printer)
        except Exception as err:  # a bug must not stop the ticker
            emit(report("saying what was heard", err, session), printer.color)

    while True:
        await asyncio.sleep(TICK)
        now = time.monotonic()
        owed = min(owed + now - last, 1.0)  # after a stall, don't race to catch up
        last = now
        try:
            while owed >= session.dt:
                session.step()
                owed -= session.dt
            printer.flush()
            feed(session, say, due=due)
        except Exception as err:  # the clock must never stop: report, halt the robot, keep ticking
            owed = 0.0
            emit(report("the physics clock", err, session), printer.color)


async def run_interactive(session: Session, history: Path | None, listen: bool = False) -> None:
    # NO_COLOR (no-color.org) turns colour off, which also makes the output easy to match in tests.
    printer = EventPrinter(session, color="NO_COLOR" not in os.environ)
    prompt: PromptSession[str] = PromptSession(
        history=history_at(history),
        completer=_LiveCompleter(session),
        complete_while_typing=False,
        bottom_toolbar=lambda: describe(session.world),
        refresh_interval=0.5,
    )
    emit(f"doinstead — world '{session.world_name}'. Type an instruction, or :help.", printer.color)
    if listen:
        emit(Text(start_listening(session)), printer.color)
    with patch_stdout(raw=True):
        ticker = asyncio.create_task(_tick(session, printer))
        try:
            while True:
                try:
                    line = await prompt.prompt_async("you> ")
                except KeyboardInterrupt:
                    continue  # Ctrl-C clears the line
                except EOFError:
                    break
                try:
                    handle(session, line, printer, realtime=True)
                except Quit:
                    break
                except Exception as err:  # a bug in a handler must not end the session
                    emit(report(f"handling {line[:60]!r}", err, session), printer.color)
        finally:
            ticker.cancel()
            stop_listening(session)


def start_listening(session: Session) -> str:
    """`--speech`: listen on the microphone; a problem (no PortAudio, no device) is a message, and typing goes on."""
    from repl.speech import SpeechError, speech_for

    try:
        return speech_for(session).listen()
    except SpeechError as err:
        return f"{err} Typing works as usual."


def stop_listening(session: Session) -> None:
    from repl.speech.feed import has_speech, speech_for

    if has_speech(session):
        speech_for(session).stop()


def run_plain(session: Session, lines: list[str] | None = None, limit: float = 300.0) -> int:
    """Non-terminal input: say each line in turn, run until the robot is idle, print everything, exit."""
    printer = EventPrinter(session, color=False)
    source = lines if lines is not None else sys.stdin
    feed_speech(session, printer)  # a recording given with --wav comes first
    for raw in source:
        line = raw.rstrip("\n")
        if not line.strip():
            continue
        sys.stdout.write(f"you> {line}\n")
        try:
            handle(session, line, printer)
        except Quit:
            return 0
        except Exception as err:  # one failing line must not lose the lines after it
            printer.flush()
            sys.stdout.write(report(f"handling {line[:60]!r}", err, session) + "\n")
    try:
        idle = session.run_until_idle(limit)
    except Exception as err:
        sys.stdout.write(report("running to the end", err, session) + "\n")
        idle = True
    printer.flush()
    if not idle:
        sys.stdout.write(f"(still busy after {limit:.0f}s of simulated time)\n")
        return 1
    return 0
