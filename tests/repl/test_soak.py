"""`doinstead soak`: simulated mixed use of every world (the shipped conversations at other instants, faults, talk
and answers at odd moments) finds no exception, no silent stall, no false "done" and no growing memory. A short
run here; an hour with DOINSTEAD_THOROUGH=long."""
from __future__ import annotations

import os
import random
import subprocess
import sys
from pathlib import Path

import pytest
from thorough import LONG, THOROUGH

from repl import soak

ROOT = Path(__file__).resolve().parents[2]


def _soak_finds_nothing(minutes: float) -> soak.Figures:
    figures = soak.run(minutes, seed=5, root=ROOT / "transcripts")
    assert figures.worlds >= 5 and figures.conversations >= figures.worlds
    assert figures.faults and figures.odd and figures.done
    assert figures.findings == [], "\n".join(figures.findings)
    return figures


@pytest.mark.deeper
def test_a_short_soak_of_every_world_finds_nothing():
    # The soak runs for wall time: a quarter of a minute here (a core's worth of the daily run's time), a
    # minute in the thorough run, an hour with DOINSTEAD_THOROUGH=long
    _soak_finds_nothing(1.0 if THOROUGH else 0.25)


@pytest.mark.thorough
@pytest.mark.skipif(not LONG, reason="an hour: DOINSTEAD_THOROUGH=long")
def test_an_hour_s_soak_of_every_world_finds_nothing_and_no_memory_grows():
    figures = _soak_finds_nothing(60.0)
    # ten minutes a world: each is judged on its memory
    assert set(figures.memory) == set(soak.conversations(ROOT / "transcripts"))


def test_the_soak_finds_a_silent_stall():
    """The stall check can fail: a robot made to halt without asking is found standing still."""
    figures = soak.Figures()
    s = soak._Soak("office", random.Random(0), figures)
    s.s.say("Go to the Beta desk.")
    s.s.advance(0.5)
    s.s.goals.pause()  # halted, with no question asked
    s.rest()
    assert figures.findings and "still busy" in figures.findings[0]


def test_the_soak_finds_a_false_done():
    figures = soak.Figures()
    s = soak._Soak("office", random.Random(0), figures)
    s.s.goals.emit("achieved", "go to the Beta desk")  # said while nothing is done
    s.s.say("Go to the Beta desk.")
    s.s.advance(0.2)
    s.s.goals.emit("achieved", "go to the Beta desk")
    assert any("does not hold" in f for f in figures.findings)


def _doinstead_soak(minutes: str) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    out = subprocess.run([sys.executable, "-m", "repl", "soak", "--minutes", minutes, "--soak-world", "blocks"],
                         capture_output=True, text=True, cwd=ROOT, timeout=600, env=env)
    assert out.returncode == 0, out.stdout + out.stderr
    return out


def test_doinstead_soak_prints_its_figures_and_exits_0():
    out = _doinstead_soak("0.05")  # three seconds of wall time
    assert "conversations" in out.stdout and "\n0 findings" in out.stdout


@pytest.mark.thorough  # 45 s of wall time
def test_doinstead_soak_long_enough_to_judge_memory_prints_it():
    out = _doinstead_soak("0.75")
    # long enough for blocks' conversations to go round more than once: its memory is judged
    assert "conversations" in out.stdout and "blocks: traced memory" in out.stdout and "\n0 findings" in out.stdout
