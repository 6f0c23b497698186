"""`doinstead bench`: speed figures for the parts a person waits on, printed, never asserted."""
from __future__ import annotations

import time
from pathlib import Path
from typing import Callable

from nlu import understand
from nlu.parser import forget_parses
from planner.strips import Goal, plan
from repl.replay import replay_file
from repl.session import Session
from sim2d import World, list_worlds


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


def run(transcripts: Path | None = None) -> list[tuple[str, str]]:
    rows: list[tuple[str, str]] = []
    steps = _drive_steps_per_second()
    rows.append(("physics steps per second while driving", f"{steps:,.0f} ({steps * Session.dt:,.0f}x real time)"))
    for name in list_worlds():
        rate, ratio = _step_cost(name)
        rows.append((f"World.step while driving, {name}", f"{rate:,.0f} steps/s, {ratio:.2f}x its space.step"))
    s = Session("office")
    lex = s.lexicon
    per = _rate(lambda: understand("Actually, go to the Alpha desk.", lex))
    rows.append(("utterances understood per second, shape seen before", f"{per:,.0f} ({1000 / per:.2f} ms each)"))
    per = _rate(lambda: (forget_parses(), understand("Actually, go to the Alpha desk.", lex)))
    rows.append(("utterances understood per second, a new shape (Earley)", f"{per:,.0f} ({1000 / per:.2f} ms each)"))
    goal = Goal(frozenset({("at", "robot", "alpha_desk")}))
    plans = _rate(lambda: plan(frozenset(), goal, s.goals.actions))
    rows.append(("office plans per second (pyperplan A*, LM-cut)", f"{plans:,.0f} ({1000 / plans:.2f} ms each)"))
    kitchen = Session("kitchen")
    meal = kitchen.tasking.goal_for(understand("Deliver meal number three.", kitchen.lexicon).resolved)  # type: ignore[arg-type]
    start = time.perf_counter()
    found = plan(kitchen.facts(), meal, kitchen.goals.actions)  # type: ignore[arg-type]
    rows.append((f"kitchen meal plan ({len(found or [])} steps, {len(kitchen.goals.actions)} ground actions)",
                 f"{(time.perf_counter() - start) * 1000:.1f} ms"))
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
    rows.append(("session start-up", f"{(time.perf_counter() - start) * 1000:.1f} ms"))
    if transcripts is not None and transcripts.is_dir():
        files = sorted(transcripts.rglob("*.transcript"))
        start = time.perf_counter()
        passed = sum(replay_file(str(f)).passed for f in files)
        wall = time.perf_counter() - start
        rows.append((f"headless replay of {len(files)} transcripts ({passed} pass)", f"{wall:.2f} s wall"))
    elif transcripts is not None:  # run outside the checkout: say so rather than drop the row
        rows.append(("headless replay", f"not measured: no directory {str(transcripts)!r} (give --transcripts DIR)"))
    return rows


def main(transcripts: str | None) -> int:
    rows = run(Path(transcripts) if transcripts else None)
    width = max(len(k) for k, _ in rows)
    print(f"doinstead bench, {time.strftime('%Y-%m-%d')}")
    for k, v in rows:
        print(f"  {k:<{width}}  {v}")
    return 0
