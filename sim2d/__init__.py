"""2D top-down robot simulator: worlds from TOML, pymunk physics, primitives, text rendering."""
from __future__ import annotations

from importlib import import_module
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from .world import DT, World
    from .world_file import WorldError, WorldSpec, list_worlds, load_world_spec

__all__ = ["World", "WorldSpec", "WorldError", "load_world_spec", "list_worlds", "DT"]

# Loaded on first use (PEP 562), so that `sim2d.catalog`, the vocabulary every layer reads, comes without
# pymunk and the world: nlu imports the catalog and nothing else of sim2d.
_WHERE = {"World": ".world", "DT": ".world", "WorldSpec": ".world_file", "WorldError": ".world_file",
          "load_world_spec": ".world_file", "list_worlds": ".world_file"}


def __getattr__(name: str) -> Any:
    if name not in _WHERE:
        raise AttributeError(f"module 'sim2d' has no attribute {name!r}")
    return getattr(import_module(_WHERE[name], __name__), name)
