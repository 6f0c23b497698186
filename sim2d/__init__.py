"""2D top-down robot simulator: worlds from TOML, pymunk physics, primitives, text rendering."""

from .world import DT, World
from .world_file import WorldError, WorldSpec, list_worlds, load_world_spec

__all__ = ["World", "WorldSpec", "WorldError", "load_world_spec", "list_worlds", "DT"]
