"""`doinstead bench`: speed figures for the parts a person waits on, printed, never asserted."""
from __future__ import annotations

import json
import os
import platform
import resource
import subprocess
import sys
import time
from pathlib import Path
from typing import Callable

from nlu import understand
from nlu.parser import forget_parses
from planner.domain import Domain
from planner.library import schemas_for
from planner.strips import Goal, plan
from planner.tasking import goal_for
from repl import bench_kitchen, bench_scale
from repl.replay import replay_file
from repl.session import Session
from sim2d import World, list_worlds
from sim2d.world_file import parse_world


def _rate(fn: Callable[[], object], seconds: float = 0.5) -> float:
    """Calls per second over at least `seconds` of wall time."""
    n, start = 0, time.perf_counter()
    while (elapsed := time.perf_counter() - start) < seconds:
        fn()
        n += 1
    return n / elapsed


def _drive_steps_per_second(seconds: float = 0.5) -> float:
    """Whole drives to the Beta desk, so every step counted is one with the robot moving."""
    steps, start = 0, time.perf_counter()
    while time.perf_counter() - start < seconds:
        s = Session("office")
        s.say("Go to the Beta desk.")
        while not s.idle():
            s.step()
            steps += 1
    return steps / (time.perf_counter() - start)


def _step_cost(name: str, steps: int = 3000) -> tuple[float, float]:
    """World.step against the pymunk space.step inside it, while the robot drives (to the place farthest from
    where it stands, again and again): (World.step calls per second, World.step time / space.step time).
    The space's step is timed in place, so both figures are for the same space in the same states."""
    world = World.from_name(name)
    inner = world.space.step
    spent = [0.0]

    def timed(dt: float) -> None:
        t = time.perf_counter()
        inner(dt)
        spent[0] += time.perf_counter() - t

    world.space.step = timed  # type: ignore[method-assign]
    home = world.robot_body.position
    far = max(world.spec.places, key=lambda p: (p.zone.x - home.x) ** 2 + (p.zone.y - home.y) ** 2)
    start = time.perf_counter()
    for _ in range(steps):
        if world.status != "running":
            # back to the start for the next drive (the bench's doing, not the world's): there and again
            world.robot_body.position = world.control_body.position = home
            world.robot_body.velocity = (0.0, 0.0)
            world.start("goTo", (far.name,))
        world.step()
    whole = time.perf_counter() - start
    return steps / whole, whole / spent[0]


