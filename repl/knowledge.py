"""What teaching changes: the scripts and meals the robot knows, the words made from them, and the store."""
from __future__ import annotations

from typing import Callable

from nlu import Lexicon
from nlu.taught import taught_verbs
from planner.teaching import Lesson, new_verb
from planner.scripts import Script, builtin_scripts
from planner.store import Store
from repl.world_language import entities, meal_entities, meal_entity
from sim2d import WorldSpec

Emit = Callable[[str, str], None]  # an event for the session's log: (kind, text)


class Knowledge:
    """The scripts and the things the robot knows of (meals taught included), the lexicon and labels made from
    them, and the store they are saved in. Carrying out Learn and LearnMeal commands is what changes them."""

    def __init__(self, spec: WorldSpec, store: Store, emit: Emit) -> None:
        self.store = store
        self._emit = emit
        self._compass = getattr(spec, "compass", False)
        self._teaching: tuple[str, int] | None = None  # the verb being taught and its number of things
        self.entities = entities(spec) + meal_entities(spec)
        self.scripts = {k: v for k, v in builtin_scripts().items() if k not in store.forgotten}
        self.scripts.update(store.scripts)
        for number, foods in store.meals.items():
            self._add_meal(number, foods)
        self._relex()

    def _relex(self) -> None:
        """The lexicon and labels follow the entities, which teaching can extend."""
        # the verbs taught are words from now on: typed, spoken (the speech grammar follows the lexicon) and offered
        arities = {name: len(s.params) for name, s in self.scripts.items()}
        if self._teaching is not None:  # used by its name before an ending is said, it ends its lesson
            arities.setdefault(*self._teaching)
        taught = taught_verbs(arities)
        self.lexicon = Lexicon(self.entities, motion=self._compass, taught=taught)
        self.labels = {e.symbol: e.label for e in self.entities}

    def teaching(self, lesson: Lesson | None) -> None:
        """The lesson going on (None: none): the new verb it teaches is a word while it lasts."""
        verb = new_verb(lesson)
        if verb != self._teaching:
            self._teaching = verb
            self._relex()

    def keep(self, script: Script | None, forget: str | None, reply: str) -> str:
        """A script learnt (or one forgotten), kept and saved; `reply` with what saving says."""
        if script is not None:
            self._learn(script)
        if forget is not None:
            self._unlearn(forget)
        self._relex()
        return self._saved(reply)

    def keep_meal(self, number: str, foods: tuple[str, ...]) -> str:
        """A meal defined, understood from now on and saved; what to reply."""
        self._add_meal(number, foods)
        self._relex()
        self.store.meals[number] = foods
        return self._saved()

    def _add_meal(self, number: str, parts: tuple[str, ...]) -> None:
        known = {e.symbol for e in self.entities}
        if all(p in known for p in parts):  # a meal taught in a kitchen with other foods is not offered here
            meal = meal_entity(number, parts)
            self.entities = [e for e in self.entities if e.symbol != meal.symbol] + [meal]

    def _learn(self, script: Script) -> None:
        self.scripts[script.name] = script
        self.store.scripts[script.name] = script
        self.store.forgotten.discard(script.name)
        self._emit("learned", script.render())

    def _unlearn(self, name: str) -> None:
        if name not in self.scripts:
            return
        del self.scripts[name]
        self.store.scripts.pop(name, None)
        self.store.forgotten.add(name)
        self._emit("forgot", name)

    def _saved(self, reply: str = "OK.") -> str:
        try:
            note = self.store.save()
        except OSError as err:
            return f"{reply} But I could not save it: {err}."
        return f"{reply} ({note})" if note else reply  # a spoilt store set aside on the way, say
