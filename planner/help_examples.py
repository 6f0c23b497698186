"""What a person can say to the robot, as sentences made from the world loaded: its rooms or places, its things,
meals and tools, and the scripts the person taught. Typed "help" and "what can you do?" / "what can I say?" both
answer from here, so the examples always name what is in front of the robot (never canned text)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

from nlu.lexicon import Entity
from planner.dialogue import Scene
from planner.lessons import head_words
from sim2d.catalog import TOOL_USES

# Turning and driving by measure: a world whose facts give the robot a compass heading.
_TURN = ("turn and drive by degrees, feet and headings", "Turn left ninety degrees.", "I mean right.")
_GRID = ("move by squares", "Move up two squares.", "Actually, three squares.")


@dataclass(frozen=True)
class Example:
    """One thing the robot can do here, and a sentence that asks for it in this world."""

    does: str  # "deliver a meal"
    said: str  # "Deliver meal number two."


@dataclass(frozen=True)
class Examples:
    """The examples for one world: instructions, a correction of the first one, a question, the taught scripts."""

    instructions: tuple[Example, ...]
    correction: Example | None
    question: Example
    taught: tuple[Example, ...] = ()

    def all(self) -> tuple[Example, ...]:
        return (*self.instructions, *self.taught, *((self.correction,) if self.correction else ()), self.question)


def examples(scene: Scene, entities: Sequence[Entity]) -> Examples:
    """The examples for the world of `scene`, the world's most particular kind of task first (meals, tools,
    rooms), each followed in `correction` by how the first one is corrected."""
    of = {t: [e for e in entities if e.sem_type == t] for t in ("location", "object", "food", "tool", "meal", "workpiece")}
    made: list[tuple[Example, str | None]] = []  # each instruction with its correction
    meals = of["meal"]
    if meals:
        made.append((Example("deliver a meal", f"Deliver {meals[1 % len(meals)].label}."),
                     f"No, {meals[-1].label}." if len(meals) > 1 else None))
    tool = next((t for t in of["tool"] if t.affords), None)
    if tool is not None and of["workpiece"]:
        use = next(u for u in TOOL_USES if u.action == tool.affords[0])
        other = next((t for t in of["tool"] if t is not tool and use.action in t.affords), None)
        made.append((Example(f"{use.verb} things with a tool", f"{use.verb.capitalize()} {of['workpiece'][0].label} "
                             f"with {tool.label}."), f"I mean, try {other.label}." if other else None))
    made += _going(scene, of["location"])
    carried = _carrying(scene, of["object"] + of["food"] + of["tool"], of["location"])
    made += [carried] if carried else []
    if scene.at.grid:
        made.append((Example(_GRID[0], _GRID[1]), _GRID[2]))
    if any(f[:2] == ("facing", "robot") for f in scene.at.facts):
        made.append((Example(_TURN[0], _TURN[1]), _TURN[2]))
    first = made[0] if made else None
    correction = Example("take a correction", first[1]) if first and first[1] else None
    return Examples(tuple(e for e, _ in made[:4]), correction, _question(scene, of), _taught(scene, of))


def _going(scene: Scene, places: list[Entity]) -> list[tuple[Example, str | None]]:
    """Going somewhere: into a room where the world has rooms (a place entered by its doorway, driven into)."""
    relations = scene.at.relations
    entered = {*relations.get("way_out", {}), *relations.get("room", {}).values()}  # places with an area
    here = {f[2] for f in scene.at.facts if f[:2] == ("in", "robot")}  # "Go to the hallway." from the hallway: no
    rooms = [p for p in places if p.symbol in entered and p.symbol not in here]
    if rooms:
        return [(Example("go into a room", f"Go to {rooms[0].label}."),
                 f"Actually, {rooms[1].label}." if len(rooms) > 1 else None)]
    if not places or scene.at.plate:  # the kitchen's arm goes to bins, but a meal says what it is for
        return []
    there = places[-1] if len(places) > 1 else places[0]
    return [(Example("go to a place", f"Go to {there.label}."),
             f"Actually, {places[0].label}." if len(places) > 1 else None)]


def _carrying(scene: Scene, things: list[Entity], places: list[Entity]) -> tuple[Example, str | None] | None:
    """Putting a thing somewhere else than where it lies; picking it up where there is nowhere else."""
    for thing in things:
        lies = scene.where.get(thing.symbol)
        elsewhere = [p for p in places if p.symbol != lies and not _room_or_doorway(scene, p)]
        if elsewhere:
            said = f"Put {thing.label} on {elsewhere[0].label}."
            return (Example("pick things up and put them down", said),
                    f"Actually, on {elsewhere[1].label}." if len(elsewhere) > 1 else None)
    return (Example("pick things up", f"Pick up {things[-1].label}."), None) if things else None


def _room_or_doorway(scene: Scene, place: Entity) -> bool:
    return place.symbol in scene.at.relations.get("doorway", {}) or place.symbol in scene.at.relations.get("doorway", {}).values()


def _question(scene: Scene, of: dict[str, list[Entity]]) -> Example:
    """A question about the world: a meal's foods, where a tool is, what is on a place, or where the robot is."""
    if of["meal"]:
        return Example("answer questions", f"What is in {of['meal'][0].label}?")
    loaded = [p for p in of["location"] if p.symbol in scene.where.values()]
    if of["tool"]:
        return Example("answer questions", f"Where is {of['tool'][0].label}?")
    if loaded:
        return Example("answer questions", f"What is on {loaded[-1].label}?")
    return Example("answer questions", "Where are you?")


def _taught(scene: Scene, of: dict[str, list[Entity]]) -> tuple[Example, ...]:
    """Each script the person taught, used on things of this world: 'Tidy the Alpha desk.'."""
    place = next((p.label for p in of["location"] if not _room_or_doorway(scene, p)), None)
    thing = next((t.label for t in of["object"] + of["food"] + of["tool"] + of["workpiece"]), None)
    made = []
    for name in sorted(scene.taught):
        script = scene.at.scripts.get(name)
        if script is None:
            continue
        head = head_words(script, scene.at.scripts)
        words = head.split()
        if ("somewhere" in words and place is None) or ("something" in words and thing is None):
            continue
        said = " ".join(place if w == "somewhere" else thing if w == "something" else w for w in words)
        made.append(Example(f"{head}, as you taught me", said[:1].upper() + said[1:] + "."))
    return tuple(made[:2])


def _quoted(e: Example) -> str:
    return f'{e.does} ("{e.said}")'


def abilities(found: Examples) -> str:
    """The answer to "what can you do?" / "what can I say?": what this world lets the robot do, each with a
    sentence that does it here."""
    said = [_quoted(e) for e in (*found.instructions, *found.taught)] or ["listen"]
    listed = said[0] if len(said) == 1 else ", ".join(said[:-1]) + " and " + said[-1]
    fix = f"; correct me any time (\"{found.correction.said}\")" if found.correction else \
        "; correct me any time (\"actually, ...\")"
    return (f"I can {listed}{fix}; ask me about the world (\"{found.question.said}\") and teach me new tasks "
            f"(\"let me show you how to ...\"). Type :help for more.")


def pointer(found: Examples) -> str:
    """What typed "help" says: where the REPL's help is, and a few sentences to say in this world."""
    said = [f"'{e.said}'" for e in found.all()[:4]]
    return ("Type :help for the meta-commands (:where, :plan, :view on ...) and :help TOPIC for the guide. "
            f"Or tell the robot, e.g. {', '.join(said)}")
