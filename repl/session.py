"""The headless session: one world, one parser, one goal manager; the REPL, replay and tests all drive it."""
from __future__ import annotations

from dataclasses import dataclass

from nlu import Context, Instruction, Lexicon, Reading, understand
from nlu.words import DIRECTIONS
from planner import GoalManager, Task
from planner.actions import bind, ground_all
from planner.library import GOAL_PHRASES, GOALS, NEEDS_SCRIPT, PRIMITIVES
from planner.strips import Fact, Goal, GroundAction
from planner.scripts import Call, Script, builtin_scripts, expand
from planner.store import Store
from repl.teaching import Teacher
from repl.world_language import FACT_VOCABULARY, entities, locations, meal_entities, meal_entity, objects_by_type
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

    def __init__(self, world: str = "office", seed: int = 0, store: Store | None = None) -> None:
        self.world = World.from_name(world)
        self.world_name = self.world.spec.name
        self.seed = seed  # the physics is deterministic; kept so transcripts can name one
        self.store = store or Store(None)  # no path: taught things last as long as the session
        self.entities = entities(self.world.spec) + meal_entities(self.world.spec)
        self.scripts = {k: v for k, v in builtin_scripts().items() if k not in self.store.forgotten}
        self.scripts.update(self.store.scripts)
        for number, foods in self.store.meals.items():
            self._add_meal(number, foods)
        self._relex()
        self.teacher = Teacher(self)
        schemas = [PRIMITIVES[p] for p in self.world.primitives() if p in PRIMITIVES]
        actions = ground_all(schemas, objects_by_type(self.world.spec))
        self.log: list[Event] = []
        self.goals = GoalManager(actions, self.world, self.facts, self._emit)
        self.readings: list[Reading] = []
        self.context = Context(where=lambda symbol: locations(self.facts()).get(symbol))
        self._last_task: Task | None = None  # the task of context.last: what a correction replaces

    def _relex(self) -> None:
        """The lexicon and labels follow the entities, which teaching can extend."""
        self.lexicon = Lexicon(self.entities)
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

    def facts(self) -> frozenset[Fact]:
        """The world's facts, plus the robot's grid cell on a map world."""
        facts = self.world.facts()
        cell = self.world.grid_position()
        if cell is not None:
            facts = facts | {("cell", "robot", str(cell[0]), str(cell[1]))}
        return facts

    def holds(self, fact: tuple[str, ...]) -> bool:
        return tuple(fact) in self.facts()

    def fact_vocabulary(self) -> dict[str, int]:
        return dict(FACT_VOCABULARY)

    # -- understanding and acting ----------------------------------------------------------------
    def _emit(self, kind: str, text: str) -> None:
        self.log.append(Event(kind, text, self.world.time))

    def _reply(self, text: str) -> None:
        self._emit("reply", text)

    def _hear(self, text: str) -> None:
        self._emit("heard", text)
        reading = understand(text, self.lexicon, self.context)
        self.readings.append(reading)
        # A question asked is answered by the next utterance or not at all.
        self.context.question = reading.problem if reading.problem and reading.problem.candidates else None
        lesson = self.teacher.lesson
        if lesson is not None and not lesson.while_doing and reading.utterance is not None \
                and reading.utterance.kind in ("instruction", "fragment"):
            # A step of a lesson: what it means is settled when teaching ends (§3.4), not against what runs now.
            self._reply(self.teacher.take(text))
            return
        if reading.problem is not None:
            self._reply(reading.problem.reply)
            return
        utt = reading.utterance
        assert utt is not None
        if utt.kind == "stop":
            self.goals.cancel_all()
            self._reply("OK.")
        elif utt.kind in ("social",):
            self._reply(utt.reply)
        elif utt.kind == "question":
            self._reply(self._answer(utt.reply))
        elif utt.kind == "define_meal":
            self._reply(self._define_meal(*utt.reply))
        elif utt.kind in ("teach", "teach_while_doing"):
            self._reply(self.teacher.start(utt.reply, while_doing=utt.kind == "teach_while_doing"))
        elif utt.kind == "teach_end":
            reply = self.teacher.end(utt.reply)
            self._reply(self._saved(reply) if reply == "OK." else reply)
        elif utt.kind == "forget":
            reply = self.teacher.forget(utt.reply)
            self._reply(self._saved(reply) if reply == "OK." else reply)
        elif utt.kind == "edit_script":
            reply = self.teacher.edit(*utt.reply)
            self._reply(self._saved(reply) if reply == "OK." else reply)
        elif lesson is not None and utt.kind in ("instruction", "fragment") and reading.resolved is not None:
            # Teaching while doing: each step is carried out as it is taught; corrections (and any undo they
            # need) run for real, but the script is still pruned from what was said.
            reply = self.teacher.take(text)
            if reply == "OK.":
                self._instruct(reading, reading.resolved)  # replies "OK." itself
            else:
                self._reply(reply)
        elif reading.resolved is not None:
            self._instruct(reading, reading.resolved)
        else:
            # Only editing terms ("Sorry."): nothing to act on yet.
            self._reply("What should I do instead?" if self.context.last else "OK.")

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
            self.store.save()
        except OSError as err:
            return f"{reply} But I could not save it: {err}."
        return reply

    def _answer(self, question: str) -> str:
        if question == "what":
            running = self.goals.current
            return f"I am going to {running.description}." if running else "Nothing."
        at = [self._labels.get(f[2], f[2]) for f in self.facts() if f[:2] == ("at", "robot")]
        if at:
            return f"I am at {at[0]}."
        x, y, _ = self.world.robot_pose
        return f"I am at ({x:.1f}, {y:.1f})."

    def _instruct(self, reading: Reading, ins: Instruction) -> None:
        description = self.describe(ins)
        corrected = self._last_task if reading.corrects is not None else None
        if reading.corrects is not None:
            reading.notes.append(f"corrects {reading.corrects}")
        moves = self._move_plan(ins, corrected)
        steps, undo = moves if moves is not None else (self._script_plan(reading, ins, corrected), 0)
        goal = self.goal_for(ins, corrected)
        if goal is None and ins.action in self.scripts:
            goal = Goal()  # a script with no goal state: done when its steps are
        if goal is None or (ins.action in NEEDS_SCRIPT and ins.action not in self.scripts):
            phrase = self.describe(ins, generic=True)
            self._reply(f"I cannot {phrase} because I do not know how to {phrase}.")
            return
        if steps is None and not self.goals.feasible(goal):
            self._reply(f"I cannot {description}.")
            return
        self._reply("OK.")
        if corrected is not None:
            task = self.goals.replace(corrected, goal, description, steps, undo)
        else:
            task = self.goals.submit(goal, description, steps, undo)
        self.context.last, self._last_task = ins, task

    def goal_for(self, ins: Instruction, corrected: Task | None = None) -> Goal | None:
        if ins.action == "move":
            x, y = self._move_target(ins, corrected)
            return Goal(frozenset({("cell", "robot", str(x), str(y))}))
        if ins.action == "deliver":
            return self._meal_goal(ins)
        if ins.action not in GOALS:
            return None
        params, templates = GOALS[ins.action]
        binding = {p: a.symbol or "" for p, a in zip(params, ins.args)}
        return Goal(frozenset(f for t in templates for f in bind(t, binding)))

    def _meal_goal(self, ins: Instruction) -> Goal | None:
        """A meal is its foods on the plate; "with fries instead of grapes" swaps items (paper §4.2.1)."""
        meal = next((e for e in self.entities if e.symbol == ins.args[0].symbol), None)
        plate = next((p.name for p in self.world.spec.places if p.kind == "plate"), None)
        if meal is None or plate is None:
            return None
        foods = list(meal.parts)
        for new, old in ins.swaps:
            foods = [new if f == old else f for f in foods]
        facts = tuple(("on", f, plate) for f in foods)
        return Goal(frozenset(facts), order=facts)

    def _start_cell(self, corrected: Task | None) -> tuple[int, int] | None:
        """Where the corrected move began, if it was a move that had begun."""
        facts = corrected.start_facts if corrected is not None else None
        cell = next((f for f in facts or () if f[:2] == ("cell", "robot")), None)
        return (int(cell[2]), int(cell[3])) if cell else None

    def _move_target(self, ins: Instruction, corrected: Task | None) -> tuple[int, int]:
        """A relative move counts from where the robot stood before the move it corrects (paper §5)."""
        start = self._start_cell(corrected) or self.world.grid_position() or (0, 0)
        dx, dy = DIRECTIONS[ins.args[0].symbol or "up"]
        n = int(ins.args[1].symbol or 1)
        return start[0] + dx * n, start[1] + dy * n

    def _move_plan(self, ins: Instruction, corrected: Task | None) -> tuple[list[GroundAction], int] | None:
        """Moves are relative, so their plan is made from where the robot is: first undo the part of a
        corrected move already made, then make the new move (paper §5). Returns the steps and how many undo."""
        if ins.action != "move" or "move" not in self.world.primitives():
            return None
        grid = self.world.spec.grid or 1.0
        x, y = (c / grid for c in self.world.robot_pose[:2])
        undo: list[GroundAction] = []
        start = self._start_cell(corrected)
        if start is not None:
            undo = _axis_moves(x, y, *start)
            x, y = start
        return undo + _axis_moves(x, y, *self._move_target(ins, corrected)), len(undo)

    def _script_plan(self, reading: Reading, ins: Instruction, corrected: Task | None) -> list[GroundAction] | None:
        """An action with a script runs the script's primitives. A correction of a running script changes
        the step found by searching its steps in reverse chronological order (paper §4.1.3)."""
        if ins.action not in self.scripts:
            return None
        call = Call(ins.action, tuple(a.symbol or "" for a in ins.args))
        steps = [self._ground(e.call) for e in expand(call, self.scripts, set(self.world.primitives()))]
        old = reading.corrects
        if corrected is None or old is None or not corrected.fixed or old.action != ins.action:
            return steps
        changed = {a.symbol for a, b in zip(old.args, ins.args) if a.symbol != b.symbol}
        done = corrected.plan[: corrected.index + 1]
        k = next((i for i in range(len(done) - 1, -1, -1) if changed & set(done[i].call_args)), None)
        if k is None:
            return steps
        reading.notes.append(f"changes step {k + 1} of {old.action}: {done[k]} → {steps[k]}")
        unchanged = [str(x) for x in steps[:k]] == [str(x) for x in corrected.plan[:k]]
        return steps[k:] if unchanged else steps

    def _ground(self, call: Call) -> GroundAction:
        """The planner's model of a primitive call, for its effects and whether they can be undone."""
        here = self.facts()
        matches = [a for a in self.goals.actions if a.name == call.name and a.call_args == call.args]
        fitting = [a for a in matches if a.pre <= here]
        return (fitting or matches or [GroundAction(call.name, call.args)])[0]

    def describe(self, ins: Instruction, generic: bool = False) -> str:
        """How the robot says an instruction; generic: things to pick up become "something" (Scenario 2)."""
        labels = [
            "something" if (generic and a.sem_type == "object") or a.ref.pronoun == "something"
            else self._labels.get(a.symbol or "", a.symbol or a.ref.words)
            for a in ins.args
        ]
        template = GOAL_PHRASES.get(ins.action, ins.action)
        if template.count("{") > len(labels):
            template = template.split(" from ")[0]  # "retrieve something" without its place
        text = template.format(*labels)
        for new, old in ins.swaps:
            text += f" with {self._labels.get(new, new)} instead of {self._labels.get(old, old)}"
        return text


def _axis_moves(x: float, y: float, tx: int, ty: int) -> list[GroundAction]:
    """Moves along the axes from (x, y) to the cell (tx, ty); a fraction undoes a move cut short."""
    out = []
    for delta, positive, negative in ((tx - x, "right", "left"), (ty - y, "up", "down")):
        if abs(delta) > 0.05:
            distance = f"{abs(delta):.2f}".rstrip("0").rstrip(".")
            out.append(GroundAction("move", (positive if delta > 0 else negative, distance)))
    return out
