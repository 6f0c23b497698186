"""The headless session: one world, one parser, one goal manager; the REPL, replay and tests all drive it.

It only wires: each utterance is understood (nlu), decided on (planner/conversation.py's policy), and the
commands decided on are carried out here; what the robot says is logged for whoever shows it."""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import assert_never

from nlu import Context, Discourse, Entity, Lexicon, Reading, understand
from planner import GoalManager
from planner.conversation import Means, decide, remark
from planner.dialogue import (
    Ask, Cancel, CancelAll, Command, Confirm, Conversation, Emit, Ended, Learn, LearnMeal, Note, Part, Pause, Record,
    Related, Replace, Rehear, Reply, Resume, GoOn, Scene, Shown, Stopped, Submit, Teaching, Undo, Unhalt, after,
    shown_after, with_lesson,
)
from planner.domain import Domain
from planner.open_question import open_question
from planner.lesson_things import named_things
from planner.library import schemas_for
from planner.scripts import Script
from planner.solvers import solver_named
from planner.store import Store
from planner.strips import Fact
from repl.knowledge import Knowledge
from repl.world_language import FACT_VOCABULARY, belt_of, locations, objects_by_type
from planner.served_meals import with_meals_served
from repl.world_state import facts_of, perturb_start, pose_of, scene_of, whereabouts
from sim2d import DT, World
from sim2d.faults import FaultError


@dataclass(frozen=True)
class Event:
    """Something the session reports: a reply, a plan adopted, an action started or finished."""

    kind: str
    text: str
    time: float


