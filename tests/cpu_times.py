"""A pytest plugin that records the CPU time each test costs (its own process's and that of the children it
waited for: the REPL subprocesses), which a loaded machine does not blur the way wall-clock `--durations` is.

    python -m pytest -p cpu_times               prints the 40 costliest tests and the total at the end
    DOINSTEAD_CPU_TOP=100 python -m pytest -p cpu_times

Each xdist worker appends its lines to a file in a temporary directory that the controller reads at the end.
"""
from __future__ import annotations

import os
import resource
import tempfile
from collections.abc import Generator
from pathlib import Path

import pytest

_DIR_KEY = "DOINSTEAD_CPU_TIMES_DIR"


def _cpu() -> float:
    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime + children.ru_utime + children.ru_stime


def pytest_configure(config: pytest.Config) -> None:
    if not os.environ.get("PYTEST_XDIST_WORKER") and _DIR_KEY not in os.environ:
        os.environ[_DIR_KEY] = tempfile.mkdtemp(prefix="doinstead-cpu-")  # inherited by the workers


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_protocol(item: pytest.Item, nextitem: pytest.Item | None) -> Generator[None, None, None]:
    start = _cpu()
    yield
    spent = _cpu() - start
    name = os.environ.get("PYTEST_XDIST_WORKER", "main")
    with (Path(os.environ[_DIR_KEY]) / f"{name}.tsv").open("a") as f:
        f.write(f"{spent:.3f}\t{item.nodeid}\n")


def pytest_terminal_summary(terminalreporter, exitstatus: int, config: pytest.Config) -> None:  # type: ignore[no-untyped-def]
    if os.environ.get("PYTEST_XDIST_WORKER"):
        return
    rows = []
    for f in Path(os.environ[_DIR_KEY]).glob("*.tsv"):
        for line in f.read_text().splitlines():
            spent, nodeid = line.split("\t", 1)
            rows.append((float(spent), nodeid))
    rows.sort(reverse=True)
    files: dict[str, float] = {}
    for spent, nodeid in rows:
        files[nodeid.split("::")[0]] = files.get(nodeid.split("::")[0], 0.0) + spent
    top = int(os.environ.get("DOINSTEAD_CPU_TOP", "40"))
    write = terminalreporter.write_line
    write(f"CPU seconds per test (own and waited-for children), {top} costliest of {len(rows)}:")
    for spent, nodeid in rows[:top]:
        write(f"{spent:8.2f}  {nodeid}")
    write("CPU seconds per file:")
    for path, spent in sorted(files.items(), key=lambda kv: -kv[1])[:top]:
        write(f"{spent:8.2f}  {path}")
    write(f"total CPU in tests: {sum(s for s, _ in rows):.1f} s")
