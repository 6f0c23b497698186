"""Answers to questions about the world and the task, each one or two sentences drawn from the facts, the tasks
and the conversation (nlu/topics.py holds what a question can ask about)."""
from __future__ import annotations

from typing import Callable, Iterable, Mapping, Sequence, assert_never

from nlu import topics as T
from nlu.lexicon import Entity
from planner.dialogue import Conversation, Scene
from planner.facing_answer import facing_answer
from planner.service_answers import service_answer
from planner.help_examples import abilities, examples
from planner.phrasing import answer as doing_or_where, describe
from sim2d.catalog import small_number

# What a question asks of the world as it is now: a task under way may change that answer soon.
_STATE_TOPICS = (T.Holding, T.WhereIs, T.OnPlace, T.HowMany, T.IsOn)


def answer_question(topic: T.Topic, scene: Scene, talk: Conversation, entities: Sequence[Entity] = ()) -> str:
    """The answer to a question about `topic`, read off `scene` and `talk` (and the world's things, as nlu
    knows them, for what the robot can do). Asked while a task is under way, an answer about how the world is
    says so ("Nothing; my hand is empty. That is for now: I am going to pick up the red block."): a person
    asking right after the request would otherwise take the answer as the task's result."""
    said = _answer(topic, scene, talk, entities)
    if isinstance(topic, _STATE_TOPICS) and scene.current is not None and not scene.paused:
        return f"{said} That is for now: I am going to {scene.current.description}."
    return said


def _answer(topic: T.Topic, scene: Scene, talk: Conversation, entities: Sequence[Entity]) -> str:
    facts, name = scene.at.facts, _namer(scene.labels)
    held = [f[2] for f in facts if f[:2] == ("holding", "robot")]
    match topic:
        case T.Holding(thing=None, yes_no=True, empty=empty):
            if held:
                return f"{'No' if empty else 'Yes'}, I am holding {name(held[0])}."
            return f"{'Yes' if empty else 'No'}, my hand is empty."
        case T.Holding(thing=None):
            return f"I am holding {name(held[0])}." if held else "Nothing; my hand is empty."
        case T.Holding(thing=thing):
            if thing in held:
                return f"Yes, I am holding {name(thing)}."
            return f"No, I am holding {name(held[0])}." if held else "No; my hand is empty."
        case T.WhereIs(things=things):
            return " ".join(_where(t, scene) for t in things)
        case T.WhereAmI() | T.Doing():
            return _doing(topic, scene, talk)
        case T.OnPlace(place=place, asks=asks, only=only):
            there = [t for t in _on(place, facts) if not only or t in only]
            yes, no = ("No", "Yes") if asks == "empty" else ("Yes", "No")
            lead = "" if asks == "what" else f"{yes if there else no}: " if there else f"{no}, "
            return f"{lead}On {name(place)}: {_listed(there, name)}." if there else \
                f"{lead}{'n' if lead else 'N'}othing is on {name(place)}."
        case T.HowMany():
            return _how_many(topic, scene)
        case T.IsOn(thing="robot", place=place):
            at = [f[2] for f in facts if f[:2] == ("at", "robot")]
            return f"Yes, I am at {name(place)}." if place in at else f"No. {_where('robot', scene)}"
        case T.IsOn(thing=thing, place=place):
            return f"Yes, {name(thing)} is on {name(place)}." if ("on", thing, place) in facts else \
                f"No. {_where(thing, scene)}"
        case T.Next():
            later = [t.description for t in scene.pending[1:]]
            if later:
                return f"Next I will {_listed(later, str)}."
            return f"Nothing after {scene.current.description}." if scene.current else "Nothing; I have nothing to do."
        case T.Asked():
            return _asked(scene, talk)
        case T.MealFoods(meal=meal, food=str() as food):
            foods = scene.at.meals.get(meal, ())
            return f"Yes, {name(meal)} has {name(food)}." if food in foods else \
                f"No: {name(meal)} is {_listed(foods, name)}." if foods else f"I don't know what is in {name(meal)}."
        case T.Served() | T.AtArm() | T.Stock(): return service_answer(topic, scene)  # noqa: E701
        case T.Menu(): return _menu(scene.at.meals, name)  # noqa: E701  (issue 26: a line, for the size limit)
        case T.MealFoods(meal=meal):
            foods = scene.at.meals.get(meal, ())
            return f"{_cap(name(meal))} is {_listed(foods, name)}." if foods else f"I don't know what is in {name(meal)}."
        case T.Reachable(places=places):
            return f"I can go to {_listed(places, name)}."
        case T.Abilities():
            return _abilities(scene, entities)
        case T.Facing():
            return facing_answer(scene)
        case T.WhyStopped():
            return _cap(_why_stopped(scene, talk))
        case T.NotSeen(reply=reply):
            return reply
        case _:
            assert_never(topic)


def _asked(scene: Scene, talk: Conversation) -> str:
    said = [describe(p.said, scene.labels) for p in talk.parts]
    return f"You asked me to {_listed(said, str, 'then')}." if said else "You have not asked me to do anything yet."


