"""The interactive REPL: a prompt-toolkit prompt beside a ticker that keeps the physics running in real time."""
from __future__ import annotations

import asyncio
import os
import sys
import time
from pathlib import Path
from typing import Callable

from prompt_toolkit import PromptSession, print_formatted_text
from prompt_toolkit.application import get_app_or_none
from prompt_toolkit.auto_suggest import AutoSuggestFromHistory
from prompt_toolkit.formatted_text import ANSI
from prompt_toolkit.history import FileHistory, History, InMemoryHistory
from prompt_toolkit.output import ColorDepth
from prompt_toolkit.patch_stdout import patch_stdout
from prompt_toolkit.styles import Style

from rich.text import Text

from nlu.parser import build_in_background
from repl.commands import COMMANDS, Quit, dispatch
from repl.completion import LiveCompleter
from repl.guard import report
from repl.live_view import toolbar_text, view_of
from repl.pace import WorldClock
from repl.session import Session
from repl.speech.feed import HEARD_PROMPT, Item, feed, heard_text, say_heard_text, say_typed, waiting_speech
from repl.speech.speak import speaker_of
from repl.view import event_text, to_ansi
from repl.waiting import DEFAULT_LIMIT, Until, is_wait_command, not_reached, now, outcome, wait_for
from repl.worker import Worker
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
    place = next((e.label for e in session.entities if e.sem_type == "location"), None)
    example = f" Or tell the robot what to do, e.g. 'Go to {place}.'" if place else ""
    return Text(f"Type :help for the meta-commands (:where, :plan, :view on ...).{example}", style="dim")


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


STEP_BUDGET = TICK / 2  # wall seconds a tick may spend stepping: a fast --speed beyond the machine keeps the prompt quick


async def _tick(session: Session, printer: EventPrinter, worker: Worker | None = None, speed: float = 1.0,
                redraw: Callable[[], None] | None = None, heard: Callable[[Item], None] | None = None) -> None:
    """Step the physics to keep pace with the wall clock (`speed` times as fast) while the prompt waits for
    typing; say what was heard (microphone, `--wav`, `:hear`) when its time comes, or hand it to `heard`
    (which queues it with the typed lines, for the worker); `redraw` the live view. While the worker plans
    what was said, the world waits for it, and a stop or a correction heard meanwhile stops the planning."""
    clock = WorldClock(speed)
    last = clock()
    owed = 0.0
    heard_at = [clock()]  # when the last heard utterance was said

    def due(item: Item) -> bool:
        return item.kind != "heard" or clock() - heard_at[0] >= item.gap

    def say(item: Item) -> None:
        if item.kind == "heard":
            heard_at[0] = clock()
        try:
            if heard is not None:
                heard(item)
            else:
                say_heard(session, item, printer)
        except Exception as err:  # a bug must not stop the ticker
            emit(report("saying what was heard", err, session), printer.color)

    while True:
        await asyncio.sleep(TICK)
        now = clock()
        # after a stall, don't race to catch up: a second of the world at most, or two ticks' worth when faster
        owed = min(owed + now - last, max(1.0, 2 * speed * TICK))
        last = now
        if worker is not None and worker.busy:
            owed = 0.0  # simulated time stands still while the plan is made: the plan is for the world it saw
            printer.flush()
            said = worker.announce()
            if said:
                emit(Text(said, style="dim"), printer.color)
            for item in waiting_speech(session):  # heard meanwhile: said once the plan is made, but a
                worker.heard(item.text, item.confidence)  # stop or a sure correction stops it now
            continue
        try:
            began = time.monotonic()
            while owed >= session.dt and time.monotonic() - began < STEP_BUDGET:
                session.step()
                owed -= session.dt
            printer.flush()
            feed(session, say, due=due)
            if redraw is not None:
                redraw()
        except Exception as err:  # the clock must never stop: report, halt the robot, keep ticking
            owed = 0.0
            emit(report("the physics clock", err, session), printer.color)


def default_color() -> bool:
    """NO_COLOR (no-color.org) turns colour off, which also makes the output easy to match in tests."""
    return "NO_COLOR" not in os.environ


