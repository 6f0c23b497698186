"""The fuzzer's hostile-file and odd-moment kinds (issue 27), kept apart from repl/fuzz.py's own.

- hostile TOML (nested thousands deep, megabytes long, numbers beyond a float or nearer 0 than any length)
  given to each reader of a person's files: a world file, the config file, a transcript's `# world:`;
- device files, named pipes and directories given to every path option: --config, --world, a transcript,
  the store, the history. Each must be refused with its own error within a few seconds, never hang;
- huge numbers typed, and bad heard-lines in transcripts (refused at their line);
- answers to the robot's questions at odd moments: a task, a halt at a random instant, an answer at another;
  the robot must be idle within the limit afterwards, or be asking (no silent stall)."""
from __future__ import annotations

import contextlib
import io
import os
import random
import tempfile
import threading
from pathlib import Path
from typing import Any, Callable

from planner.store import Store, StoreError
from repl.config import load_config
from repl.history_file import history_at
from repl.replay import replay_file
from repl.transcript import TranscriptError, parse
from sim2d import WorldError
from sim2d.world_file import load_world_spec

HANG = 5.0  # wall seconds a file case may take before it counts as a hang
STALL = 300.0  # simulated seconds the robot may take to be idle after an answer

HALTS = ["Wait.", "No!", "Sorry, I mean the Beta desk.", "Hold on.", "No, wait.", "Stop, no, the other one."]
ANSWERS = ["Go to the Alpha desk.", "go to the beta desk pls", "Pick up the red block.", "yes", "no", "the blue one",
           "Never mind.", "Go on.", "Scratch that last step.", "What are you doing?", "Thanks."]
TASKS = ["Retrieve the blue block.", "Go to the Beta desk.", "Pick up the red block.", "Let me show you how to tidy up."]
BAD_HEARD = ["(heard 1.5)", "(heard -1)", "(heard)", "(heard x)", "(heard 0.5", "(Heard 9)", "(heard nan)", "(heard 1e9)"]


def _toml(rnd: random.Random) -> str:
    kind = rnd.choice(["deep", "deep_table", "long", "huge", "tiny", "subnormal"])
    depth = rnd.choice([100, 500, 3000, 20000])
    if kind == "deep":
        return "x = " + "[" * depth + "]" * depth + "\n"
    if kind == "deep_table":
        return "x = " + "{a = " * depth + "1" + "}" * depth + "\n"
    if kind == "long":
        return "# " + "x" * rnd.choice([2 << 20, 5 << 20]) + "\n"
    value = {"huge": "1" + "0" * rnd.choice([20, 400, 5000]), "tiny": "1e-300", "subnormal": "1e-320"}[kind]
    return f'name = "w"\ngrid = {value}\n[robot]\nx = {value}\ny = 0\n'


def _special(rnd: random.Random, folder: Path) -> Path:
    kind = rnd.choice(["fifo", "zero", "full", "null", "dir", "long_name", "dangling"])
    if kind == "fifo":
        path = folder / f"pipe{rnd.randrange(10**6)}.toml"
        os.mkfifo(path)
        return path
    return {"zero": Path("/dev/zero"), "full": Path("/dev/full"), "null": Path("/dev/null"), "dir": folder,
            "long_name": folder / ("n" * 5000 + ".toml"), "dangling": folder / "gone" / "x.toml"}[kind]


def _readers(folder: Path) -> dict[str, Callable[[Path], Any]]:
    """Each path option, read as the CLI reads it; the errors each may end in are its own."""
    def world(p: Path) -> Any:
        try:
            return load_world_spec(p)
        except WorldError:
            return None

    def transcript(p: Path) -> Any:
        t = folder / "t.transcript"
        t.write_text(f"# world: {p}\n> Go to the Beta desk.\n", encoding="utf-8")
        for source in (t, p):
            try:
                replay_file(source)
            except TranscriptError:
                pass

    def store(p: Path) -> Any:
        try:
            return Store.open(p)
        except StoreError:
            return None

    return {"--world": world, "--config": load_config, "# world:": transcript, "--store": store,
            "--history": lambda p: list(history_at(p).load_history_strings())}


def _bounded(what: str, fn: Callable[[], Any]) -> str | None:
    """Run fn in a thread; a finding when it raises or takes longer than HANG (a hang: the thread is left)."""
    error: list[BaseException] = []

    def body() -> None:
        try:
            fn()
        except BaseException as err:  # noqa: BLE001 -- any exception is the finding
            error.append(err)

    def quiet() -> None:  # the readers' own warnings ("history not kept ...") are theirs to say, not the fuzzer's
        with contextlib.redirect_stderr(io.StringIO()):
            body()

    worker = threading.Thread(target=quiet, daemon=True)
    worker.start()
    worker.join(HANG)
    if worker.is_alive():
        return f"{what} hung for over {HANG:g} s"
    if error:
        return f"{what} raised {type(error[0]).__name__}: {str(error[0])[:80]}"
    return None


def file_case(rnd: random.Random) -> tuple[str, str | None]:
    """One hostile file given to one path option: (what was given, a finding or None)."""
    with tempfile.TemporaryDirectory(prefix="doinstead-fuzz-") as name:
        folder = Path(name)
        readers = _readers(folder)
        option = rnd.choice(list(readers))
        if rnd.random() < 0.5:
            path = folder / "hostile.toml"
            path.write_text(_toml(rnd), encoding="utf-8")
            given = f"{option} hostile TOML"
        else:
            path = _special(rnd, folder)
            given = f"{option} {str(path)[-40:]}"
        return given, _bounded(given, lambda: readers[option](path))


def heard_line_case(rnd: random.Random) -> tuple[str, str | None]:
    """A bad heard-line in a transcript must be refused at its line."""
    bad = rnd.choice(BAD_HEARD)
    text = f"# world: office\n> Go to the Beta desk.\n> {bad} go to the alpha desk\n"
    try:
        parse(text, "fuzz.transcript")
    except TranscriptError as err:
        return bad, None if ":3:" in str(err) else f"{bad} refused, but not at its line: {err}"
    return bad, f"the bad heard-line {bad!r} was read as words"


def odd_moment_case(rnd: random.Random, session: Any) -> tuple[str, str | None]:
    """A task, a halt at a random instant, an answer at another: the robot must not stand still without a word."""
    said = [rnd.choice(TASKS), rnd.choice(HALTS), rnd.choice(ANSWERS)]
    number = f"{rnd.choice(['Move left', 'Deliver meal number', 'Go'])} {'9' * rnd.choice([10, 400, 4301])}"
    if not session.say(number):
        return " / ".join(said), f"no reply to a number of many digits: {number[:40]!r}"
    for line in said:
        session.advance(rnd.choice([0.0, 0.2, 1.0, 3.0]))
        session.say(line)
    # busy, yet not halted on its question "What should I do instead?": a stall without a word. Halted, it
    # waits for the person, who was asked; anything else taken ("OK.") must run.
    if not session.run_until_idle(STALL) and not session.talk.halted:
        return " / ".join(said), f"still busy {STALL:g} s after {' / '.join(said)!r} (a silent stall)"
    return " / ".join(said), None
