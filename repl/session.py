"""The headless session: one world, one parser, one goal manager; the REPL, replay and tests all drive it."""
from __future__ import annotations

import math
import random
from dataclasses import dataclass, replace
from types import MappingProxyType
from typing import Callable, assert_never

from nlu import Context, Instruction, Lexicon, Reading, understand
from nlu.semantics import (
    Arg, Cancel, Cannot, DefineMeal, EditScript, Forget, Fragment, Halt, Instruct, Negate, Question, Ref, Resume,
    Sequence, Social, Stop, SwapFoods, Teach, TeachEnd,
)
from nlu.talk import small_talk
from nlu.understand import ASK_INSTEAD
from planner import GoalManager, Task
from planner.domain import Domain
from planner.library import GOAL_PHRASES, NEEDS_SCRIPT, schemas_for
from planner.motion import off_the_map
from planner.strips import Check, Fact, Goal, GroundAction, Stopped
from planner.scripts import ExpandError, Script, builtin_scripts
from planner.store import Store
from planner.tasking import Planned, Refusal, Request, Situation, plan_instruction
from planner.teaching import Taught, Teacher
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
        self.context = Context(where=lambda symbol: locations(self.facts()).get(symbol))
        # The parts of the last task asked for (one, or a sequence's), each with the instruction said for it:
        # what a correction replaces, "never mind" drops and "don't ..." cancels.
        self._parts: list[tuple[Instruction, Task]] = []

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
    def _emit(self, kind: str, text: str) -> None:
        self.log.append(Event(kind, text, self.world.time))
        if kind == "finished" and text == "takePicture()" and self.world.pictures:
            self._reply(self._what_was_seen(self.world.pictures[-1].seen))

    def _what_was_seen(self, seen: tuple[str, ...]) -> str:
        """The picture just taken, in words: what is in view, nearest first."""
        if not seen:
            return "I took a picture; nothing I know is in view."
        names = [self._labels.get(x, x.replace("_", " ")) for x in seen]
        listed = ", ".join(names[:-1]) + " and " + names[-1] if len(names) > 1 else names[0]
        return f"I took a picture. I see {listed}."

    def _reply(self, text: str) -> None:
        self._emit("reply", text)

    def _hear(self, text: str) -> None:
        self._emit("heard", text)
        pending = self.goals.pending()
        self.context.under_way = next((i for i, (_, t) in enumerate(self._parts) if t in pending), None)
        self.context.held = tuple(f[2] for f in self.facts() if f[:2] == ("holding", "robot"))
        reading = understand(text, self.lexicon, self.context)
        self.readings.append(reading)
        # A question asked is answered by the next utterance or not at all.
        self.context.question = reading.problem if reading.problem and reading.problem.candidates else None
        lesson = self.teacher.lesson
        if lesson is not None and isinstance(reading.utterance, Sequence):
            self._reply("Please teach me one step at a time.")
            return
        if lesson is not None and not lesson.while_doing \
                and isinstance(reading.utterance, (Instruct, Fragment, SwapFoods)):
            # A step of a lesson: what it means is settled when teaching ends (§3.4), not against what runs now.
            self._reply(self.teacher.take(text, self.lexicon))
            return
        if reading.halt:
            self._halt()
        if reading.problem is not None:
            self._reply(reading.problem.reply)
            self._say_remarks(reading)
            return
        if reading.talk:
            reply = small_talk(text)
            if reading.question and reply == "OK.":
                # "Are you going to the Alpha desk?": what it can say is what it is doing
                reply = "I can't answer that." + (f" {self._answer('what')}" if self.goals.current else "")
            self._reply(reply)
            return
        utt = reading.utterance
        assert utt is not None
        if not isinstance(utt, (Social, Question, Halt)):
            self.context.halted = False
        match utt:
            case Stop():
                self.goals.cancel_all()
                self._reply("OK.")
            case Social(reply=reply) | Cannot(reply=reply):
                self._reply(reply)
            case Question(about=about):
                self._reply(self._answer(about))
            case DefineMeal(number=number, foods=foods):
                self._reply(self._define_meal(number, foods))
            case Teach(instruction=ins, while_doing=while_doing):
                self._reply(self.teacher.start(ins, while_doing, locations(self.facts())))
            case TeachEnd(instruction=ins):
                self._reply(self._keep(self.teacher.end(ins, self.lexicon, self.scripts)))
            case Forget(instruction=ins):
                self._reply(self._keep(self.teacher.forget(ins, self.scripts)))
            case EditScript(script=script, old=old, new=new):
                self._reply(self._keep(self.teacher.edit(script, old, new, self.lexicon, self.scripts, self.context.where)))
            case Cancel():
                self._reply(self._cancel_last())
            case Resume():
                reply = self._resume()
                if reply:
                    self._reply(reply)
            case Negate():
                assert reading.negated is not None
                self._reply(self._negate(reading.negated))
            case Instruct() | Fragment() | SwapFoods() | Sequence():
                self._act(reading, text)
            case Halt():
                # Only editing terms ("No!", "Wait."): halt, and the next utterance says what to do instead.
                if self.context.last is not None:
                    self._halt()
                    self._reply(ASK_INSTEAD)
                else:
                    self._reply("OK.")
            case _:
                assert_never(utt)

    def _act(self, reading: Reading, text: str) -> None:
        """An instruction, a sequence or the part of one that corrects what came before."""
        if self.teacher.lesson is not None and reading.resolved is not None and not reading.steps:
            # Teaching while doing: each step is carried out as it is taught; corrections (and any undo they
            # need) run for real, but the script is still pruned from what was said.
            reply = self.teacher.take(text, self.lexicon)
            if reply != "OK.":
                self._reply(reply)
            elif not self._instruct(reading, reading.resolved):  # it says why, and the step is not kept
                self.teacher.drop_last_step()
        elif reading.steps and reading.corrects is None:
            self._instruct_all(reading, reading.steps)
        elif reading.resolved is not None:
            self._instruct(reading, reading.resolved)

    def _say_remarks(self, reading: Reading) -> None:
        for remark in reading.remarks:
            self._reply(remark)

    def _halt(self) -> None:
        """Stop moving and wait for the correction: the person rejected what is under way."""
        if self.goals.pause() or self.context.last is not None:
            self.context.halted = True

    def _resume(self) -> str:
        """'Go on.' after a halt. A relative move is made again towards the cell it was going to, from where
        the robot stopped; anything else is planned again from here."""
        self.context.halted = False
        task = self.goals.current if self.goals.paused else None
        told = task.said if task is not None else None
        part = next((i for i, (_, t) in enumerate(self._parts) if t is task), None)
        if told is not None and told.relative and part is not None:
            again = Reading(said="go on", corrects=told, part=part)
            return "" if self._instruct_all(again, [told]) else "I cannot go on."
        return "OK." if self.goals.resume() else "OK, but I was not doing anything."

    def _live(self) -> list[tuple[Instruction, Task]]:
        """The parts of the last task that are under way or waiting."""
        pending = self.goals.pending()
        return [(ins, t) for ins, t in self._parts if t in pending]

    def _cancel_last(self) -> str:
        """'Never mind.' / 'Scratch that.': the last task asked for is dropped, whatever part of it is left."""
        live = self._live()
        for _, task in reversed(live):
            self.goals.cancel(task)
        return "OK." if live else "OK, I was not doing anything."

    def _negate(self, ins: Instruction) -> str:
        """'Don't hit it.': the task under way or waiting that it names is cancelled. A move's number of
        steps is left out: "don't move up" names any move up."""
        said = {a.symbol for a in ins.args if a.symbol and a.sem_type != "distance"}
        for task in self.goals.pending():
            told = task.said
            if told is not None and told.action == ins.action and said <= {a.symbol for a in told.args}:
                self.goals.cancel(task)
                return f"OK, I won't {task.description}."
        for told, task in reversed(self._parts):
            if told.action == ins.action and said <= {a.symbol for a in told.args} and task.goal.satisfied(self.facts()):
                return f"That is done already: I did {task.description}."
        return "OK, I won't."

    def _define_meal(self, number: str, foods: tuple[str, ...]) -> str:
        """'Meal number four is soda, grapes and milk.': a new goal state, named in words, kept in the store."""
        by_kind = {e.kind: e.symbol for e in self.entities if e.sem_type == "food"}
        missing = [f for f in foods if f not in by_kind]
        if missing:
            return f"I don't know the food '{missing[0]}'."
        parts = tuple(by_kind[f] for f in foods)
        self._add_meal(number, parts)
        self._relex()
        self.store.meals[number] = parts
        return self._saved()

    def _add_meal(self, number: str, parts: tuple[str, ...]) -> None:
        known = {e.symbol for e in self.entities}
        if all(p in known for p in parts):  # a meal taught in a kitchen with other foods is not offered here
            meal = meal_entity(number, parts)
            self.entities = [e for e in self.entities if e.symbol != meal.symbol] + [meal]

    # -- what teaching changes -------------------------------------------------------------------
    def _keep(self, taught: Taught) -> str:
        """Keep what teaching learnt or forgot, and save it; the reply to say."""
        if taught.learn is not None:
            self.learn(taught.learn)
        if taught.forget is not None:
            self.unlearn(taught.forget)
        changed = taught.learn is not None or taught.forget is not None
        return self._saved(taught.reply) if changed else taught.reply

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

    def _answer(self, question: str) -> str:
        if question == "what":
            running = self.goals.current
            return f"I am going to {running.description}." if running else "Nothing."
        at = [self._labels.get(f[2], f[2]) for f in self.facts() if f[:2] == ("at", "robot")]
        if at:
            return f"I am at {at[0]}."
        x, y, _ = self.world.robot_pose
        return f"I am at ({x:.1f}, {y:.1f})."

    def _instruct(self, reading: Reading, ins: Instruction) -> bool:
        """Act on an instruction understood; replies "OK." and returns True, or says why not. A correction of
        an earlier part of a sequence comes with the parts after it, read again (`reading.steps`)."""
        return self._instruct_all(reading, reading.steps if reading.corrects is not None and reading.steps else [ins])

    def _prepared(self, ins: Instruction, before: Instruction | None = None) -> Instruction | str:
        """The instruction with what it leaves to the world filled in, or what to say when it cannot be;
        `before`: the part of a sequence done just before it, which decides where it starts."""
        if any(a.symbol is None and a.ref.pronoun == "something" for a in ins.args):
            # "something" is a parameter when teaching ("how to retrieve something"); to act, a thing is needed
            return "Which thing do you mean by \"something\"?"
        if ins.action == "retrieveFrom" and len(ins.args) == 1:
            return self._from_where_it_is(ins)
        if ins.action == "placeObject" and len(ins.args) == 1:
            return self._where_to_put(ins, before)
        return ins

    def _instruct_all(self, reading: Reading, said: list[Instruction]) -> bool:
        """Act on the instructions of one utterance (one, or a sequence's parts), each its own task done in
        order; a correction replaces the part it reaches. Replies "OK." and returns True, or says why not."""
        part = reading.part if reading.part is not None and reading.part < len(self._parts) else None
        corrected = self._parts[part][1] if part is not None and reading.corrects is not None else None
        if reading.corrects is not None:
            reading.notes.append(f"corrects {reading.corrects}")
        planned: list[tuple[Instruction, Planned, str]] = []
        pending = self.goals.pending()
        ahead = pending[-1].said if pending and corrected is None else None
        at = self.situation()
        for k, ins0 in enumerate(said):
            # what is done before it: the part before, or the task it will wait for ("now put it down")
            ins = self._prepared(ins0, planned[-1][0] if planned else ahead)
            if isinstance(ins, str):
                self._reply(ins)
                return False
            description = self.describe(ins)
            after = planned[-1][1].goal if planned else (pending[-1].goal if pending and corrected is None else None)
            # The first part is planned now, from here (a task behind one under way, too: whether it can be
            # done is said before "OK"); a part after it is planned when it starts, from where the robot is then.
            request = Request(ins, reading.corrects, corrected if k == 0 else None, after, now=k == 0)
            try:
                with self.goals.interruptible():
                    found = plan_instruction(at, request, self.goals)
            except ExpandError as err:  # a script from a hand-edited store, say: the robot says so and goes on
                self._reply(f"I cannot {description}: {err}.")
                return False
            except Stopped:  # something else was said while it was planned (the REPL plans off its loop)
                self._reply(f"I stopped planning {description}.")
                return False
            unknown = ins.action in NEEDS_SCRIPT and ins.action not in self.scripts
            if unknown or (isinstance(found, Refusal) and found.kind == "unknown"):
                phrase = self.describe(ins, generic=True)
                self._reply(f"I cannot {phrase} because I do not know how to {phrase}.")
                return False
            if isinstance(found, Refusal):  # its goal cannot be reached from here
                self._reply(f"I cannot {description}.")
                return False
            reading.notes.extend(found.notes)
            given = list(found.given) if found.given is not None else None
            refused = self._refused(given)
            if refused is not None:
                self._reply(f"I cannot {description}: {refused}.")
                return False
            leaving = self._off_the_map(given) if k == 0 and (corrected is not None or not pending) else None
            if leaving is not None:
                self._reply(f"I cannot {description}: {leaving}.")
                return False
            planned.append((ins0, found, description))
        if corrected is None and len(planned) == 1 and self._already(planned[0][0], planned[0][1].goal, planned[0][2]):
            self._reply("I'm already doing that.")
            return True
        waiting = self.goals.pending()
        if corrected is None and waiting:
            self._reply(f"OK, after I {waiting[-1].description}.")  # queued: done after what is under way
        else:
            self._reply("OK.")
        if len(planned) > 1:
            self._emit("sequence", " → ".join(f"{i + 1}. {p[2]}" for i, p in enumerate(planned)))
        self._say_remarks(reading)
        if corrected is not None and part is not None:
            # A correction of an earlier part of a sequence: the parts after it are asked again after it.
            for _, t in reversed(self._parts[part + 1:]):  # the last first, so none starts as another is dropped
                self.goals.cancel(t)
        parts: list[tuple[Instruction, Task]] = []
        for k, (ins0, found, description) in enumerate(planned):
            if k == 0 and corrected is not None:
                task = self.goals.replace(corrected, found, description, said=ins0)
            else:
                task = self.goals.submit(found, description, said=ins0)
            parts.append((ins0, task))
        if corrected is not None and part is not None:
            parts = self._parts[:part] + parts
        self._parts = parts
        self.context.recent = tuple(i for i, _ in parts) if len(parts) > 1 else ()
        self.context.last = parts[-1][0]
        return True

    def _refused(self, steps: list[GroundAction] | None) -> str | None:
        """Why the world would refuse one of the given steps ("'cone' is not a doorway ..."), or None."""
        for step in steps or []:
            try:
                self.world.check(step.name, step.call_args)
            except ValueError as err:
                return str(err).split(": ", 1)[-1]  # without the primitive's name: the description says it
        return None

    def _off_the_map(self, steps: list[GroundAction] | None) -> str | None:
        """Why steps made from where the robot is would take it off the map, or None: refused, not attempted."""
        grid = self.world.spec.grid
        found = off_the_map(steps or [], self.pose(), grid or 1.0, self.world.within_bounds)
        if found is None:
            return None
        (x, y), (ux, uy) = found.start, found.along
        short = max(0.0, found.metres - 0.1)
        if not self.world.path_clear((x, y), (x + ux * short, y + uy * short), 0.2):
            return None  # a wall comes first: it stops the robot there, and the robot says how far it got
        unit = "squares" if grid else "m"
        return f"that would take me off the map (I can go {found.far:.1f} {unit} that way)" if found.far >= 0.05 \
            else "that would take me off the map (I am at its edge)"

    def _already(self, ins: Instruction, goal: Goal, description: str) -> bool:
        """The same instruction again while it is under way or waiting (a relative move: said the same)."""
        return any((t.goal == goal or str(t.said) == str(ins)) and t.description == description
                   for t in self.goals.pending())

    def _where_to_put(self, ins: Instruction, before: Instruction | None = None) -> Instruction | str:
        """'Put it down.': on the place the robot is at (or will be at, after the part before it), or else the
        nearest place."""
        thing = ins.args[0].symbol or ""
        if before is None and not self.holds(("holding", "robot", thing)):
            return f"I am not holding {self._labels.get(thing, thing)}."
        at = next((f[2] for f in self.facts() if f[:2] == ("at", "robot")), None)
        if before is not None:
            names = {p.name for p in self.world.spec.places}
            there = [a.symbol for a in before.args if a.symbol and a.symbol in names]
            taken = [self.context.where(a.symbol) for a in before.args if a.symbol and a.symbol not in names]
            found = [*there, *(t for t in taken if t)]
            at = found[-1] if found else at
        if at is None:
            x, y, _ = self.world.robot_pose
            places = [p for p in self.world.spec.places if getattr(p, "solid", True)] or list(self.world.spec.places)
            if not places:
                return "There is no place here to put it on."
            at = min(places, key=lambda p: (p.x - x) ** 2 + (p.y - y) ** 2).name
        label = self._labels.get(at, at)
        return replace(ins, args=(*ins.args, Arg("location", Ref(label), role="on", symbol=at)))

    def _from_where_it_is(self, ins: Instruction) -> Instruction | str:
        """'Retrieve the blue block.': from the place it is on now; or what to say when it is on none."""
        thing = ins.args[0].symbol or ""
        place = self.context.where(thing)
        if place is None:
            said = self.describe(ins).removeprefix("retrieve ")
            return f"I am holding {said} already." if self.holds(("holding", "robot", thing)) else \
                f"Where should I take {said} from?"
        label = self._labels.get(place, place)
        return replace(ins, args=(*ins.args, Arg("location", Ref(label), role="from", symbol=place)))

    def describe(self, ins: Instruction, generic: bool = False) -> str:
        """How the robot says an instruction; generic: things to pick up become "something" (Scenario 2)."""
        labels = [
            "something" if (generic and a.sem_type == "object") or a.ref.pronoun == "something"
            else _measure(a) if a.sem_type in ("distance", "angle", "heading", "sense") and ins.action != "move"
            else self._labels.get(a.symbol or "", a.symbol or a.ref.words)
            for a in ins.args
        ]
        template = GOAL_PHRASES.get(ins.action, ins.action)
        if template.count("{") > len(labels):
            template = template.split(" from ")[0]  # "retrieve something" without its place
        if template.count("{") > len(labels):  # "turn the bolt" without its tool, in a lesson or a negation
            template = template.split(" with ")[0].split(" on ")[0]
        text = template.format(*labels)
        for new, old in ins.swaps:
            text += f" with {self._labels.get(new, new)} instead of {self._labels.get(old, old)}"
        return text


def _measure(a: Arg) -> str:
    """How a distance, angle, heading or sense is said back: as the person said it, or what was assumed."""
    if a.ref.words:
        return a.ref.words
    return {"angle": f"{a.symbol} degrees", "distance": "1 metre"}.get(a.sem_type, a.symbol or "")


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