async def run_interactive(session: Session, history: Path | None, listen: bool = False, window: bool = False,
                          speed: float = 1.0, view: bool = False, color: bool | None = None) -> None:
    build_in_background()  # the parser is analysed while the prompt first shows
    color = default_color() if color is None else color
    printer = EventPrinter(session, color=color)
    worker = Worker(session)
    shown = [describe(session.world)]
    live = view_of(session)
    live.interactive, live.on = True, view

    def toolbar() -> ANSI:
        app = get_app_or_none()
        size = app.output.get_size() if app is not None else os.get_terminal_size()
        if worker.busy:  # the worker thread has the world: show what it is doing, not a half-made state
            return ANSI(toolbar_text(session, size.columns, size.rows, color, busy=worker.progress() or shown[0]))
        shown[0] = describe(session.world)
        return ANSI(toolbar_text(session, size.columns, size.rows, color))

    def redraw() -> None:
        app = get_app_or_none()
        if app is not None and live.due():
            app.invalidate()

    prompt: PromptSession[str] = PromptSession(
        history=history_at(history),
        completer=LiveCompleter(session, COMMANDS),
        complete_while_typing=False,
        auto_suggest=AutoSuggestFromHistory(),
        bottom_toolbar=toolbar,
        # the toolbar draws its own reverse status line; without colour, prompt-toolkit's menus have none either
        style=Style.from_dict({"bottom-toolbar": "noreverse"}),
        color_depth=None if color and default_color() else ColorDepth.DEFAULT if color else ColorDepth.MONOCHROME,
        refresh_interval=0.25,
    )
    emit(f"doinstead — world '{session.world_name}'. Type an instruction, or :help.", printer.color)
    if listen:
        emit(Text(start_listening(session)), printer.color)
    lines: asyncio.Queue[str | Item] = asyncio.Queue()  # typed lines and utterances heard, in order
    waiting: list[asyncio.Task[None]] = []  # the :wait under way, which Ctrl-C stops

    def heard(item: Item) -> None:
        # what is heard during a :wait is said as it comes, as the wait is for what happens meanwhile
        if waiting:
            say_heard(session, item, printer)
        else:
            lines.put_nowait(item)

    with patch_stdout(raw=True):
        ticker = asyncio.create_task(_tick(session, printer, worker, speed=speed, redraw=redraw, heard=heard))
        handler = asyncio.create_task(_handle_lines(session, printer, worker, lines, prompt, waiting))
        close_window = _window(session, printer, worker) if window else None
        warned = False  # Ctrl-D while the robot moves asks once
        try:
            while not handler.done():
                try:
                    line = await prompt.prompt_async("you> ")
                except KeyboardInterrupt:
                    if waiting:
                        waiting[0].cancel()  # Ctrl-C during :wait stops waiting
                    continue  # Ctrl-C clears the line
                except EOFError:
                    if handler.done() or warned or (session.idle() and not worker.busy):
                        break  # (:quit ends the prompt this way too)
                    warned = True
                    doing = "planning" if worker.busy else session.running() or "between steps"
                    emit(Text(f"The robot is still busy ({doing}). Press Ctrl-D again to leave, or say "
                              "'stop' first.", style="problem"), printer.color)
                    continue
                warned = False
                worker.typed(line)
                lines.put_nowait(line)
        finally:
            ticker.cancel()
            handler.cancel()
            stop_listening(session)
            if close_window is not None:
                close_window()


def _window(session: Session, printer: EventPrinter, worker: Worker) -> Callable[[], None]:
    """`--window`: mirror the world in a pygame window (repl/window.py); without pygame, one line."""
    from repl.window import start_window

    return start_window(session, lambda line: emit(Text(line), printer.color), busy=lambda: worker.busy)


async def _handle_lines(session: Session, printer: EventPrinter, worker: Worker, lines: asyncio.Queue[str | Item],
                        prompt: PromptSession[str], waiting: list[asyncio.Task[None]]) -> None:
    """Handle typed lines and utterances heard in order: a meta-command on the loop, an utterance in the
    worker, a `:wait` while the ticker runs (lines typed meanwhile wait for it, as in a piped script). `:quit`
    ends the prompt."""
    while True:
        line = await lines.get()
        label = line.text if isinstance(line, Item) else line
        try:
            if isinstance(line, Item):
                await say_heard_in(worker, line, printer)
            elif is_wait_command(line):
                waiting[:] = [asyncio.create_task(wait_live(session, line.strip()[len(":wait"):], printer))]
                await asyncio.wait(waiting)
                waiting.clear()
            elif line.strip().startswith(":") or not line.strip() or asks_for_help(line):
                handle(session, line, printer, realtime=True)
            else:
                await worker.say(line)
                printer.flush()
        except Quit:
            if prompt.app.is_running:
                prompt.app.exit(exception=EOFError())
            return
        except Exception as err:  # a bug in a handler must not end the session
            emit(report(f"handling {label[:60]!r}", err, session), printer.color)


async def wait_live(session: Session, arg: str, printer: EventPrinter) -> None:
    """`:wait` in the REPL: the ticker keeps the physics running while this waits for the wait to be over,
    so what happens meanwhile is shown as it happens; Ctrl-C stops waiting."""
    wait = wait_for(session, arg)
    if isinstance(wait, str):
        emit(wait, printer.color)
        return
    began = session.time
    until = Until(session, wait) if wait.until else None
    end = began + (wait.seconds if until is None else DEFAULT_LIMIT)
    why: str | None = None
    try:
        while not (until is not None and until.reached()):
            if session.time >= end - session.dt / 2:
                why = None if until is None else not_reached(session, DEFAULT_LIMIT)
                break
            await asyncio.sleep(TICK)
    except asyncio.CancelledError:  # Ctrl-C at the prompt cancels this wait's task; the REPL goes on
        task = asyncio.current_task()
        if task is None or task.uncancel() > 0:
            raise  # cancelled for another reason too: leave
        why = f"Ctrl-C after {session.time - began:.1f}s (now: {now(session)})"
    printer.flush()
    emit(outcome(wait, why, session.time - began), printer.color)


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
