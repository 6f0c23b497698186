#!/usr/bin/env python3
"""Size figures of the product code (modules and functions), exiting 1 when a limit is broken."""

from __future__ import annotations

import argparse
import ast
import statistics
import sys
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
# The product code; tests/ and .venv/ are outside these folders, so never counted.
PACKAGES = ("repl", "sim2d", "nlu", "planner")
MAX_MODULE = 400
MAX_MEDIAN = 150
MAX_FUNCTION = 60


@dataclass(frozen=True)
class Module:
    path: str
    lines: int


@dataclass(frozen=True)
class Function:
    path: str
    name: str  # qualified within its module: Class.method, outer.inner
    lines: int


@dataclass(frozen=True)
class Figures:
    modules: tuple[Module, ...]
    functions: tuple[Function, ...]

    @property
    def median(self) -> float:
        return statistics.median(m.lines for m in self.modules) if self.modules else 0

    @property
    def long_modules(self) -> tuple[Module, ...]:
        return tuple(m for m in self.modules if m.lines > MAX_MODULE)

    @property
    def long_functions(self) -> tuple[Function, ...]:
        return tuple(f for f in self.functions if f.lines > MAX_FUNCTION)

    @property
    def broken(self) -> bool:
        return bool(self.long_modules or self.long_functions or self.median > MAX_MEDIAN)


def product_files(root: Path = ROOT) -> list[Path]:
    return sorted(p for package in PACKAGES for p in (root / package).rglob("*.py"))


def _functions(tree: ast.AST, path: str) -> list[Function]:
    """Every def, nested ones and methods included, measured from `def` to its last line."""
    found: list[Function] = []

    def visit(node: ast.AST, prefix: str) -> None:
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef)):
                name = prefix + child.name
                found.append(Function(path, name, child.end_lineno - child.lineno + 1))
                visit(child, name + ".")
            elif isinstance(child, ast.ClassDef):
                visit(child, prefix + child.name + ".")
            else:
                visit(child, prefix)

    visit(tree, "")
    return found


def measure(root: Path = ROOT) -> Figures:
    modules: list[Module] = []
    functions: list[Function] = []
    for file in product_files(root):
        path = file.relative_to(root).as_posix()
        text = file.read_text(encoding="utf-8")
        modules.append(Module(path, len(text.splitlines())))
        functions.extend(_functions(ast.parse(text, filename=path), path))
    return Figures(tuple(modules), tuple(functions))


def report(figures: Figures) -> str:
    lines = [
        f"modules: {len(figures.modules)}",
        f"median module length: {figures.median:g} lines (limit {MAX_MEDIAN})",
        f"modules over {MAX_MODULE} lines: {len(figures.long_modules)}",
    ]
    lines += [f"  {m.path} {m.lines}" for m in sorted(figures.long_modules, key=lambda m: -m.lines)]
    lines.append(f"functions over {MAX_FUNCTION} lines: {len(figures.long_functions)}")
    lines += [
        f"  {f.path}:{f.name} {f.lines}" for f in sorted(figures.long_functions, key=lambda f: -f.lines)
    ]
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--root", type=Path, default=ROOT, help="the repository (default: this one)")
    args = parser.parse_args(argv)
    figures = measure(args.root)
    print(report(figures))
    return 1 if figures.broken else 0


if __name__ == "__main__":
    sys.exit(main())
