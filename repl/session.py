"""The headless session: one world, one parser, one goal manager; the REPL, replay and tests all drive it."""
from __future__ import annotations

import math
import random
from dataclasses import dataclass, replace
from types import MappingProxyType
from typing import Callable, assert_never

from nlu import Context, Discourse, Instruction, Lexicon, Reading, understand
from planner import GoalManager
from planner.conversation import Means, decide
from planner.dialogue import (
    Ask, Cancel, CancelAll, Command, Conversation, Emit, Learn, LearnMeal, Note, Part, Pause, Record, Replace,
    Reply, Resume, Scene, Spot, Submit, Unhalt, after,
)
from planner.domain import Domain
from planner.library import schemas_for
from planner.phrasing import describe, what_was_seen
from planner.strips import Check, Fact, Goal, GroundAction
from planner.scripts import Script, builtin_scripts
from planner.store import Store
from planner.tasking import Situation
from planner.teaching import Teacher
from repl.world_language import FACT_VOCABULARY, entities, locations, meal_entities, meal_entity, objects_by_type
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
            self._perturb_start(seed)
        self.store = store or Store(None)  # no path: taught things last as long as the session
        self.entities = entities(self.world.spec) + meal_entities(self.world.spec)
        self.scripts = {k: v for k, v in builtin_scripts().items() if k not in self.store.forgotten}
        self.scripts.update(self.store.scripts)
        for number, foods in self.store.meals.items():
            self._add_meal(number, foods)
        self._relex()
        self.teacher = Teacher(self.describe, frozenset(self.world.primitives()))
        domain = Domain.of(schemas_for(self.world.primitives()), objects_by_type(self.world.spec))
        self.log: list[Event] = []
        self.goals = GoalManager(domain, self.world, self.facts, self._emit, pose=self.pose, name=self.name_of,
                                 locate=self.locate, solver=_solver(planner, domain))
        self.readings: list[Reading] = []
        # nlu's memory of the conversation (what was mentioned, which guesses were told) and the policy's record
        # of it (the parts of the last task, the question waiting, whether halted): the Context is derived.
        self.discourse = Discourse()
        self.told: set[tuple[str, str]] = set()
        self.talk = Conversation()

    START_JITTER = (0.05, 2.0)  # metres and degrees: how far a seed may move the robot's start

    def _perturb_start(self, seed: int) -> None:
        """A seed other than 0 starts the robot a little off its pose in the world file (up to START_JITTER),
        drawn from the seed: the physics is deterministic, so this is what a seed varies. A transcript
        replayed under several seeds shows it does not hang on the exact start."""
        rnd = random.Random(seed)
        metres, degrees = self.START_JITTER
        body, control = self.world.robot_body, self.world.control_body
        offset = (rnd.uniform(-metres, metres), rnd.uniform(-metres, metres))
        turn = math.radians(rnd.uniform(-degrees, degrees))
        body.position = control.position = body.position + offset
        body.angle = control.angle = body.angle + turn

    def _relex(self) -> None:
        """The lexicon and labels follow the entities, which teaching can extend."""
        self.lexicon = Lexicon(self.entities, motion=getattr(self.world.spec, "compass", False))
        self._labels = {e.symbol: e.label for e in self.entities}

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

    def say(self, text: str) -> list[str]:
        """The person says something; returns the robot's replies to it."""
        start = len(self.log)
        if text.strip():
            self._hear(text.strip())
        return [e.text for e in self.log[start:] if e.kind == "reply"]

    def reply(self, text: str) -> None:
        """The robot says `text` of its own accord: speech asking "Did you say ...?" before acting."""
        self._reply(text)

    # -- reading the state -----------------------------------------------------------------------
    def idle(self) -> bool:
        return self.goals.idle() and self.world.status != "running"

    def running(self) -> str | None:
        current = self.world.current
        return None if current is None else f"{current[0]}({','.join(current[1])})"

    def situation(self) -> Situation:
        """What planning reads, taken once per utterance."""
        plate = next((p.name for p in self.world.spec.places if p.kind == "plate"), None)
        meals = {e.symbol: tuple(e.parts) for e in self.entities if e.parts}
        return Situation(self.facts(), self.pose(), frozenset(self.world.primitives()), self.world.spec.grid,
                         MappingProxyType(dict(self.scripts)), MappingProxyType(meals), plate)

    def facts(self) -> frozenset[Fact]:
        """The world's facts, plus the robot's grid cell on a map world."""
        facts = self.world.facts()
        cell = self.world.grid_position()
        if cell is not None:
            facts = facts | {("cell", "robot", str(cell[0]), str(cell[1]))}
        return facts

    def pose(self) -> tuple[float, float, float]:
        """x, y and the heading in radians, unwrapped (a full turn is 2 pi, not 0)."""
        body = self.world.robot_body
        return (body.position.x, body.position.y, body.angle)

    def inject(self, text: str) -> str:
        """Inject a fault (`:fault`, a transcript's `!` line); returns what was done, or why it could not be.
        The robot is not told: it must notice by itself."""
        try:
            done = self.world.inject(text)
        except FaultError as err:
            return f"No fault injected: {err}."
        self._emit("fault", done)
        return f"Fault: {done}."

    def name_of(self, symbol: str) -> str:
        """How the robot names a thing: "the red block"."""
        return self._labels.get(symbol) or "the " + symbol.replace("_", " ")

    def locate(self, symbol: str) -> str | None:
        """Where an object is now, in words ("on the Beta desk", "in my hand", "on the floor at x 1.2, y 3.4");
        None when it is not in the world."""
        at = self.world.where(symbol)
        if at is None:
            return None
        facts = self.world.facts()
        if ("holding", "robot", symbol) in facts:
            return "in my hand"
        on = sorted(f[2] for f in facts if f[0] == "on" and f[1] == symbol)
        if on:
            return "on " + self.name_of(on[0])
        return f"on the floor at x {at[0]:.1f}, y {at[1]:.1f}"

    def holds(self, fact: tuple[str, ...]) -> bool:
        return tuple(fact) in self.facts()

    def fact_vocabulary(self) -> dict[str, int]:
        return dict(FACT_VOCABULARY)

    # -- understanding and acting ----------------------------------------------------------------
    @property
    def context(self) -> Context:
        """What the next utterance is understood against, derived from the conversation."""
        facts = self.facts()
        return self.talk.context(tuple(self.goals.pending()), facts, self.discourse, self.told,
                                 lambda symbol: locations(self.facts()).get(symbol))

    def scene(self) -> Scene:
        """What the conversation policy reads of the world and the tasks, taken once per utterance."""
        at = self.situation()
        spots = tuple(Spot(p.name, p.x, p.y, getattr(p, "solid", True)) for p in self.world.spec.places)
        foods = {e.kind: e.symbol for e in self.entities if e.sem_type == "food"}
        return Scene(at, MappingProxyType(dict(self._labels)), MappingProxyType(locations(at.facts)), spots,
                     self.world.robot_pose[:2], tuple(self.goals.pending()), self.goals.paused,
                     MappingProxyType(foods), self.world.check, self.world.within_bounds, self.world.path_clear)

    def describe(self, ins: Instruction, generic: bool = False) -> str:
        """How the robot says an instruction; generic: things to pick up become "something" (Scenario 2)."""
        return describe(ins, self._labels, generic)

    def _emit(self, kind: str, text: str) -> None:
        self.log.append(Event(kind, text, self.world.time))
        if kind == "finished" and text == "takePicture()" and self.world.pictures:
            self._reply(what_was_seen(self.world.pictures[-1].seen, self._labels))

    def _reply(self, text: str) -> None:
        self._emit("reply", text)

    def _hear(self, text: str) -> None:
        """Understand, decide, apply: the policy (planner/conversation.py) makes every decision."""
        self._emit("heard", text)
        reading = understand(text, self.lexicon, self.context)
        self.readings.append(reading)
        self._apply(decide(reading, self.scene(), self.talk, Means(self.goals, self.teacher, self.lexicon)), reading)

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
                case Pause(anyway=anyway):
                    self.talk = replace(self.talk, halted=self.goals.pause() or anyway or self.talk.halted)
                case Resume(done=done, otherwise=otherwise):
                    self._reply(done if self.goals.resume() else otherwise)
                case Unhalt():
                    self.talk = replace(self.talk, halted=False)
                case Ask(question=question):
                    self.talk = replace(self.talk, question=question)
                case Record(keep=keep):
                    self.talk = after(self.talk, keep, submitted)
                case Learn(script=script, forget=forget, reply=reply):
                    if script is not None:
                        self.learn(script)
                    if forget is not None:
                        self.unlearn(forget)
                    self._reply(self._saved(reply))
                case LearnMeal(number=number, foods=foods):
                    self._add_meal(number, foods)
                    self._relex()
                    self.store.meals[number] = foods
                    self._reply(self._saved())
                case _:
                    assert_never(command)

    def _add_meal(self, number: str, parts: tuple[str, ...]) -> None:
        known = {e.symbol for e in self.entities}
        if all(p in known for p in parts):  # a meal taught in a kitchen with other foods is not offered here
            meal = meal_entity(number, parts)
            self.entities = [e for e in self.entities if e.symbol != meal.symbol] + [meal]

    # -- what teaching changes -------------------------------------------------------------------
    def learn(self, script: Script) -> None:
        self.scripts[script.name] = script
        self.store.scripts[script.name] = script
        self.store.forgotten.discard(script.name)
        self._emit("learned", script.render())

    def unlearn(self, name: str) -> bool:
        if name not in self.scripts:
            return False
        del self.scripts[name]
        self.store.scripts.pop(name, None)
        self.store.forgotten.add(name)
        self._emit("forgot", name)
        return True

    def _saved(self, reply: str = "OK.") -> str:
        try:
            note = self.store.save()
        except OSError as err:
            return f"{reply} But I could not save it: {err}."
        return f"{reply} ({note})" if note else reply  # a spoilt store set aside on the way, say


def _solver(planner: str, domain: Domain) -> Callable[[frozenset[Fact], Goal, Check | None], list[GroundAction] | None] | None:
    """None for the built-in planner (pyperplan, grounded per problem); a Fast Downward call for "fd"."""
    if planner == "pyperplan":
        return None
    if planner != "fd":
        raise ValueError(f"unknown planner {planner!r} (planners: pyperplan, fd)")
    from planner.fd import FDError, available, solve_with_fd

    if not available():
        raise FDError("Fast Downward is not installed: pip install -e '.[fd]'")
    objects = {t: list(n) for t, n in domain.objects}
    return lambda state, goal, check: solve_with_fd(state, goal, [], schemas=list(domain.schemas), objects=objects,
                                                    check=check)
