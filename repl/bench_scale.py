"""`doinstead bench`'s figures a person feels (issue 29): the reply to a sentence shape never heard before,
with the parse cache emptied before every utterance, and a generated world of 1,000 places and 1,000 objects,
planned in and driven through by a real session."""
from __future__ import annotations

import tempfile
import time
from pathlib import Path

from nlu.parser import forget_parses
from repl.replay import replay_file
from repl.session import Session


def _percentile(spent: list[float], q: float) -> float:
    ordered = sorted(spent)
    return ordered[min(len(ordered) - 1, int(len(ordered) * q))]


def cold_reply_rows(transcripts: Path) -> list[tuple[str, str]]:
    """Said to replied for every utterance of the paper's scenario transcripts, each with the parse cache
    emptied first, so every sentence is a shape never heard before (the warm figure's cache is full from
    the transcripts before it, which is not what a person's first sentence meets); then the same utterances
    again with the cache kept (warm). CPU time is given too: a loaded machine blurs wall time, not CPU."""
    files = sorted(transcripts.rglob("scenario*.transcript"))
    cold = _replies_timed(files, cold=True)
    _replies_timed(files, cold=False)  # fills the cache: every shape of the scenarios heard before
    warm = _replies_timed(files, cold=False)
    if not cold[0]:
        return []
    return [(f"reply to an utterance of the paper's scenarios, parse cache cold before each ({len(cold[0])} said)",
             f"p50 {_percentile(cold[0], 0.5):.1f} ms, p99 {_percentile(cold[0], 0.99):.1f} ms wall (target < 20); "
             f"p50 {_percentile(cold[1], 0.5):.1f} ms, p99 {_percentile(cold[1], 0.99):.1f} ms CPU"),
            (f"reply to an utterance of the paper's scenarios, parse cache warm ({len(warm[0])} said)",
             f"p50 {_percentile(warm[0], 0.5):.1f} ms, p99 {_percentile(warm[0], 0.99):.1f} ms wall; "
             f"p50 {_percentile(warm[1], 0.5):.1f} ms, p99 {_percentile(warm[1], 0.99):.1f} ms CPU")]


def _replies_timed(files: list[Path], cold: bool) -> tuple[list[float], list[float]]:
    """(wall ms, CPU ms) of every reply in the transcripts replayed, the parse cache emptied before each
    utterance when `cold`."""
    wall: list[float] = []
    cpu: list[float] = []

    class Timed(Session):
        def say(self, text: str) -> list[str]:
            if cold:
                forget_parses()
            start, start_cpu = time.perf_counter(), time.process_time()
            try:
                return super().say(text)
            finally:
                wall.append((time.perf_counter() - start) * 1000)
                cpu.append((time.process_time() - start_cpu) * 1000)

    for f in files:
        replay_file(str(f), session_factory=Timed)
    return wall, cpu


_SYLLABLES = ("ba", "ko", "mi", "tu", "re", "sa", "lo", "ni", "du", "fe")


def label(i: int) -> str:
    """A made-up word for desk i ("bakomi"): a person says a desk's name, not its index."""
    return "".join(_SYLLABLES[(i // 10 ** k) % 10] for k in range(3))


def big_world_text(places: int, objects: int) -> str:
    """A generated office building: `places` desks in rows of 25, 3 m apart, and `objects` blocks spread over
    them. Each desk's label is a made-up word, so "go to the bakomi desk" is said as a person would."""
    lines = ['name = "office"', 'description = "generated: a building of many desks (the bench)"',
             "[robot]", "x = -3.0", "y = -3.0"]
    for i in range(places):
        x, y = (i % 25) * 3.0, (i // 25) * 3.0
        lines += ["[[place]]", f'name = "desk{i}"', f'label = "{label(i)} desk"', 'kind = "desk"', f"x = {x}", f"y = {y}",
                  "width = 1.2", "depth = 0.6", f"zone = {{ x = {x}, y = {y - 0.9}, radius = 0.4 }}"]
    for i in range(objects):
        lines += ["[[object]]", f'name = "block{i}"', 'kind = "block"', "size = 0.1", f'on = "desk{i % places}"']
    return "\n".join(lines) + "\n"


def big_world_rows(places: int = 1000, objects: int = 1000) -> list[tuple[str, str]]:
    """A session in the generated world: the world loaded, one "go to" planned (the goal manager's own plan,
    from the session's facts), and the session stepped while the robot drives there."""
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "big.toml"
        path.write_text(big_world_text(places, objects))
        start = time.perf_counter()
        s = Session(str(path))
        loaded = time.perf_counter() - start
    far = f"desk{places - 1}"
    state = s.facts()
    from planner.strips import Goal

    goal = Goal(frozenset({("at", "robot", far)}))
    start = time.perf_counter()
    found = s.goals.plan(state, goal)
    planned = (time.perf_counter() - start) * 1000
    replies = s.say(f"Go to the {label(places - 1)} desk.")
    steps, start, start_cpu = 0, time.perf_counter(), time.process_time()
    while not s.idle() and time.perf_counter() - start < 5.0:
        s.step()
        steps += 1
    spent, cpu = time.perf_counter() - start, time.process_time() - start_cpu
    rate, cpu_rate = (steps / spent if spent else 0.0), (steps / cpu if cpu else 0.0)
    took = "took" if replies and replies[0].startswith("OK") else f"not taken ({replies[:1]})"
    return [
        (f"a generated world of {places:,} places and {objects:,} objects: loaded into a session", f"{loaded:.2f} s"),
        (f"... 'go to' the farthest place planned ({len(found or [])} steps)", f"{planned:.1f} ms (target < 20)"),
        (f"... the session stepping while it drives there (the goal {took})",
         f"{rate:,.0f} steps/s wall, {cpu_rate:,.0f} per CPU second ({rate * Session.dt:,.0f}x and "
         f"{cpu_rate * Session.dt:,.0f}x real time; target >= 60x)"),
    ]
