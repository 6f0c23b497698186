#!/usr/bin/env python3
"""The product code's import graph: circles between modules and imports against the layers, exiting 1 if any."""

from __future__ import annotations

import argparse
import ast
import sys
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
PACKAGES = ("repl", "sim2d", "nlu", "planner")
# Which layer may not import which: the REPL sits on top of everything, understanding (nlu) knows neither
# the planner nor the REPL, and the simulator knows no other layer (every layer may read sim2d/catalog.py,
# the one table of each concept, which imports nothing).
FORBIDDEN: dict[str, frozenset[str]] = {
    "nlu": frozenset({"repl", "planner"}),
    "planner": frozenset({"repl"}),
    "sim2d": frozenset({"repl", "nlu", "planner"}),
}
# Of the simulator, understanding and planning read only its catalog (the vocabulary every layer shares),
# so they stay usable, and testable, without pymunk and a world.
ONLY: dict[str, dict[str, frozenset[str]]] = {
    "nlu": {"sim2d": frozenset({"sim2d.catalog"})},
    "planner": {"sim2d": frozenset({"sim2d.catalog", "sim2d.files"})},  # files: the one bounded reader
}


@dataclass(frozen=True)
class Edge:
    source: str  # dotted module name, a package named by its own name (sim2d for sim2d/__init__.py)
    target: str
    line: int


def module_names(root: Path = ROOT) -> dict[str, Path]:
    names: dict[str, Path] = {}
    for package in PACKAGES:
        for file in (root / package).rglob("*.py"):
            parts = file.relative_to(root).with_suffix("").parts
            if parts[-1] == "__init__":
                parts = parts[:-1]
            names[".".join(parts)] = file
    return names


def _absolute(module: str | None, level: int, source: str, is_package: bool) -> str:
    """The dotted name a relative import (`from .x import y`) means inside `source`."""
    if level == 0:
        return module or ""
    base = source.split(".") if is_package else source.split(".")[:-1]
    base = base[: len(base) - (level - 1)] if level > 1 else base
    return ".".join(base + ([module] if module else []))


def _project_module(dotted: str, known: dict[str, Path]) -> str | None:
    """The longest project module that `dotted` names or lies in (a name imported from a module)."""
    parts = dotted.split(".")
    for end in range(len(parts), 0, -1):
        candidate = ".".join(parts[:end])
        if candidate in known:
            return candidate
    return None


def imports_of(source: str, file: Path, known: dict[str, Path]) -> list[Edge]:
    """Every import in the file, wherever it is: top level, under `if TYPE_CHECKING:`, inside functions."""
    is_package = file.name == "__init__.py"
    edges: list[Edge] = []
    for node in ast.walk(ast.parse(file.read_text(encoding="utf-8"), filename=str(file))):
        targets: list[str] = []
        if isinstance(node, ast.Import):
            targets = [alias.name for alias in node.names]
        elif isinstance(node, ast.ImportFrom):
            base = _absolute(node.module, node.level, source, is_package)
            # `from pkg import sub` imports the module pkg.sub when there is one, else a name from pkg.
            targets = [f"{base}.{alias.name}" if base else alias.name for alias in node.names]
        for target in targets:
            module = _project_module(target, known)
            if module is not None and module != source:
                edges.append(Edge(source, module, node.lineno))
    return edges


def import_graph(root: Path = ROOT) -> list[Edge]:
    known = module_names(root)
    return [edge for name, file in sorted(known.items()) for edge in imports_of(name, file, known)]


def circles(edges: list[Edge]) -> list[list[str]]:
    """The strongly connected groups of more than one module (Tarjan), each a circle of imports."""
    graph: dict[str, set[str]] = {}
    for edge in edges:
        graph.setdefault(edge.source, set()).add(edge.target)
        graph.setdefault(edge.target, set())
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    groups: list[list[str]] = []

    def connect(node: str) -> None:
        index[node] = low[node] = len(index)
        stack.append(node)
        on_stack.add(node)
        for nxt in sorted(graph[node]):
            if nxt not in index:
                connect(nxt)
                low[node] = min(low[node], low[nxt])
            elif nxt in on_stack:
                low[node] = min(low[node], index[nxt])
        if low[node] == index[node]:
            group = []
            while True:
                member = stack.pop()
                on_stack.discard(member)
                group.append(member)
                if member == node:
                    break
            if len(group) > 1:
                groups.append(sorted(group))

    sys.setrecursionlimit(max(sys.getrecursionlimit(), 10 * len(graph) + 100))
    for node in sorted(graph):
        if node not in index:
            connect(node)
    return sorted(groups)


def layer_breaches(edges: list[Edge]) -> list[Edge]:
    def breaks(edge: Edge) -> bool:
        source, target = edge.source.split(".")[0], edge.target.split(".")[0]
        allowed = ONLY.get(source, {}).get(target)
        return target in FORBIDDEN.get(source, frozenset()) or (allowed is not None and edge.target not in allowed)

    return [edge for edge in edges if breaks(edge)]


def report(edges: list[Edge]) -> tuple[str, bool]:
    groups = circles(edges)
    breaches = layer_breaches(edges)
    lines = [f"modules that import project modules: {len({e.source for e in edges})}"]
    lines.append(f"import circles: {len(groups)}")
    inside = {(e.source, e.target): e.line for e in edges}
    for group in groups:
        members = set(group)
        links = sorted(f"{s}:{line} -> {t}" for (s, t), line in inside.items() if s in members and t in members)
        lines.append("  " + ", ".join(group))
        lines += [f"    {link}" for link in links]
    lines.append(f"imports against the layers: {len(breaches)}")
    lines += [f"  {e.source}:{e.line} -> {e.target}" for e in breaches]
    return "\n".join(lines), bool(groups or breaches)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--root", type=Path, default=ROOT, help="the repository (default: this one)")
    args = parser.parse_args(argv)
    text, broken = report(import_graph(args.root))
    print(text)
    return 1 if broken else 0


if __name__ == "__main__":
    sys.exit(main())
