"""What an utterance is understood against: the world's state and the conversation so far."""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

from nlu.reference import Discourse
from nlu.semantics import Instruction, Problem


@dataclass
class Context:
    """What an utterance is understood against: the world's state and the conversation so far."""

    discourse: Discourse = field(default_factory=Discourse)
    last: Instruction | None = None  # the most recent instruction: what a correction would correct
    recent: tuple[Instruction, ...] = ()  # the parts of the most recent task, when it was a sequence
    where: Callable[[str], str | None] = lambda symbol: None  # the place an object is on now
    question: Problem | None = None  # a "Which block do you mean" just asked, waiting for its answer
    salient: tuple[str, ...] = ()  # things that win a tie: while teaching, what the taught phrase names
    halted: bool = False  # halted by a bare editing term ("Wait."): the next utterance is the correction
    under_way: int | None = None  # which of the parts is being carried out now (None: all done)
    held: tuple[str, ...] = ()  # what the robot holds: "drop the block" means that one
    told: set[tuple[str, str]] = field(default_factory=set)  # guesses at misspellings already announced
    teaching: bool = False  # a lesson goes on: "that's it" and "done" end it, "scratch that last step" edits it
    lesson_words: tuple[str, ...] = ()  # the words of the lesson's name: "that's the paper round" ends it
    # a lesson's steps are read in order: "Then the milk." and "East 3." are one step more, not a correction
    lesson_steps: bool = False
    lesson_action: str = ""  # the action a lesson teaches: a step that says it is an example (planner/lesson_things.py)
    last_motion: Instruction | None = None  # the last motion asked for, even with a picture since: "now the other way"

    @property
    def parts(self) -> tuple[Instruction, ...]:
        return self.recent or ((self.last,) if self.last is not None else ())

    def search_order(self) -> list[int]:
        """Which parts a correction may reach, in the order to try them: the part under way, then those done
        before it, latest first (paper §4.1.3), then those still waiting."""
        n = len(self.parts)
        now = self.under_way if self.under_way is not None and self.under_way < n else n - 1
        return list(range(now, -1, -1)) + list(range(now + 1, n))
