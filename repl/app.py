"""The interactive REPL: a prompt-toolkit prompt beside a ticker that keeps the physics running in real time."""
from __future__ import annotations

import asyncio
import os
import sys
import time
from pathlib import Path
from typing import Callable

from prompt_toolkit import PromptSession
from prompt_toolkit.application import get_app_or_none
from prompt_toolkit.auto_suggest import AutoSuggestFromHistory
from prompt_toolkit.formatted_text import ANSI
from prompt_toolkit.output import ColorDepth
from prompt_toolkit.patch_stdout import patch_stdout
from prompt_toolkit.styles import Style

from rich.text import Text

from nlu.parser import build_in_background
from repl.commands import COMMANDS, Quit
from repl.completion import LiveCompleter
from repl.guard import report
from repl.history_file import history_at
# The handling of one line, shared with piped input (repl/lines.py); imported from here by the REPL's users too.
from repl.lines import (  # noqa: F401
    EventPrinter, asks_for_help, default_color, emit, feed_speech, handle, run_plain, say_heard, say_heard_in)
from repl.live_view import toolbar_text, view_of
from repl.pace import WorldClock
from repl.session import Session
from repl.speech.feed import Item, feed, waiting_speech
from repl.waiting import DEFAULT_LIMIT, Until, is_wait_command, not_reached, now, outcome, wait_for
from repl.worker import Worker, hear_argument
from sim2d.render import describe

TICK = 1 / 30  # how often the ticker wakes; the physics itself always steps at Session.dt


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
        if worker is not None and (ended := worker.ended()):
            printer.flush()  # the plan's lines first, then the end of the wait for them
            emit(Text(ended, style="dim"), printer.color)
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


async def run_interactive(session: Session, history: Path | None, listen: bool = False, window: bool = False,
                          speed: float = 1.0, view: bool = False, color: bool | None = None) -> None:
    build_in_background()  # the parser is analysed while the prompt first shows
    color = default_color() if color is None else color
    printer = EventPrinter(session, color=color)
    worker = Worker(session)
    live = view_of(session)
    live.interactive, live.on = True, view

    def redraw() -> None:
        app = get_app_or_none()
        if app is not None and live.due():
            app.invalidate()

    prompt = _prompt(session, worker, history, color)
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
        try:
            await _read_typing(session, printer, worker, prompt, lines, waiting, handler)
        finally:
            ticker.cancel()
            handler.cancel()
            stop_listening(session)
            if close_window is not None:
                close_window()


def _prompt(session: Session, worker: Worker, history: Path | None, color: bool) -> PromptSession[str]:
    """The prompt, with the live view as its bottom toolbar."""
    shown = [describe(session.world)]  # the world as last drawn, shown again while the worker has it

    def toolbar() -> ANSI:
        app = get_app_or_none()
        size = app.output.get_size() if app is not None else os.get_terminal_size()
        if worker.hearing.busy:  # a recording is decoded: the world goes on, the toolbar says how far it got
            return ANSI(toolbar_text(session, size.columns, size.rows, color, busy=worker.hearing.progress()))
        if worker.busy:  # the worker thread has the world: show what it is doing, not a half-made state
            return ANSI(toolbar_text(session, size.columns, size.rows, color, busy=worker.progress() or shown[0]))
        shown[0] = describe(session.world)
        return ANSI(toolbar_text(session, size.columns, size.rows, color))

    return PromptSession(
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


async def _read_typing(session: Session, printer: EventPrinter, worker: Worker, prompt: PromptSession[str],
                       lines: asyncio.Queue[str | Item], waiting: list[asyncio.Task[None]],
                       handler: asyncio.Task[None]) -> None:
    """Read typed lines into `lines` until the person leaves (Ctrl-D, or `:quit`, which ends the handler)."""
    warned = False  # Ctrl-D while the robot moves asks once
    while not handler.done():
        try:
            line = await prompt.prompt_async("you> ")
        except KeyboardInterrupt:
            if waiting:
                waiting[0].cancel()  # Ctrl-C during :wait stops waiting, during :hear stops decoding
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
            elif (path := hear_argument(line)) is not None:  # decoded off the loop: the world goes on
                waiting[:] = [asyncio.create_task(worker.hearing.run(session, path))]
                await asyncio.wait(waiting)
                emit(waiting.pop().result(), printer.color)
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
