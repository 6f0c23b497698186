"""How the world's places and objects appear to language and to the planner."""
from __future__ import annotations

from planner.belt import Belt

from types import MappingProxyType

from nlu import Entity
from sim2d import WorldSpec
from sim2d.catalog import TOOL_USES, small_number, tool_use_by_verb


def entities(spec: WorldSpec) -> list[Entity]:
    """Places are locations named by their label ("Alpha desk"); objects are described by colour and shape, and
    named by their label when the world file gives one ("seven up")."""
    out = []
    synonyms = dict(getattr(spec, "synonyms", ()))  # kind -> other nouns for it, from the world file's [synonyms]
    for p in spec.places:
        words = p.label.split()
        names = tuple(w.lower() for w in words if w.lower() != p.kind)
        if len(names) > 1:  # "lost and found" is a name said whole too, though "and" is the robot's own word
            names += (" ".join(names),)
        out.append(Entity(p.name, p.kind, "location", names, (), f"the {p.label}", synonyms=synonyms.get(p.kind, ())))
    for o in spec.objects:
        size_word = getattr(o, "size_word", None)
        descriptors = tuple(d for d in (o.colour, o.shape, size_word) if d)
        # "cube" is the default shape, too plain to say; a chosen shape is part of how people tell blocks apart.
        shape = o.shape if o.shape not in ("cube", "box") and getattr(o, "type", "object") == "object" else ""
        said = [w for w in (size_word, o.colour, shape) if w]
        # A label the world file gives ("seven up") is a name said whole, and how the robot says it too.
        own = getattr(o, "label", "")
        label = f"the {own}" if own else " ".join(["the", *said, o.kind])
        affords = tuple(_tool_action(use) for use in getattr(o, "affords", ()))
        out.append(Entity(
            o.name, o.kind, getattr(o, "type", "object"), (own.lower(),) if own else (), descriptors, label,
            affords=affords, synonyms=synonyms.get(o.kind, ()),
        ))
    return out


def meal_entities(spec: WorldSpec) -> list[Entity]:
    """Meals are goal states named by number: "meal number two" is its foods on the plate."""
    return [meal_entity(small_number(m.number), m.foods) for m in getattr(spec, "meals", ())]


def meal_entity(number_word: str, foods: tuple[str, ...]) -> Entity:
    return Entity(f"meal_{number_word}", "meal", "meal", (number_word,), (), f"meal number {number_word}", foods)


def _tool_action(verb: str) -> str:
    """The action of a tool use as the world file names it in `affords` ("hit" -> "hitWith")."""
    use = tool_use_by_verb(verb)
    return use.action if use is not None else f"{verb}With"  # none of the catalog's: the world file says so


def locations(facts: frozenset[tuple[str, ...]]) -> dict[str, str]:
    """Object -> the place it is on, read from the facts."""
    return {f[1]: f[2] for f in facts if f[0] == "on" and len(f) == 3}


def objects_by_type(spec: WorldSpec) -> dict[str, list[str]]:
    """Planner types: what each action parameter may be bound to."""
    return {
        "place": [p.name for p in spec.places],
        "object": [o.name for o in spec.objects],
        "tool": [o.name for o in spec.objects if o.type == "tool"],
        "workpiece": [o.name for o in spec.objects if o.type in ("workpiece", "object")],
    }


# Predicate -> arity of the facts sim2d reads off the physics (documented in transcripts/README.md).
FACT_VOCABULARY = {"at": 2, "on": 2, "holding": 2, "handempty": 1, "arm-up": 1, "cell": 3,
                   **{use.past: 2 for use in TOOL_USES}, "facing": 2, "on-floor": 1, "near": 2,
                   "at-arm": 1, "stocked": 1, "empty": 1, "room": 2,
                   "served": 1, "served-on": 2, "stock": 2}


def belt_of(spec: WorldSpec) -> Belt | None:
    """The plate a belt brings, for planning: how much it holds and where each food comes from."""
    plate = next((p.name for p in spec.places if p.carried), None)
    if plate is None or spec.conveyor is None:
        return None
    return Belt(plate, spec.conveyor.holds, tuple((o.name, o.on) for o in spec.objects if o.on))


def doorways(spec: WorldSpec) -> dict[str, str]:
    """Each room with one doorway in its walls, and each place standing in it, to that doorway: "the kitchen
    doorway" is the way into the kitchen and to the kitchen table (a hallway with several has none)."""
    ways = [p for p in spec.places if p.kind == "doorway"]
    out: dict[str, str] = {}
    for room in (p for p in spec.places if p.area is not None):
        x0, y0, x1, y1 = room.area
        walls = [d for d in ways if x0 - _WALL <= d.x <= x1 + _WALL and y0 - _WALL <= d.y <= y1 + _WALL]
        if len(walls) != 1:
            continue
        out[room.name] = walls[0].name
        for place in spec.places:
            if place.area is None and place.kind != "doorway" and room.around(place.x, place.y):
                out[place.name] = walls[0].name
    return out


_WALL = 0.05  # metres: a doorway stands in a room's wall, on the edge of its area


def others(spec: WorldSpec) -> dict[str, str]:
    """Each place of a kind the world has two of, to the other: "the other desk"."""
    kinds: dict[str, list[str]] = {}
    for p in spec.places:
        kinds.setdefault(p.kind, []).append(p.name)
    return {a: b for pair in kinds.values() if len(pair) == 2 for a, b in (pair, pair[::-1])}


def rooms(spec: WorldSpec) -> dict[str, str]:
    """Each place standing in a room (not its doorway), to that room: the kitchen table is in the kitchen."""
    return {p.name: room.name for room in spec.places if room.area is not None for p in spec.places
            if p.area is None and p.kind != "doorway" and room.around(p.x, p.y)}


def relations(spec: WorldSpec) -> MappingProxyType:
    """How the world's places relate to a thing, one table per relation (a taught script's ties read them):
    a place's doorway and other; (read, not tied) the room a place stands in, the kind of each place, and each
    room with one doorway to that doorway, its way out ("leave the room")."""
    ways = doorways(spec)
    return MappingProxyType({"doorway": MappingProxyType(ways), "other": MappingProxyType(others(spec)),
                             "room": MappingProxyType(rooms(spec)),
                             "kind": MappingProxyType({p.name: p.kind for p in spec.places}),
                             "way_out": MappingProxyType({p.name: ways[p.name] for p in spec.places
                                                          if p.area is not None and p.name in ways})})
