"""Helpers for the sim2d tests: put world text in a file, find the line a key stands on, run a primitive."""
from __future__ import annotations

from pathlib import Path

from sim2d import World


def write(tmp_path: Path, text: str, name: str = "world.toml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def line_of(text: str, needle: str, nth: int = 0) -> int:
    """The 1-based number of the nth line that starts (after indentation) with needle."""
    hits = [i + 1 for i, line in enumerate(text.splitlines()) if line.strip().startswith(needle)]
    return hits[nth]


def run(world: World, action: str, *args: str, limit: float = 30.0) -> str:
    """Start `action(*args)` and step until it finishes (or `limit` simulated seconds); its status."""
    world.start(action, args)
    end = world.time + limit
    while world.status == "running" and world.time < end:
        world.step()
    return world.status


def ok(world: World, action: str, *args: str, limit: float = 30.0) -> None:
    status = run(world, action, *args, limit=limit)
    assert status == "succeeded", f"{action}{args}: {status} ({world.failure})"