class Session:
    """Everything one conversation with the robot needs, stepped by whoever drives it."""

    dt = DT

    def __init__(self, world: str = "office", seed: int = 0, store: Store | None = None, planner: str = "pyperplan") -> None:
        self.world = World.from_name(world)
        self.world_name = self.world.spec.name
        self.seed = seed
        if seed:
            perturb_start(self.world, seed)
        self.log: list[Event] = []
        # What teaching changes; with no store path, taught things last as long as the session.
        self.known = Knowledge(self.world.spec, store or Store(None), self._emit)
        domain = Domain.of(schemas_for(self.world.primitives()), objects_by_type(self.world.spec),
                           belt_of(self.world.spec))
        self.goals = GoalManager(domain, self.world, self.facts, self._emit, pose=self.pose, name=self.name_of,
                                 locate=self.locate, solver=solver_named(planner, domain))
        self.readings: list[Reading] = []
        # nlu's memory of the conversation (what was mentioned, which guesses were told) and the policy's record
        # of it (the parts of the last task, the question waiting, whether halted, the lesson): the Context is
        # derived from them.
        self.discourse = Discourse()
        self.told: set[tuple[str, str]] = set()
        self.talk = Conversation()
        # What the REPL shows besides the robot's replies: the trace lines (goal, plan, started, done, ...).
        # --quiet, `trace = false` in the config and `:trace off` hide them; the log keeps them all the same.
        self.show_trace = True

    @property
    def lexicon(self) -> Lexicon:
        return self.known.lexicon

    @property
    def scripts(self) -> dict[str, Script]:
        return self.known.scripts

    @property
    def entities(self) -> list[Entity]:
        return self.known.entities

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

    def run_until_idle(self, limit: float) -> bool:
        """Step until the robot is idle, for at most `limit` simulated seconds; whether it is."""
        end = self.time + limit
        while not self.idle() and self.time < end:
            self.step()
        return self.idle()

    def _mention_named(self, lesson: object) -> None:
        """A lesson begun: the things its name says are the ones talked of ("Grab it." as its first step)."""
        if lesson is not None and self.talk.lesson is None:
            for entity in named_things(lesson, self.lexicon):  # type: ignore[arg-type]
                self.discourse.mention(entity)

    def say(self, text: str) -> list[str]:
        """The person says something; returns the robot's replies to it."""
        start = len(self.log)
        if text.strip():
            self._hear(text.strip())
        return [e.text for e in self.log[start:] if e.kind == "reply"]

    def reply(self, text: str) -> None:
        """The robot says `text` of its own accord: speech asking "Did you say ...?" before acting."""
        self._reply(text)

    def inject(self, text: str) -> str:
        """Inject a fault (`:fault`, a transcript's `!` line); returns what was done, or why it could not be.
        The robot is not told: it must notice by itself."""
        try:
            done = self.world.inject(text)
        except FaultError as err:
            return f"No fault injected: {err}."
        self._emit("fault", done)
        return f"Fault: {done}."

    # -- reading the state (repl/world_state.py reads the world) -------------------------------------
    def idle(self) -> bool:
        return self.goals.idle() and self.world.status != "running"

    def waiting_on(self) -> str | None:
        """The question the robot asked and waits on while its task stands halted; None when it is not waiting.
        A robot waiting for an answer is idle for whoever waits on it (piped input's exit code)."""
        if self.world.status == "running":
            return None
        return open_question(self.talk, self.goals.paused)

    def running(self) -> str | None:
        current = self.world.current
        return None if current is None else f"{current[0]}({','.join(current[1])})"

    def facts(self) -> frozenset[Fact]:  # the meals taught are served as the world file's are
        return with_meals_served(facts_of(self.world), {f"meal_{n}": f for n, f in self.known.store.meals.items()})

    def pose(self) -> tuple[float, float, float]:
        return pose_of(self.world)

    def name_of(self, symbol: str) -> str:
        """How the robot names a thing: "the red block"."""
        return self.known.labels.get(symbol) or "the " + symbol.replace("_", " ")

    def locate(self, symbol: str) -> str | None:
        return whereabouts(self.world, symbol, self.name_of)

    def holds(self, fact: tuple[str, ...]) -> bool:
        return tuple(fact) in self.facts()

    def fact_vocabulary(self) -> dict[str, int]:
        return dict(FACT_VOCABULARY)

    @property
    def context(self) -> Context:
        """What the next utterance is understood against, derived from the conversation."""
        return self.talk.context(tuple(self.goals.pending()), self.facts(), self.discourse, self.told,
                                 lambda symbol: locations(self.facts()).get(symbol))

    def scene(self) -> Scene:
        """What the conversation policy reads of the world and the tasks, taken once per utterance."""
        return scene_of(self.world, self.known, tuple(self.goals.pending()), self.goals.paused)

    # -- understand, decide, apply ---------------------------------------------------------------
    def _emit(self, kind: str, text: str) -> None:
        self.log.append(Event(kind, text, self.world.time))
        seen = self.world.pictures[-1].seen if self.world.pictures else None
        said = remark(kind, text, seen, self.known.labels)
        if said is not None:
            self._reply(said)

    def _reply(self, text: str) -> None:
        self._emit("reply", text)

    def _hear(self, text: str) -> None:
        """Understand, decide, apply: the policy (planner/conversation.py) makes every decision."""
        self._emit("heard", text)
        self._understand(text)

    def _understand(self, text: str) -> None:
        reading = understand(text, self.lexicon, self.context)
        self.readings.append(reading)
        self._apply(decide(reading, self.scene(), self.talk, Means(self.goals, self.lexicon)), reading)
        if reading.corrects is not None and reading.resolved is not None and reading.problem is None:
            self.discourse.replaced.append((reading.corrects, reading.resolved))  # what "revert that" takes back

    def _apply(self, commands: tuple[Command, ...], reading: Reading) -> None:
        """Carry out the policy's commands in order."""
        submitted: list[Part] = []
        for command in commands:
            match command:
                case Reply(text=text):
                    self._reply(text)
                case Emit(kind=kind, text=text):
                    self._emit(kind, text)
                case Note(text=text):
                    reading.notes.append(text)
                case Submit(planned=planned, description=description, said=said):
                    submitted.append(Part(said, self.goals.submit(planned, description, said=said)))
                case Replace(old=old, planned=planned, description=description, said=said):
                    submitted.append(Part(said, self.goals.replace(old, planned, description, said=said)))
                case Cancel(task=task):
                    self.goals.cancel(task)
                case CancelAll():
                    self.goals.cancel_all()
                case Stopped(parts=parts, time=time):
                    self.talk = replace(self.talk, stopped=parts, stopped_at=time)
                case Related(relation=relation, pose=pose, chosen=chosen):
                    self.talk = replace(self.talk, related=Related(relation, pose, chosen))
                case Pause(anyway=anyway):
                    self.talk = replace(self.talk, halted=self.goals.pause() or anyway or self.talk.halted)
                case Resume(done=done, otherwise=otherwise):
                    self._reply(done if self.goals.resume() else otherwise)
                case Unhalt():
                    self.talk = replace(self.talk, halted=False)
                case GoOn():
                    self.goals.resume()
                case Ask(question=question):
                    self.talk = replace(self.talk, question=question)
                case Teaching(lesson=lesson, taught=taught):
                    self._mention_named(lesson)
                    self.talk = replace(with_lesson(self.talk, lesson), taught=taught or self.talk.taught)
                    self.known.teaching(lesson)
                case Rehear(text=text):
                    self._understand(text)
                case Ended(phrase=phrase):
                    self.talk = replace(self.talk, ended=phrase)
                case Confirm(confirming=confirming):
                    self.talk = replace(self.talk, confirming=confirming)
                case Shown(keep=keep):
                    self.talk = shown_after(self.talk, keep, submitted)
                case Undo(planned=planned, description=description):
                    self.goals.submit(planned, description)
                case Record(keep=keep):
                    self.talk = after(self.talk, keep, submitted)
                case Learn(script=script, forget=forget, reply=reply):
                    self._reply(self.known.keep(script, forget, reply))
                case LearnMeal(number=number, foods=foods):
                    self._reply(self.known.keep_meal(number, foods))
                case _:
                    assert_never(command)

