"""Typed meaning of an utterance: referring expressions, instructions and what was said around them."""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any, Literal

# What an utterance is, as the parser tells it; the session handles each kind in one `match`.
UtteranceKind = Literal[
    "instruction", "sequence", "fragment", "negation", "stop", "cancel", "resume", "social", "question", "edits",
    "define_meal", "teach", "teach_while_doing", "teach_end", "forget", "edit_script", "cannot",
]


@dataclass(frozen=True)
class Ref:
    """A referring expression: "the Beta desk", "the red one", "it"."""

    words: str  # as said ("the beta desk")
    head: str | None = None  # the kind noun: "desk"; None for "it", "one" and bare names
    mods: tuple[str, ...] = ()  # names and descriptors: ("beta",), ("red",)
    pronoun: str | None = None  # "it" or "one"
    definite: bool = True  # "a box" is indefinite: any box that fits will do
    other: bool = False  # "the other one": not the thing meant before


@dataclass(frozen=True)
class Arg:
    """One argument slot of an instruction, labelled with its semantic type and the preposition that marked it."""

    sem_type: str  # "location", "object", "tool", "workpiece", "direction", "distance", "meal"
    ref: Ref
    role: str | None = None  # "from", "to", "with"; None for the direct object
    symbol: str | None = None  # the world symbol (or value) once resolved


@dataclass(frozen=True)
class Instruction:
    """An action with typed arguments, e.g. retrieveFrom(object, location)."""

    action: str
    args: tuple[Arg, ...] = ()
    verb: str = ""
    swaps: tuple[tuple[str, str], ...] = ()  # meal items: (new, old) from "with fries instead of grapes"

    def __str__(self) -> str:
        shown = ",".join(a.symbol or a.sem_type for a in self.args)
        swaps = "".join(f" [{new} instead of {old}]" for new, old in self.swaps)
        return f"{self.action}({shown}){swaps}"

    @property
    def relative(self) -> bool:
        """A relative move depends on where it starts, so undoing it matters (paper §5)."""
        return self.action in ("move", "turn", "drive", "driveHeading")

    def resolved(self) -> bool:
        return all(a.symbol is not None for a in self.args)

    def with_arg(self, index: int, arg: Arg) -> Instruction:
        args = list(self.args)
        args[index] = arg
        return replace(self, args=tuple(args))


@dataclass(frozen=True)
class Utterance:
    """What the parser made of one utterance before it meets the world."""

    text: str
    words: tuple[str, ...]  # after repair: what the parser saw
    kind: UtteranceKind
    edit_terms: tuple[str, ...] = ()
    instruction: Instruction | None = None
    fragment: Arg | None = None  # ellipsis or placeholder argument: "from the blue table", "use the Beta desk"
    reply: Any = ""  # social phrases and questions: what they call for; define_meal: (number, foods)
    repaired: str = ""  # a repair made inside the utterance, shown by :why
    # a sequence: "go to the Alpha desk and pick up the red block"; a part said without its verb is an Arg
    steps: tuple[Instruction | Arg, ...] = ()
    rejected: Arg | None = None  # contrast: "not the Beta desk" in "the Alpha desk, not the Beta desk"
    swaps: tuple[tuple[str, str], ...] = ()  # a verbless meal change: "chicken instead of peaches"

    @property
    def flagged_correction(self) -> bool:
        """Marked as a fresh start: an editing term, or an inline substitution ("X instead of Y")."""
        return bool(self.edit_terms) or bool(self.instruction and self.instruction.swaps) or bool(self.swaps) \
            or self.rejected is not None


@dataclass(frozen=True)
class Problem:
    """Input the robot cannot use, with the reply that names the problem."""

    reply: str
    detail: str = ""
    # When a description fits several things: the question's candidates, so the answer can pick one,
    # and the instruction waiting for that answer (with the index of the slot it fills).
    candidates: tuple[str, ...] = ()
    pending: tuple[Instruction, int] | None = None
    corrects: Instruction | None = None


@dataclass
class Reading:
    """One utterance end to end through nlu: said, parsed, resolved; kept for inspection (':why')."""

    said: str
    utterance: Utterance | None = None
    resolved: Instruction | None = None
    problem: Problem | None = None
    corrects: Instruction | None = None  # the earlier instruction a correction was applied to
    notes: list[str] = field(default_factory=list)
    remarks: list[str] = field(default_factory=list)  # what the robot says of its reading once it acts on it
    part: int | None = None  # which part of the last task (a sequence's) the correction reaches
    steps: list[Instruction] = field(default_factory=list)  # a sequence, each part resolved
    negated: Instruction | None = None  # "don't hit it": what not to do
    skipped: list[str] = field(default_factory=list)  # words that carried no meaning of the instruction
    unknown: list[str] = field(default_factory=list)  # of those, words the robot does not know
    guessed: list[tuple[str, str]] = field(default_factory=list)  # misspellings taken as words: (typed, taken)
    halt: bool = False  # a correction not understood: halt and ask rather than go on with what was rejected
    talk: bool = False  # names nothing of the task: small talk, answered shortly while the task goes on
    question: bool = False  # asked as a question ("are you going to ...?"): never a correction
