"""Typed meaning of an utterance: referring expressions, instructions and what was said around them."""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Literal, assert_never

from nlu.topics import Topic
from sim2d.catalog import GRID_MOVE, RELATIVE_MOTIONS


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
        return self.action in (GRID_MOVE, *RELATIVE_MOTIONS)

    def resolved(self) -> bool:
        return all(a.symbol is not None for a in self.args)

    def with_arg(self, index: int, arg: Arg) -> Instruction:
        args = list(self.args)
        args[index] = arg
        return replace(self, args=tuple(args))


@dataclass(frozen=True, kw_only=True)
class Said:
    """What every utterance keeps of how it was said, whatever it means."""

    text: str = ""
    words: tuple[str, ...] = ()  # after repair: what the parser saw
    edit_terms: tuple[str, ...] = ()
    repaired: str = ""  # a repair made inside the utterance, shown by :why

    @property
    def flagged_correction(self) -> bool:
        """Marked as a fresh start: an editing term, or an inline substitution ("X instead of Y")."""
        return bool(self.edit_terms)


@dataclass(frozen=True)
class Instruct(Said):
    """One instruction: "Go to the Beta desk."; `rejected`: "not the Alpha desk" said after it."""

    instruction: Instruction
    rejected: Arg | None = None

    @property
    def flagged_correction(self) -> bool:
        return bool(self.edit_terms) or bool(self.instruction.swaps) or self.rejected is not None


@dataclass(frozen=True)
class Sequence(Said):
    """Parts one after another: "go to the Alpha desk and pick up the red block"; a part said without its
    verb ("... and then the city") is an Arg."""

    steps: tuple[Instruction | Arg, ...]
    rejected: Arg | None = None

    @property
    def flagged_correction(self) -> bool:
        return bool(self.edit_terms) or self.rejected is not None


@dataclass(frozen=True)
class Fragment(Said):
    """Only the changed part: an ellipsis or a placeholder argument ("from the blue table", "use the Beta
    desk"); `rejected`: the contrast ("the Alpha desk, not the Beta desk")."""

    part: Arg
    rejected: Arg | None = None

    @property
    def flagged_correction(self) -> bool:
        return bool(self.edit_terms) or self.rejected is not None


@dataclass(frozen=True)
class SwapFoods(Said):
    """A meal changed without its verb: "chicken instead of peaches", "meal two with fries instead of grapes"
    (`meal`: the meal named, if one is)."""

    meal: Arg | None
    swaps: tuple[tuple[str, str], ...]  # (new, old) kinds of food

    @property
    def flagged_correction(self) -> bool:
        return True


@dataclass(frozen=True)
class Negate(Said):
    """"Don't hit it": what not to do (None: a frame that is no action, "don't stop")."""

    instruction: Instruction | None


@dataclass(frozen=True)
class Stop(Said):
    """"Stop.": everything is dropped."""


@dataclass(frozen=True)
class Cancel(Said):
    """"Never mind." / "Scratch that.": the last task asked for is dropped."""


@dataclass(frozen=True)
class Halt(Said):
    """Only editing terms ("No!", "Wait."): halt, and the next utterance says what to do instead."""


@dataclass(frozen=True)
class Resume(Said):
    """"Go on." after a halt."""


@dataclass(frozen=True)
class Social(Said):
    """Thanks, praise or "wait for me": what they call for is a fixed reply."""

    reply: str


@dataclass(frozen=True)
class Question(Said):
    """"Where are you?", "What are you holding?", "How many blocks are on the Alpha desk?": what it asks about."""

    topic: Topic


@dataclass(frozen=True)
class DefineMeal(Said):
    """"Meal number four is soda, grapes and milk."."""

    number: str  # the number's word: "four"
    foods: tuple[str, ...]  # kinds of food


@dataclass(frozen=True)
class Teach(Said):
    """"I will teach you how to ..." (one-shot teaching, §3.4); while_doing: "I will show you how to ..."."""

    instruction: Instruction | None  # None: named when it ends ("watch: ..." ... "that's how you tidy")
    while_doing: bool = False
    steps: tuple[str, ...] = ()  # steps said in the same utterance ("to tidy the desk, first ..., then ...")
    ends: bool = False  # the utterance ends the lesson ("tidy means ..., and that's it")
    whole: bool = False  # said in one line ("tidy means ..."): learnt at once, and more steps may follow it
    skipped: tuple[str, ...] = ()  # who the lesson is for or like, left out of its name ("for Sam")


