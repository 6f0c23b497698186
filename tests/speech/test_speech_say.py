"""`--say`: replies spoken by espeak-ng when it is installed; without it, one clear message."""
from __future__ import annotations

import os
import subprocess
import sys
import time
from pathlib import Path

import pytest

from repl.app import EventPrinter, handle
from repl.session import Session
from repl.speech import speak

ROOT = Path(__file__).resolve().parents[2]


def test_replies_are_handed_to_espeak_in_order(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    said = tmp_path / "said.txt"
    program = tmp_path / "espeak-ng"  # a stand-in that writes down what it was asked to say
    program.write_text(f"#!/bin/sh\nshift 3\necho \"$@\" >> {said}\n")
    program.chmod(0o755)
    session = Session("office")
    assert speak.start_saying(session, str(program)) is None
    printer = EventPrinter(session, color=False)
    handle(session, "Go to the Beta desk.", printer)
    handle(session, "Where are you?", printer)
    for _ in range(100):
        if said.is_file() and len(said.read_text().splitlines()) >= 2:
            break
        time.sleep(0.05)
    lines = said.read_text().splitlines()
    assert lines[0] == "OK." and lines[1].startswith("I am at")


def test_without_espeak_say_is_one_message_and_the_session_goes_on(tmp_path: Path) -> None:
    env = {**os.environ, "PATH": str(tmp_path)}  # no espeak-ng on it
    r = subprocess.run([sys.executable, "-m", "repl", "--say", "--plain"], input="Go to the Beta desk.\n", cwd=ROOT,
                       env=env, capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    assert "--say needs espeak-ng, which is not installed (Debian: apt-get install espeak-ng)" in r.stdout
    assert "robot: OK." in r.stdout and "Traceback" not in r.stderr
