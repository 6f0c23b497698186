"""The headless session: one world, one parser, one goal manager; the REPL, replay and tests all drive it."""
from __future__ import annotations

from dataclasses import dataclass

from nlu import Instruction, Lexicon, Reading, understand
from planner import GoalManager, Task
from planner.actions import bind, ground_all
from planner.library import GOAL_PHRASES, GOALS, PRIMITIVES
from planner.strips import Fact, Goal
from repl.world_language import FACT_VOCABULARY, entities, objects_by_type
from sim2d import DT, World


@dataclass(frozen=True)
class Event:
    """Something the session reports: a reply, a plan adopted, an action started or finished."""

    kind: str
    text: str
    time: float


class Session:
    """Everything one conversation with the robot needs, stepped by whoever drives it."""

    dt = DT

    def __init__(self, world: str = "office", seed: int = 0) -> None:
        self.world = World.from_name(world)
        self.world_name = self.world.spec.name
        self.seed = seed  # the physics is deterministic; kept so transcripts can name one
        self.entities = entities(self.world.spec)
        self.lexicon = Lexicon(self.entities)
        self._labels = {e.symbol: e.label for e in self.entities}
        schemas = [PRIMITIVES[p] for p in self.world.primitives() if p in PRIMITIVES]
        actions = ground_all(schemas, objects_by_type(self.world.spec))
        self.log: list[Event] = []
        self.goals = GoalManager(actions, self.world, self.world.facts, self._emit)
        self.readings: list[Reading] = []
        # The most recent instruction and its task: what a correction corrects.
        self._last: tuple[Instruction, Task] | None = None

    # -- driving ---------------------------------------------------------------------------------
    @property
    def time(self) -> float:
        return self.world.time

    def step(self) -> None:
        self.world.step()
        self.goals.tick()

    def advance(self, seconds: float) -> None:
        for _ in range(round(seconds / self.dt)):
            self.step()

    def say(self, text: str) -> list[str]:
        """The person says something; returns the robot's replies to it."""
        start = len(self.log)
        if text.strip():
            self._hear(text.strip())
        return [e.text for e in self.log[start:] if e.kind == "reply"]

    # -- reading the state -----------------------------------------------------------------------
    def idle(self) -> bool:
        return self.goals.idle() and self.world.status != "running"

    def running(self) -> str | None:
        current = self.world.current
        return None if current is None else f"{current[0]}({','.join(current[1])})"

    def holds(self, fact: tuple[str, ...]) -> bool:
        return tuple(fact) in self.world.facts()

    def facts(self) -> frozenset[Fact]:
        return self.world.facts()

    def fact_vocabulary(self) -> dict[str, int]:
        return dict(FACT_VOCABULARY)

    # -- understanding and acting ----------------------------------------------------------------
    def _emit(self, kind: str, text: str) -> None:
        self.log.append(Event(kind, text, self.world.time))

    def _reply(self, text: str) -> None:
        self._emit("reply", text)

    def _hear(self, text: str) -> None:
        self._emit("heard", text)
        reading = understand(text, self.lexicon)
        self.readings.append(reading)
        if reading.problem is not None:
            self._reply(reading.problem.reply)
            return
        utt = reading.utterance
        assert utt is not None
        if utt.stop:
            self.goals.cancel_all()
            self._last = None
            self._reply("OK.")
            return
        if reading.resolved is None:
            # Only editing terms ("Sorry."): nothing to act on yet.
            self._reply("What should I do instead?" if self._last else "OK.")
            return
        self._instruct(reading, reading.resolved, correction=utt.flagged_correction)

    def _instruct(self, reading: Reading, ins: Instruction, correction: bool) -> None:
        goal = self.goal_for(ins)
        description = self.describe(ins)
        if not self.goals.feasible(goal):
            self._reply(f"I cannot {description}.")
            return
        corrected = self._last if correction and self._last and _shares_structure(self._last[0], ins) else None
        self._reply("OK.")
        if corrected is not None:
            reading.notes.append(f"corrects {corrected[0]}")
            task = self.goals.replace(corrected[1], goal, description)
        else:
            task = self.goals.submit(goal, description)
        self._last = (ins, task)

    def goal_for(self, ins: Instruction) -> Goal:
        params, templates = GOALS[ins.action]
        binding = {p: a.symbol or "" for p, a in zip(params, ins.args)}
        holds = frozenset(f for t in templates for f in bind(t, binding))
        return Goal(holds)

    def describe(self, ins: Instruction) -> str:
        labels = [self._labels.get(a.symbol or "", a.symbol or "?") for a in ins.args]
        return GOAL_PHRASES.get(ins.action, ins.action).format(*labels)


def _shares_structure(old: Instruction, new: Instruction) -> bool:
    """A flagged correction corrects an instruction only if they share an action or an argument type (§3.3)."""
    return old.action == new.action or bool({a.sem_type for a in old.args} & {a.sem_type for a in new.args})