def _namer(labels: Mapping[str, str]) -> Callable[[str], str]:
    return lambda symbol: labels.get(symbol, symbol.replace("_", " "))


def _cap(text: str) -> str:
    return text[:1].upper() + text[1:]


def _listed(items: Iterable[str], name: Callable[[str], str], last: str = "and") -> str:
    said = [name(x) for x in items]
    return said[0] if len(said) == 1 else ", ".join(said[:-1]) + f" {last} " + said[-1]


def _on(place: str, facts: frozenset[tuple[str, ...]]) -> list[str]:
    return sorted(f[1] for f in facts if f[0] == "on" and len(f) == 3 and f[2] == place)


def _where(thing: str, scene: Scene) -> str:
    """Where one thing (or the robot) is, as a sentence."""
    facts, name = scene.at.facts, _namer(scene.labels)
    if thing == "robot":
        return doing_or_where("where", None, facts, scene.labels, scene.robot)
    if ("holding", "robot", thing) in facts:
        return f"I am holding {name(thing)}."
    on = next((f[2] for f in facts if f[:2] == ("on", thing) and len(f) == 3), None)
    if on is not None:
        return f"{_cap(name(thing))} is on {name(on)}."
    if ("on-floor", thing) in facts:
        return f"{_cap(name(thing))} is on the floor."
    spot = next((s for s in scene.spots if s.name == thing), None)
    if spot is not None:
        here = [f[2] for f in facts if f[:2] == ("at", "robot")]
        if thing in here:
            return f"I am at {name(thing)}."
        room = next((r for r in scene.spots if r.name != thing and r.holds(spot.x, spot.y)), None)
        if room is not None:  # "where's the blue sofa?": in the room it stands in, as a person says it
            mine = next((r for r in scene.spots if r.holds(*scene.robot)), None)
            here = " too" if mine is room else f"; I am in {name(mine.name)}" if mine is not None else ""
            return f"{_cap(name(thing))} is in {name(room.name)}{here}."
        return f"{_cap(name(thing))} is at ({spot.x:.1f}, {spot.y:.1f}); I am at " \
            f"({scene.robot[0]:.1f}, {scene.robot[1]:.1f})."
    return f"I don't know where {name(thing)} is."


def _doing(topic: T.WhereAmI | T.Doing, scene: Scene, talk: Conversation) -> str:
    about = "where" if isinstance(topic, T.WhereAmI) else "what"
    said = doing_or_where(about, scene.current.description if scene.current else None, scene.at.facts,
                          scene.labels, scene.robot)
    if about == "what" and scene.current is not None and (scene.paused or talk.halted):
        return f"{said[:-1]}, but I am waiting for you: {_why_stopped(scene, talk)}"
    if about == "what" and scene.current is None and talk.lesson is not None:
        return f"I am learning how to {talk.lesson.phrase}."
    held = [f[2] for f in scene.at.facts if f[:2] == ("holding", "robot")]
    if about == "what" and scene.current is None and held:
        return f"Nothing right now; I am holding {scene.labels.get(held[0], held[0])}."
    return said


def _how_many(topic: T.HowMany, scene: Scene) -> str:
    facts, name = scene.at.facts, _namer(scene.labels)
    things = [t for t in topic.things if topic.place is None or ("on", t, topic.place) in facts]
    where = f" on {name(topic.place)}" if topic.place else ""
    if topic.yes_no:
        return f"Yes: {_listed(things, name)}{where}." if things else f"No, there is none{where}."
    count = len(things)
    noun = topic.noun if count != 1 else topic.noun.rstrip("s") if topic.noun.endswith("s") else topic.noun
    if not count:
        return f"There are no {topic.noun}{where}."
    verb, number = "is" if count == 1 else "are", small_number(count)
    if not where:
        return f"There {verb} {number} {noun}: {_listed(things, name)}."
    return f"{_cap(number)} {noun} {verb}{where}: {_listed(things, name)}."




def _abilities(scene: Scene, entities: Sequence[Entity]) -> str:
    """What this world lets the robot do, each with a sentence drawn from the world (planner/help_examples.py)."""
    return abilities(examples(scene, entities))


def _why_stopped(scene: Scene, talk: Conversation) -> str:
    if talk.halted:
        return "you corrected me, so I stopped to hear what to do instead."
    if scene.paused:
        return "you asked me to wait; say \"go on\" when I should go on."
    if scene.current is not None:
        return f"I have not stopped: I am going to {scene.current.description}."
    if talk.parts:
        return f"I finished what you asked: {describe(talk.parts[-1].said, scene.labels)}."
    return "Nobody has asked me to do anything yet."


def _menu(meals: Mapping[str, Sequence[str]], name: Callable[[str], str]) -> str:
    """"What meals do you know?": each meal the robot can deliver, with its foods (issue 26)."""
    known = [f"{name(m)}: {_listed(foods, name)}" for m, foods in meals.items() if foods]
    return "I know " + ("; ".join(known) + "." if known else "no meals here.")
