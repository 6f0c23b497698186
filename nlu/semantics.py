"""Typed meaning of an utterance: referring expressions, instructions and what was said around them."""
from __future__ import annotations

from dataclasses import dataclass, field


@dataclass(frozen=True)
class Ref:
    """A referring expression: "the Beta desk", "the red one", "it"."""

    words: str  # as said, for replies ("the Beta desk")
    head: str | None = None  # the kind noun: "desk"; None for "it" / "one"
    mods: tuple[str, ...] = ()  # names and descriptors: ("beta",), ("red",)
    pronoun: str | None = None


@dataclass(frozen=True)
class Arg:
    """One argument slot of an instruction, labelled with its semantic type."""

    sem_type: str  # "location", "object", ...
    ref: Ref
    symbol: str | None = None  # the world symbol once resolved


@dataclass(frozen=True)
class Instruction:
    """An action with typed arguments: goTo(location)."""

    action: str
    args: tuple[Arg, ...] = ()

    def __str__(self) -> str:
        shown = ",".join(a.symbol or a.sem_type for a in self.args)
        return f"{self.action}({shown})"

    def resolved(self) -> bool:
        return all(a.symbol is not None for a in self.args)


@dataclass(frozen=True)
class Utterance:
    """What the parser made of one utterance before it meets the world."""

    text: str
    words: tuple[str, ...]  # after repair: what the parser saw
    edit_terms: tuple[str, ...] = ()
    instruction: Instruction | None = None
    stop: bool = False

    @property
    def flagged_correction(self) -> bool:
        return bool(self.edit_terms)


@dataclass(frozen=True)
class Problem:
    """Input the robot cannot use, with the reply that names the problem."""

    reply: str
    detail: str = ""


@dataclass
class Reading:
    """One utterance end to end through nlu: said, parsed, resolved; kept for inspection."""

    said: str
    utterance: Utterance | None = None
    resolved: Instruction | None = None
    problem: Problem | None = None
    notes: list[str] = field(default_factory=list)
