"""Helpers for tests that write world files: put text in a file, find the line a key stands on."""
from __future__ import annotations

from pathlib import Path


def write(tmp_path: Path, text: str, name: str = "world.toml") -> Path:
    path = tmp_path / name
    path.write_text(text)
    return path


def line_of(text: str, needle: str, nth: int = 0) -> int:
    """The 1-based number of the nth line that starts (after indentation) with needle."""
    hits = [i + 1 for i, line in enumerate(text.splitlines()) if line.strip().startswith(needle)]
    return hits[nth]