def _median_ms(fn: Callable[[], object], times: int = 5) -> float:
    spent = []
    for _ in range(times):
        start = time.perf_counter()
        fn()
        spent.append(time.perf_counter() - start)
    return sorted(spent)[len(spent) // 2] * 1000


def _meal_problem(foods: int, plates: int, meal: int) -> tuple[Domain, frozenset, Goal]:
    """A kitchen of `foods` foods in their bins and `plates` plates; the meal is the first `meal` foods on plate 1."""
    names = [f"food{i}" for i in range(foods)]
    places = [f"bin{i}" for i in range(foods)] + [f"plate{j}" for j in range(plates)]
    schemas = schemas_for(["goTo", "graspObject", "placeObject"])
    domain = Domain.of(schemas, {"place": places, "object": names})
    state = frozenset({("handempty", "robot")} | {("on", f, f"bin{i}") for i, f in enumerate(names)})
    order = tuple(("on", f, "plate0") for f in names[:meal])
    return domain, state, Goal(frozenset(order), order=order)


def _office_problem(desks: int) -> tuple[Domain, frozenset]:
    """An office of `desks` desks, a block on each, the robot at the first desk."""
    blocks, places = [f"block{i}" for i in range(desks)], [f"desk{i}" for i in range(desks)]
    domain = Domain.of(schemas_for(["goTo", "graspObject", "placeObject"]), {"place": places, "object": blocks})
    state = frozenset({("handempty", "robot"), ("at", "robot", "desk0")} | {("on", b, f"desk{i}") for i, b in enumerate(blocks)})
    return domain, state


def office_world(desks: int) -> World:
    """The generated office building of `desks` desks, a block on each (for the bench)."""
    return World(parse_world(bench_scale.big_world_text(desks, desks), f"<office of {desks} desks>"))


def _fd_figure(domain: Domain, state: frozenset, goal: Goal, ours_ms: float) -> str:
    """Fast Downward's whole process on the same problem, when the fd extra is installed (target: ours 2x faster)."""
    from planner import fd

    if not fd.available():
        return " (FD not installed: pip install -e '.[fd]')"
    start = time.perf_counter()
    found = fd.solve_with_fd(state, goal, [], schemas=list(domain.schemas), objects={t: list(n) for t, n in domain.objects},
                             search=fd.SATISFICING)
    took = (time.perf_counter() - start) * 1000
    return f"; FD lama-first, whole process: {took:,.0f} ms, {len(found or [])} steps ({took / ours_ms:,.0f}x ours; target >= 2x)"


def _startup_seconds() -> float:
    """A new process to a session ready for the prompt: imports, world, lexicon, grammar (median of 3)."""
    spent = []
    for _ in range(3):
        start = time.perf_counter()
        subprocess.run([sys.executable, "-c", "import repl.app; from repl.session import Session; Session('office')"],
                       check=True)
        spent.append(time.perf_counter() - start)
    return sorted(spent)[1]


def _scale_rows() -> list[tuple[str, str]]:
    """Planning as the world grows (issue 14): the cost follows the goal, not the number of places."""
    rows = []
    for foods, plates, meal in ((9, 1, 3), (20, 1, 3), (40, 1, 3), (80, 1, 3), (80, 3, 4)):
        domain, state, goal = _meal_problem(foods, plates, meal)
        found = plan(state, goal, domain.ground(state, goal))
        ms = _median_ms(lambda: plan(state, goal, domain.ground(state, goal)))
        rows.append((f"meal of {meal} foods among {foods}, {plates} plate(s): {len(found or [])} steps, "
                     f"{len(domain.ground(state, goal))} of {domain.size:,} ground actions",
                     f"{ms:.1f} ms{_fd_figure(domain, state, goal, ms)}"))
    for desks in (20, 80, 200):
        domain, state = _office_problem(desks)
        pick = Goal(frozenset({("holding", "robot", f"block{desks - 1}")}))
        ms = _median_ms(lambda: plan(state, pick, domain.ground(state, pick)))
        rows.append((f"pick up a block in an office of {desks} desks ({domain.size:,} ground actions)", f"{ms:.2f} ms"))
    domain, state = _office_problem(200)
    go = Goal(frozenset({("at", "robot", "desk199")}))
    rows.append(("go to one of 200 places", f"{_median_ms(lambda: plan(state, go, domain.ground(state, go))):.2f} ms (target < 20)"))
    world = office_world(200)
    per = _rate(world.facts)
    rows.append(("World.facts() with 200 objects and 200 places", f"{1000 / per:.2f} ms (target < 1)"))
    return rows


def _reply_latency(transcripts: Path) -> tuple[int, float, float, float] | None:
    """Said to replied, for every utterance of the paper's scenario transcripts (scenario*.transcript), each
    replayed in full: (utterances, p50, p99, slowest) in ms; None when there are none."""
    spent: list[float] = []

    class Timed(Session):
        def say(self, text: str) -> list[str]:
            start = time.perf_counter()
            try:
                return super().say(text)
            finally:
                spent.append((time.perf_counter() - start) * 1000)

    files = sorted(transcripts.rglob("scenario*.transcript"))
    for f in files:  # a first round warms the parse cache (a sentence shape heard before): its slowest is kept
        replay_file(str(f), session_factory=Timed)
    cold = max(spent, default=0.0)
    spent.clear()
    for _ in range(3):
        for f in files:
            replay_file(str(f), session_factory=Timed)
    if not spent:
        return None
    spent.sort()
    return len(spent), spent[len(spent) // 2], spent[min(len(spent) - 1, int(len(spent) * 0.99))], cold


def run(transcripts: Path | None = None) -> list[tuple[str, str]]:
    rows: list[tuple[str, str]] = []
    steps = _drive_steps_per_second()
    rows.append(("physics steps per second while driving", f"{steps:,.0f} ({steps * Session.dt:,.0f}x real time)"))
    for name in list_worlds():
        rate, ratio = _step_cost(name)
        rows.append((f"World.step while driving, {name}",
                     f"{rate:,.0f} steps/s (target >= 20,000), {ratio:.2f}x its space.step (target <= 2)"))
    s = Session("office")
    lex = s.lexicon
    per = _rate(lambda: understand("Actually, go to the Alpha desk.", lex))
    rows.append(("utterances understood per second, shape seen before", f"{per:,.0f} ({1000 / per:.2f} ms each)"))
    per = _rate(lambda: (forget_parses(), understand("Actually, go to the Alpha desk.", lex)))
    rows.append(("utterances understood per second, a new shape (Earley)", f"{per:,.0f} ({1000 / per:.2f} ms each)"))
    goal = Goal(frozenset({("at", "robot", "alpha_desk")}))
    assert s.goals.domain is not None
    office = s.goals.domain
    plans = _rate(lambda: plan(frozenset(), goal, office.ground(frozenset(), goal)))  # not the goal manager's kept answer
    rows.append(("office plans per second (grounded per problem, breadth-first)", f"{plans:,.0f} ({1000 / plans:.2f} ms each)"))
    kitchen = Session("kitchen")
    meal = goal_for(kitchen.scene().at, understand("Deliver meal number three.", kitchen.lexicon).resolved)  # type: ignore[arg-type]
    state = kitchen.facts()
    assert kitchen.goals.domain is not None and meal is not None
    start = time.perf_counter()
    found = kitchen.goals.plan(state, meal)
    used = len(kitchen.goals.domain.ground(state, meal))
    rows.append((f"kitchen meal plan ({len(found or [])} steps, {used} of {kitchen.goals.domain.size} ground actions)",
                 f"{(time.perf_counter() - start) * 1000:.1f} ms"))
    rows += _scale_rows()
    rows += bench_scale.big_world_rows()  # a generated building of 1,000 places and 1,000 objects
    rows += bench_kitchen.rows()  # the capacity-bound kitchen, ours against FD on the same PDDL
    building = Session("building")
    said = ["Turn right forty five degrees.", "Move forward ten feet.", "No, north west.", "Go ten feet east."]
    per = _rate(lambda: [(forget_parses(), understand(t, building.lexicon)) for t in said]) * len(said)
    rows.append(("navigation utterances understood per second, new shapes", f"{per:,.0f} ({1000 / per:.2f} ms each)"))
    building.say("Turn right ninety degrees.")
    building.advance(0.5)
    start = time.perf_counter()
    building.say("I mean left.")  # understood, the undo planned from the pose, and started
    rows.append(("navigation correction mid-turn, said to started", f"{(time.perf_counter() - start) * 1000:.1f} ms"))
    start = time.perf_counter()
    Session("office")
    rows.append(("session start-up, in a process that has imported everything", f"{(time.perf_counter() - start) * 1000:.1f} ms"))
    rows.append(("start-up of a new process to a session ready for the prompt", f"{_startup_seconds():.2f} s (target < 0.3)"))
    if transcripts is not None and transcripts.is_dir():
        files = sorted(transcripts.rglob("*.transcript"))
        start = time.perf_counter()
        passed = sum(replay_file(str(f)).passed for f in files)
        wall = time.perf_counter() - start
        rows.append((f"headless replay of {len(files)} transcripts ({passed} pass)", f"{wall:.2f} s wall"))
        latency = _reply_latency(transcripts)
        if latency is not None:
            n, p50, p99, worst = latency
            rows.append((f"reply to an utterance of the paper's scenarios ({n} said)",
                         f"p50 {p50:.1f} ms, p99 {p99:.1f} ms (target < 20); a shape not heard before: up to {worst:.0f} ms"))
        rows += bench_scale.cold_reply_rows(transcripts)
    elif transcripts is not None:  # run outside the checkout: say so rather than drop the row
        rows.append(("headless replay", f"not measured: no directory {str(transcripts)!r} (give --transcripts DIR)"))
    return rows


def _machine() -> str:
    load = os.getloadavg()[0] if hasattr(os, "getloadavg") else float("nan")
    return f"{platform.machine()}, {os.cpu_count()} cores, Python {platform.python_version()}, load {load:.2f}"


def _memory_row() -> tuple[str, str]:
    """The most memory this process has held, after everything above: a session and its worlds, idle."""
    peak_kb = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss  # kilobytes on Linux
    return ("peak memory of the bench process (sessions of every world, idle)", f"{peak_kb / 1024:.0f} MB")


def main(transcripts: str | None, as_json: bool = False) -> int:
    rows = run(Path(transcripts) if transcripts else None)
    rows.append(_memory_row())
    if as_json:
        print(json.dumps({"date": time.strftime("%Y-%m-%d"), "machine": _machine(),
                          "figures": [{"what": k, "measured": v} for k, v in rows]}, indent=2))
        return 0
    width = max(len(k) for k, _ in rows)
    print(f"doinstead bench, {time.strftime('%Y-%m-%d')}, {_machine()}")
    for k, v in rows:
        print(f"  {k:<{width}}  {v}")
    return 0
