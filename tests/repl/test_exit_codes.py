"""Exit codes are behaviour: what a person pipes in, and leaving, end with 0 where nothing went wrong.

Every shipped transcript's utterances are piped through the CLI (`python -m repl`), as a person would type
them: one process per world feeds all of that world's transcripts, one after another, each followed by a
wait until the robot is idle. A wait that never comes back is a stalled robot; a crash at exit is 139."""
from __future__ import annotations

import os
import subprocess
import sys
import tempfile
from collections import defaultdict
from pathlib import Path

import pytest

from repl.transcript import parse
from thorough import THOROUGH

ROOT = Path(__file__).resolve().parents[2]
TRANSCRIPTS = ROOT / "transcripts"


def _piped(module: str, *args: str, stdin: str, timeout: float = 600) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "XDG_DATA_HOME": tempfile.mkdtemp(prefix="doinstead-test-"), "NO_COLOR": "1"}
    store = Path(env["XDG_DATA_HOME"]) / "store.json"
    return subprocess.run([sys.executable, "-m", module, "--store", str(store), *args], input=stdin,
                          capture_output=True, text=True, cwd=ROOT, timeout=timeout, env=env)


def _typed(path: Path) -> list[str]:
    """The lines a person would type to act a transcript out: what is said, waits as `:wait`, faults as
    `:fault`; then a wait until the robot is idle, so the next transcript starts on a still robot."""
    out: list[str] = []
    for step in parse(path.read_text(encoding="utf-8"), str(path)).steps:
        ln = step.line
        if ln.kind == "say" and ln.text.strip():
            out.append(ln.text)
        elif ln.kind == "wait":
            out.append(f":wait {ln.seconds:g}s")
        elif ln.kind == "until":
            out.append(f":wait until {ln.until} {ln.text}".rstrip())
        elif ln.kind == "fault":
            out.append(f":fault {ln.text}")
    return out + [":wait until idle"]


def _by_world() -> dict[str, list[Path]]:
    worlds: dict[str, list[Path]] = defaultdict(list)
    for path in sorted(TRANSCRIPTS.rglob("*.transcript")):
        t = parse(path.read_text(encoding="utf-8"), str(path))
        if t.store is None and not t.world.endswith(".toml"):  # a store or a world file of its own: replay's
            worlds[t.world].append(path)
    return dict(worlds)


BY_WORLD = _by_world()
# The daily run pipes every eighth transcript of each world (each is replayed in process by
# tests/repl/test_transcripts.py); the thorough run all of them.
SAMPLE = 1 if THOROUGH else 8


@pytest.mark.deeper
@pytest.mark.parametrize("world", sorted(BY_WORLD))
def test_every_shipped_transcript_piped_through_the_cli_exits_0_and_never_stalls(world):
    paths = BY_WORLD[world][::SAMPLE]
    lines = [line for path in paths for line in _typed(path)]
    out = _piped("repl", "--world", world, stdin="\n".join(lines) + "\n")
    assert out.returncode == 0, (world, out.returncode, out.stderr[-500:], out.stdout[-1500:])
    assert "Traceback" not in out.stdout + out.stderr and "extern" not in out.stderr
    assert "internal error" not in out.stdout.lower(), out.stdout[-1500:]
    stalled = [ln for ln in out.stdout.splitlines() if ln.startswith("Stopped waiting until idle")]
    assert not stalled, (world, stalled, out.stdout[-2000:])


MIXED = "go to the right desk\nWhere is the blue block?\nGo to the Beta desk.\nActually, the Alpha desk.\nThanks.\n"


@pytest.mark.parametrize("module", ["repl", "repl.cli"])
def test_leaving_through_the_interpreter_s_own_exit_is_0_without_a_word_on_stderr(module):
    # `python -m repl.cli` (and tests/fast_repl.py) leave through the interpreter's last garbage collection,
    # in which pymunk's bodies used to be freed after its callbacks were gone: 139 in 24 of 40 sessions.
    for said in (MIXED, "Go to the Beta desk.\n:quit\n", "what are you holding?\n"):
        out = _piped(module, stdin=said, timeout=120)
        assert out.returncode == 0, (module, said, out.returncode, out.stderr[-300:])
        assert "extern" not in out.stderr and "robot:" in out.stdout
