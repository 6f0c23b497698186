"""One line typed or heard, handled and its events printed; and piped input, handled line by line."""
from __future__ import annotations

import os
import sys

from prompt_toolkit import print_formatted_text
from prompt_toolkit.formatted_text import ANSI
from rich.text import Text

from planner.help_examples import examples, pointer
from repl.commands import Quit, dispatch
from repl.guard import report
from repl.session import Session
from repl.speech.feed import HEARD_PROMPT, Item, feed, heard_text, say_heard_text, say_typed
from repl.speech.speak import speaker_of
from repl.view import event_text, to_ansi
from repl.waiting import is_wait_command
from repl.worker import Worker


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
            shown = event_text(e) if e.kind == "reply" or self.session.show_trace else None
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
        shown = dispatch(session, line)
        if is_wait_command(line):
            printer.flush()  # what happened while time passed comes before the wait's outcome
        emit(shown, printer.color)
    elif asks_for_help(line):
        emit(help_pointer(session), printer.color)
    else:
        say_typed(session, line)
    printer.flush()
    if not realtime:
        feed_speech(session, printer)


def say_heard(session: Session, item: Item, printer: EventPrinter) -> None:
    """An utterance heard is shown marked as speech and said like a typed line; a speech message is shown."""
    if item.kind == "heard":
        text = show_heard(session, item, printer)
        say_heard_text(session, text, item.confidence)  # asked about first when heard unsurely
    else:
        emit(Text(item.text, style="problem"), printer.color)
    printer.flush()


def show_heard(session: Session, item: Item, printer: EventPrinter) -> str:
    """The words taken of an utterance heard (its n-best re-ranked by what the session understands now),
    shown marked as speech."""
    text = heard_text(session, item)
    emit(Text(HEARD_PROMPT, style="dim") + Text(text), printer.color)
    return text


async def say_heard_in(worker: Worker, item: Item, printer: EventPrinter) -> None:
    """say_heard, with what is heard understood and planned in the worker's thread as a typed line is."""
    if item.kind != "heard":
        say_heard(worker.session, item, printer)
        return
    text = show_heard(worker.session, item, printer)
    await worker.run(text, lambda: say_heard_text(worker.session, text, item.confidence))
    printer.flush()


def feed_speech(session: Session, printer: EventPrinter) -> int:
    """Say everything heard and waiting, advancing simulated time by the gaps between utterances."""

    def advance(seconds: float) -> None:
        session.advance(seconds)
        printer.flush()

    return feed(session, lambda item: say_heard(session, item, printer), advance=advance)


def asks_for_help(line: str) -> bool:
    """`help` or `?` typed as an instruction: a person looking for the REPL's help, not talking to the robot."""
    return line.strip().lower().rstrip("!.") in ("help", "?", "help?", "h")


def help_pointer(session: Session) -> Text:
    """Typed "help": where the help is, and sentences to say made from the world loaded."""
    return Text(pointer(examples(session.scene(), session.entities)), style="dim")


def default_color() -> bool:
    """NO_COLOR (no-color.org) turns colour off, which also makes the output easy to match in tests."""
    return "NO_COLOR" not in os.environ


def _run_until_settled(session: Session, limit: float) -> bool:
    """Step until the robot is idle or stands waiting on its own question, for at most `limit` seconds."""
    end = session.time + limit
    while not session.idle() and session.waiting_on() is None and session.time < end:
        session.step()
    return session.idle() or session.waiting_on() is not None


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
        idle = _run_until_settled(session, limit)
    except Exception as err:
        sys.stdout.write(report("running to the end", err, session) + "\n")
        idle = True
    printer.flush()
    if (asked := session.waiting_on()) is not None and not session.idle():
        sys.stdout.write(f"(waiting for an answer to {asked!r})\n")
        return 0
    if not idle:
        sys.stdout.write(f"(still busy after {limit:.0f}s of simulated time)\n")
        return 1
    return 0