@dataclass(frozen=True)
class TeachEnd(Said):
    """"That is how you ...": the lesson ends; None: ended without its name ("that's it", "done")."""

    instruction: Instruction | None
    steps: tuple[str, ...] = ()  # the last steps, said before the ending in the same line ("put it down, done")


@dataclass(frozen=True)
class Again(Said):
    """"Do it again.": what was last done, or taught, once more; `swaps`: "..., but with the blue block" (new, old;
    old "" when not said), things of the world (nlu/use_changes.py)."""

    swaps: tuple[tuple[str, str], ...] = ()


@dataclass(frozen=True)
class Forget(Said):
    """"Forget how to ..."."""

    instruction: Instruction


@dataclass(frozen=True)
class AskLessons(Said):
    """"What have I taught you?" / "What do you know how to do?": the lessons, each with its steps."""


@dataclass(frozen=True)
class EditScript(Said):
    """"When you retrieve the block, replace approach the Alpha desk with approach the Beta desk" (§2.3)."""

    script: Instruction
    old: Instruction
    new: Instruction


LessonEditKind = Literal["scratch", "skip", "again", "before", "reorder"]


@dataclass(frozen=True)
class EditLesson(Said):
    """Said while a lesson goes on: "scratch that last step" / "undo that" (scratch), "skip that" (skip),
    "do that twice" (again, `times` in all), "no, before that, approach the Beta desk" (before: `rest`, the
    correction of the step before the last), "the river first, then the park" (reorder: `rest`, the things in
    their new order, one a line). After scratch or skip, `rest` is what followed in the line: a step or an aside."""

    kind: LessonEditKind
    times: int = 2
    rest: str = ""


@dataclass(frozen=True)
class Cannot(Said):
    """A frame that parses but asks what cannot be done ("teach me how to stop"): the reply says why."""

    reply: str


# What the parser makes of an utterance: one of these, each handled by one `match` ending in `assert_never`.
Utterance = (Instruct | Sequence | Fragment | SwapFoods | Negate | Stop | Cancel | Halt | Resume | Social | Question
             | DefineMeal | Teach | TeachEnd | Forget | EditScript | EditLesson | Cannot | Again | AskLessons)
# The utterances that ask for something to be done (or corrected) in the world.
TaskUtterance = Instruct | Sequence | Fragment | SwapFoods


def label(u: Utterance) -> str:
    """How `:why` and the speech re-ranker name an utterance's kind."""
    match u:
        case Instruct():
            return "instruction"
        case Sequence():
            return "sequence"
        case Fragment() | SwapFoods():
            return "fragment"
        case Negate():
            return "negation"
        case Stop():
            return "stop"
        case Cancel():
            return "cancel"
        case Halt():
            return "edits"
        case Resume():
            return "resume"
        case Social():
            return "social"
        case Question():
            return "question"
        case DefineMeal():
            return "define_meal"
        case Teach(while_doing=while_doing):
            return "teach_while_doing" if while_doing else "teach"
        case TeachEnd():
            return "teach_end"
        case Forget():
            return "forget"
        case EditScript():
            return "edit_script"
        case EditLesson():
            return "edit_lesson"
        case Cannot():
            return "cannot"
        case Again():
            return "again"
        case AskLessons():
            return "lessons"
        case _:
            assert_never(u)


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
    # An instruction understood whole but refused for what it asks ("turn the bolt with the hammer": the hammer is
    # not for turning): a correction said next ("no, with the wrench") mends it.
    refused: Instruction | None = None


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
    after: str | None = None  # "don't pick it up, just go to the desk": what to do instead, said again after it
    skipped: list[str] = field(default_factory=list)  # words that carried no meaning of the instruction
    asides: list[str] = field(default_factory=list)  # of those, clauses that added no step ("because it's late")
    unknown: list[str] = field(default_factory=list)  # of those, words the robot does not know
    guessed: list[tuple[str, str]] = field(default_factory=list)  # misspellings taken as words: (typed, taken)
    halt: bool = False  # a correction not understood: halt and ask rather than go on with what was rejected
    talk: bool = False  # names nothing of the task: small talk, answered shortly while the task goes on
    question: bool = False  # asked as a question ("are you going to ...?"): never a correction
    proposal: Instruction | None = None  # the second reader's offer for a line the grammar could not read
    proposed: str | None = None  # the line it read that offer from: what a yes says again
