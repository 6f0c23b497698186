"""The simulator's structure: its imports form a tree (type-only ones included), it imports no other layer,
and its modules and functions stay small enough to hold."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SIM2D = ROOT / "sim2d"
LAYERS = sorted(p.name for p in ROOT.iterdir() if (p / "__init__.py").is_file() and p.name != "sim2d")


def module_name(path: Path, root: Path = ROOT) -> str:
    parts = path.relative_to(root).with_suffix("").parts
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports(path: Path, root: Path = ROOT) -> set[str]:
    """Every module `path` imports, absolute, wherever the import stands (under `if TYPE_CHECKING:` too)."""
    name = module_name(path, root)
    package = name if path.name == "__init__.py" else name.rpartition(".")[0]
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            base = node.module or ""
            if node.level:
                anchor = package.split(".")[: len(package.split(".")) - (node.level - 1)]
                base = ".".join([*anchor, *([base] if base else [])])
            found.add(base)
            found |= {f"{base}.{a.name}" for a in node.names}  # `from . import world` names a module
    return found


def sim2d_graph() -> dict[str, set[str]]:
    """sim2d module -> the sim2d modules it imports."""
    paths = sorted(SIM2D.rglob("*.py"))
    modules = {module_name(p) for p in paths}
    return {module_name(p): {m for m in imports(p) if m in modules and m != module_name(p)} for p in paths}


def find_cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One import circle in `graph` (its modules in order, the first repeated at the end), or None."""
    state: dict[str, str] = {}  # "open" while on the path, "done" after
    path: list[str] = []

    def visit(node: str) -> list[str] | None:
        state[node] = "open"
        path.append(node)
        for nxt in sorted(graph.get(node, ())):
            if state.get(nxt) == "open":
                return path[path.index(nxt):] + [nxt]
            if nxt not in state:
                cycle = visit(nxt)
                if cycle:
                    return cycle
        path.pop()
        state[node] = "done"
        return None

    for node in sorted(graph):
        if node not in state:
            cycle = visit(node)
            if cycle:
                return cycle
    return None


def test_the_cycle_finder_finds_a_circle_and_passes_a_tree() -> None:
    assert find_cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert find_cycle({"a": {"b", "c"}, "b": {"c"}, "c": set()}) is None


def test_relative_and_type_only_imports_are_read(tmp_path: Path) -> None:
    graph = sim2d_graph()
    assert "sim2d.rooms" in graph["sim2d.primitives.base"]  # `from ..rooms import Rooms`
    assert "sim2d.world_file" in graph["sim2d.world"]
    # the loop there was: a primitive's type-only import of the World, which runs the primitives
    probe = tmp_path / "sim2d" / "primitives" / "probe.py"
    probe.parent.mkdir(parents=True)
    probe.write_text("from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from ..world import World\n")
    assert "sim2d.world" in imports(probe, tmp_path)
    graph["sim2d.primitives.base"].add("sim2d.world")
    assert find_cycle(graph) is not None


def test_sim2d_imports_form_a_tree() -> None:
    assert find_cycle(sim2d_graph()) is None


def test_nothing_below_the_world_imports_it() -> None:
    """Primitives, faults, the gripper and navigation work with the rooms they are given, not the World."""
    graph = sim2d_graph()
    above = {"sim2d", "sim2d.world", "sim2d.render", "sim2d.picture"}
    assert {m for m, deps in graph.items() if "sim2d.world" in deps} <= above


def test_sim2d_imports_no_other_layer() -> None:
    assert LAYERS  # nlu, planner, repl ...: there are layers to keep out
    for path in sorted(SIM2D.rglob("*.py")):
        bad = {m for m in imports(path) if m.split(".")[0] in LAYERS}
        assert not bad, f"{path.relative_to(ROOT)} imports {sorted(bad)}"


MAX_MODULE, MAX_FUNCTION = 400, 60


@pytest.mark.parametrize("path", sorted(SIM2D.rglob("*.py")), ids=lambda p: str(p.relative_to(SIM2D)))
def test_sim2d_modules_and_functions_are_small(path: Path) -> None:
    source = path.read_text(encoding="utf-8")
    assert len(source.splitlines()) <= MAX_MODULE
    for node in ast.walk(ast.parse(source)):
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            assert node.end_lineno is not None
            assert node.end_lineno - node.lineno + 1 <= MAX_FUNCTION, f"{node.name} is too long"
