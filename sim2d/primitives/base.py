"""A primitive's lifecycle (py_trees: initialise / update / terminate) and how arguments are checked."""

from __future__ import annotations

import math
from typing import Literal

from ..rooms import Rooms

Status = Literal["running", "succeeded", "failed"]


class Primitive:
    """Base class; the constructor validates args and raises ValueError for bad ones."""

    name = ""
    arity = 0

    def __init__(self, world: Rooms, args: tuple[str, ...]) -> None:
        if len(args) != self.arity:
            raise ValueError(f"{self.name} takes {self.arity} argument(s), got {len(args)}: {args!r}")
        self.args = args
        self.failure: str | None = None  # set to a reason when update returns "failed"

    def initialise(self, world: Rooms) -> None:
        pass

    def update(self, world: Rooms) -> Status:
        raise NotImplementedError

    def terminate(self, world: Rooms, status: str) -> None:
        """Called once with "succeeded", "failed" or "halted" (stopped or pre-empted)."""


def the(name: str) -> str:
    """How a failure names a thing: red_block -> "the red block"."""
    return "the " + name.replace("_", " ")


def number(prim: str, what: str, text: str) -> float:
    """A primitive's numeric argument (they arrive as strings): finite, or ValueError."""
    try:
        value = float(text)
    except ValueError:
        raise ValueError(f"{prim}: {what} must be a number, not {text!r}") from None
    if not math.isfinite(value):
        raise ValueError(f"{prim}: {what} must be a finite number, not {text!r}")
    return value


def object_arg(world: Rooms, prim: str, name: str) -> None:
    if name not in world.objects.sizes:
        known = ", ".join(world.objects.sizes) or "none"
        raise ValueError(f"{prim}: unknown object {name!r} (known: {known})")


def gone(world: Rooms, name: str) -> str | None:
    return None if world.objects.present(name) else f"{the(name)} is not there any more"
