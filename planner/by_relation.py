"""Places picked by how they lie from the robot: "go through the doorway on your left", "take the second door on
the right", "the nearest doorway", "the one by the exit sign", read from the robot's pose when they are said; and
corrected like any slot ("No, on your right.", "Negative, the second one.", "the other door"), read from the pose
the robot had when the place corrected was picked. The line is said again with the place's name, so it is taken,
done and corrected like any; the robot says which place it took ("I took that as the kitchen doorway, on my left")."""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

from nlu import words as W
from nlu.lexicon import Lexicon
from nlu.understand import understand
from nlu.commander_words import everyday_said
from nlu.route_forms import plain_route
from nlu.presented import presented_then_said
from nlu.relation_words import DOOR_WORDS, FLIP, ROOM_NOUNS, Relation, Said, bare, find, words_of
from planner.dialogue import Command, Conversation, Related, Rehear, Reply, Scene
from planner.facing import said_as_facing
from planner.pose_ahead import pose_when_done

_ABEAM = 0.5  # metres: a place this far behind the robot's middle still counts as beside it
_SIDEWAYS = 0.25  # metres off the line ahead: nearer than this, a place is ahead, on neither side
# Verbs that, said of a doorway, mean going through it ("take the second door", "enter the door on your left").
_THROUGH_VERBS = ("take", "enter", "use", "try", "turn into", "pull into", "duck into", "go into", "go in", "head into",
                  "head in", "pop into", "step into", "go in through", "hang a", "pass through", "into")
_LEAD = frozenset((*W.EDITING_TERMS, *W.EVERYDAY_EDITING_TERMS, *W.FILLERS, "no", "negative", "nope", "correction",
                   "sorry", "wait", "actually", "instead", "i", "mean", "meant", "not", "that", "one", "please", "oh",
                   "oops", "make", "it", "try", "go", "for", "the", ",", ".", "!", "?"))
_NEXT = ("now", "then", "next", "and", "ok", "okay", "so", "right", ",")  # a place said with no verb after these: go
_EDIT_WORDS = ("no", "negative", "nope", "correction", "sorry", "wait", "actually", "oops")


@dataclass(frozen=True)
class _Place:
    symbol: str
    x: float
    y: float


def _kinds(lexicon: Lexicon) -> frozenset[str]:
    return frozenset(k for e in lexicon.entities if e.sem_type == "location" for k in (e.kind, *e.synonyms))


def _kind_nouns(words: list[str], lexicon: Lexicon) -> list[str]:
    """The words with each other noun of several words for a place's kind said as the kind ("the wooden box in the
    lab": the crate in the lab), so that a relation finds its noun."""
    nouns = {tuple(n.split()): e.kind for e in lexicon.entities if e.sem_type == "location" for n in e.synonyms
             if " " in n}
    out, i = [], 0
    while i < len(words):
        n = next((len(k) for k in sorted(nouns, key=len, reverse=True) if tuple(words[i:i + len(k)]) == k), 0)
        out.append(nouns[tuple(words[i:i + n])] if n else words[i])
        i += n or 1
    return out


def _candidates(kind: str, scene: Scene, lexicon: Lexicon) -> list[_Place]:
    """The places of the kind said, each where it is met: a room by its doorway, the rest where they stand."""
    spots = {s.name: (s.x, s.y) for s in scene.spots}
    rooms = scene.at.relations.get("way_out", {})
    if kind in ROOM_NOUNS:
        return [_Place(r, *spots[d]) for r, d in rooms.items() if d in spots]
    kinds = ("doorway", "door") if kind in DOOR_WORDS and kind != "doorway" else \
        ("doorway",) if kind == "doorway" else (kind,)
    found = [_Place(e.symbol, *spots[e.symbol]) for e in lexicon.entities
             if e.sem_type == "location" and e.symbol in spots and (e.kind in kinds or kind in e.synonyms)]
    here = next((f[2] for f in scene.at.facts if f[:2] == ("in", "robot")), None)
    if here in rooms:  # in a room with one way out, what lies beyond its walls is neither ahead nor on a side
        inside = scene.at.relations.get("doorway", {})
        return [p for p in found if p.symbol == rooms[here] or inside.get(p.symbol) == rooms[here]]
    return found


def _anchor(words: str, scene: Scene, lexicon: Lexicon) -> tuple[float, float] | None:
    """Where the place a relation is by stands ("the exit sign", "the cone")."""
    spots = {s.name: (s.x, s.y) for s in scene.spots}
    said = words.split()
    named = [(e, scene.labels.get(e.symbol, e.label).lower().removeprefix("the ").split())
             for e in lexicon.entities if e.symbol in spots]
    for fits in (lambda e, label: said == label, lambda e, label: said == label[-len(said):],
                 lambda e, label: " ".join(said) in (e.kind, *e.synonyms)):  # the whole name first, then its kind
        found = [e for e, label in named if fits(e, label)]
        if found:
            return spots[found[0].symbol]
    return None


def ordered(relation: Relation, pose: tuple[float, float, float], places: list[_Place],
            anchor: tuple[float, float] | None = None, exclude: str | None = None) -> list[str]:
    """The places that fit the relation, in the order "first", "second" count them from the robot at `pose`."""
    x0, y0, heading = pose
    a = math.radians(heading)
    seen = []
    for p in places:
        dx, dy = p.x - x0, p.y - y0
        ahead, left = dx * math.cos(a) + dy * math.sin(a), -dx * math.sin(a) + dy * math.cos(a)
        seen.append((p.symbol, ahead, left, math.hypot(dx, dy)))
    side = relation.side
    fits = {
        "left": lambda f, l: l > _SIDEWAYS and f > -_ABEAM, "right": lambda f, l: l < -_SIDEWAYS and f > -_ABEAM,
        "ahead": lambda f, l: f > _ABEAM, "behind": lambda f, l: f < -_ABEAM,
        # by a place or in a room, and no order: wherever it stands, even behind
        None: (lambda f, l: True) if relation.order is None and (relation.anchor or relation.room) else
        lambda f, l: f > (_ABEAM if relation.order == 1 else -_ABEAM),
    }[side]
    kept = [s for s in seen if s[0] != exclude and fits(s[1], s[2])]
    behind = not kept and side in ("left", "right")
    if behind:  # nothing beside or ahead on that side: on that side behind it, nearest first
        kept = [s for s in seen if s[0] != exclude and (s[2] > _SIDEWAYS) == (side == "left") and abs(s[2]) > _SIDEWAYS]
    if relation.nearest or relation.furthest or behind or (side is None and relation.order is None):
        kept.sort(key=lambda s: s[3], reverse=relation.furthest)
    else:
        kept.sort(key=lambda s: -s[1] if side == "behind" else s[1])
    if anchor is not None and relation.way != "by":  # "past the cone", "before the exit sign": along the heading
        mark = (anchor[0] - x0) * math.cos(a) + (anchor[1] - y0) * math.sin(a)
        past = relation.way == "past"
        kept = [s for s in kept if s[1] > -_ABEAM and (s[1] > mark if past else s[1] < mark)]
        kept.sort(key=lambda s: s[1] if past or relation.order else -s[1])  # "just before it": the nearest it
    elif anchor is not None and not relation.order:
        spot = {p.symbol: (p.x, p.y) for p in places}
        kept.sort(key=lambda s: math.hypot(spot[s[0]][0] - anchor[0], spot[s[0]][1] - anchor[1]))
    return [s[0] for s in kept]


def in_room(relation: Relation, places: list[_Place], scene: Scene, lexicon: Lexicon) -> list[_Place] | Reply | None:
    """The places that stand in the room the relation names ("the calendar in the lab"), its doorway with them;
    None when the word names no room (the reference is not this one's business); said so when none stands there,
    with the room each of that kind is in."""
    rooms = {**{r: r for r in scene.at.relations.get("way_out", {})},
             **{r: r for r in scene.at.relations.get("room", {}).values()}}
    named = [e.symbol for e in lexicon.entities if e.symbol in rooms and relation.room in (
        e.kind, *e.synonyms, scene.labels.get(e.symbol, e.label).lower().removeprefix("the "))]
    if len(named) != 1:
        return None
    room, stands = named[0], scene.at.relations.get("room", {})
    door = scene.at.relations.get("way_out", {}).get(room)
    inside = [p for p in places if stands.get(p.symbol) == room or p.symbol == door]
    if inside:
        return inside
    noun = relation.kind or "doorway"
    elsewhere = sorted({scene.labels.get(stands[p.symbol], stands[p.symbol]) for p in places if p.symbol in stands})
    said = f"I don't see {'an' if noun[0] in 'aeiou' else 'a'} {noun} in {scene.labels.get(room, room)}."
    if len(places) == 1 and elsewhere:
        said += f" {scene.labels.get(places[0].symbol, places[0].symbol).capitalize()} is in {elsewhere[0]}."
    elif elsewhere:
        said += f" There {'is one' if len(elsewhere) == 1 else 'are some'} in {' and '.join(elsewhere)}."
    return Reply(said)


def _described(relation: Relation, anchor: str | None) -> str:
    """How the robot says where the place it took lies: "on my left", "the second on my right", "the nearest"."""
    where = {"left": "on my left", "right": "on my right", "ahead": "ahead of me", "behind": "behind me"}
    nth = {1: "the first", 2: "the second", 3: "the third", 4: "the fourth", 5: "the fifth", -1: "the last"}
    first = "the next one" if relation.order == 1 and relation.side is None else ""
    parts = ["the nearest" if relation.nearest else "the furthest" if relation.furthest else
             nth.get(relation.order or 0, "") if relation.order not in (None, 1) else first,
             where.get(relation.side or "", ""), f"{relation.way} the {anchor}" if anchor else "",
             f"in the {relation.room}" if relation.room else ""]
    return " ".join(p for p in parts if p) or "the other one"


def _chosen(relation: Relation, pose: tuple[float, float, float], scene: Scene, lexicon: Lexicon,
            exclude: str | None) -> str | Reply | None:
    places = _candidates(relation.kind or "doorway", scene, lexicon)
    if relation.room is not None:  # "the table in the kitchen": only what stands in that room
        inside = in_room(relation, places, scene, lexicon)
        if inside is None or isinstance(inside, Reply):
            return inside
        places = inside
    anchor = _anchor(relation.anchor, scene, lexicon) if relation.anchor else None
    if relation.anchor and anchor is None:
        return None  # "the potted plant by the window": no place of the world, so no relation it picks by
    order = ordered(relation, pose, places, anchor, exclude if relation.other else None)
    if relation.other and not order and relation.side in ("left", "right"):  # no other on that side: the other side
        flipped = Relation(relation.kind, "right" if relation.side == "left" else "left")
        order = ordered(flipped, pose, places, anchor)
    n = relation.order or 1
    index = -1 if n < 0 else n - 1
    if not order or index >= len(order):
        noun = relation.kind or "doorway"
        where = _described(replace(relation, order=None, nearest=False, furthest=False), relation.anchor)
        where = "" if where == "the other one" else f" {where}"
        if not order and relation.way != "by" and noun not in (*DOOR_WORDS, *ROOM_NOUNS):
            # "the plant past the kitchen doorway": no landmark lies past it along the heading, so the one by it
            return _chosen(replace(relation, way="by"), pose, scene, lexicon, exclude)
        if not order:
            return Reply(f"I don't see {'an' if noun[0] in 'aeiou' else 'a'} {noun}{where}.")
        return Reply(f"I see only {len(order)} {noun}{'' if len(order) == 1 else 's'}{where}.")
    return order[index]


def _via(words: list[str], said: Said, kind: str | None) -> list[str]:
    """The words before the place, its verb said as going through it when it is a doorway taken or entered."""
    before = words[:said.start]
    for verb in sorted(_THROUGH_VERBS, key=lambda v: -len(v.split())):
        n = len(verb.split())
        if before[-n:] == verb.split():
            go = "go to" if kind in ROOM_NOUNS else "go through"
            return [*before[:-n], *go.split()]
    return before


def _name_dropped(before: list[str], label: str, synonyms: tuple[str, ...] = ()) -> list[str]:
    """The words before the kind noun without the rest of the place's name ("the filing" of "the filing cabinet
    in the lab", "the stack of" of "the stack of boxes"): the place is said again whole."""
    name = label.lower().split()
    i = len(before)
    for other in (s.split()[:-1] for s in synonyms):
        if other and before[-len(other):] == other:
            i = len(before) - len(other)
            break
    while i > 0 and before[i - 1] in name[:-1]:
        i -= 1
    if i < len(before) and i > 0 and before[i - 1] in ("the", "a", "an", "that", "this", "your"):
        i -= 1
    return before[:i]


def _joined(words: list[str]) -> str:
    return " ".join(words).replace(" ,", ",").replace(" .", ".").replace(" ?", "?").replace(" !", "!")


def said_by_relation(text: str, scene: Scene, talk: Conversation, lexicon: Lexicon) -> tuple[Command, ...] | None:
    """The line said again with the place its relational reference picks (and which it took), or None when it
    has none; a correction of a place so picked ("No, on your right.") as that place instead."""
    if not lexicon.motion:
        return None
    text = presented_then_said(text) or text  # "there's a doorway on your left, go to it"
    text = everyday_said(text, True) or text  # "enter in the lounge", "other way, other way"
    words = _kind_nouns(words_of(plain_route(text, True) or text), lexicon)  # "go two doors down": the second doorway
    pose = (scene.at.pose[0], scene.at.pose[1], math.degrees(scene.at.pose[2]) % 360)
    memo = talk.related if talk.related is not None and _still_meant(talk.related, talk) else _named(talk, scene,
                                                                                                      lexicon)
    found = find(words, _kinds(lexicon), fragment=memo is not None)
    relation, kept = (found.relation, found) if found is not None else (None, None)
    named = memo is not None and memo is not talk.related  # a doorway named, not picked by relation
    if relation is None and memo is not None and not named:  # "go ahead" is no correction of a doorway named
        rest = [w for w in words if w not in _LEAD or w in ("left", "right")]
        lead_end = next((i for i, w in enumerate(words) if w not in _LEAD), len(words))
        relation = bare(words[lead_end:]) if rest else None
        kept = Said(relation, lead_end, len(words)) if relation is not None else None
    if relation is None or kept is None:
        return None
    correcting = memo is not None and (relation.kind is None or any(w in _EDIT_WORDS for w in words[:kept.start])
                                       or relation.other)
    if relation.other and memo is None:
        return None  # "the other sofa" with nothing picked by relation before: the reference's own business
    after = False
    if correcting and memo is not None:
        span = words[kept.start:kept.end]  # "no, the next one", "the one after it": past it
        after = ("next" in span or any(w in ("after", "past", "beyond") for w in span)) and relation.side is None
        across = relation.side == FLIP  # "the other side": the one across from the place picked, nearest it
        relation, pose = memo.relation.instead(relation), memo.pose
        relation = replace(relation, other=True, order=None) if after else relation
        if across:
            relation = replace(relation, anchor=scene.labels.get(memo.chosen, memo.chosen).removeprefix("the "))
    else:
        spots = {sp.name: (sp.x, sp.y) for sp in scene.spots}
        names = {scene.labels.get(e.symbol, e.label).lower().removeprefix("the "): spots[e.symbol]
                 for e in lexicon.entities if e.symbol in spots}
        pose = pose_after(words[:kept.start], pose_when_done(scene, talk), names)  # after what is under way
    chosen = _chosen(relation, pose, scene, lexicon, memo.chosen if memo is not None else None)
    if chosen is None:
        return None
    if isinstance(chosen, Reply):
        return (chosen,)
    label = scene.labels.get(chosen, chosen)
    synonyms = next((e.synonyms for e in lexicon.entities if e.symbol == chosen), ())
    before = _name_dropped(_via(words, kept, relation.kind), label, synonyms)
    if not correcting and all(w in _NEXT for w in before):  # "Now the doorway behind you.": going there next
        before = [*before, "go", "to"]
    if correcting and not any(w not in _LEAD for w in before):
        said = _joined([*(w for w in before if w in _EDIT_WORDS or w == ",")] or ["no", ","]) + f" {label}."
        said = said if said.split()[0] in _EDIT_WORDS else f"no, {label}."
    else:
        said = _joined([*before, *label.split(), *words[kept.end:]])
    remark = f"(I took that as {label}, {'the next one' if after else _described(relation, relation.anchor)}.)"
    if not correcting and understand(said, lexicon).problem is not None and said_as_facing(said, scene, lexicon) is None:
        return (Rehear(said),)  # the rest of the line is not understood: its reply says so, with no word of the place
    return (Related(relation, pose, chosen), Rehear(said), Reply(remark))


_TURNS = {"around": 180.0, "round": 180.0, "left": 90.0, "right": -90.0}


def pose_after(before: list[str], pose: tuple[float, float, float], places: dict[str, tuple[float, float]]
               ) -> tuple[float, float, float]:
    """Where the robot will stand, and face, once the steps said before the reference in the same line are done
    ("turn around, then go through the doorway on your left"): turns turn it, a place gone to moves it there,
    facing the way it went. `places`: each place's words ("kitchen doorway") to where it is."""
    x, y, heading = pose
    text = " ".join(w for w in before if w.isalnum() or "'" in w)
    for clause in text.replace(" and then ", " then ").replace(" and ", " then ").split(" then "):
        said = clause.split()
        turn = next((said[i + 1] for i, w in enumerate(said[:-1]) if w in ("turn", "spin", "rotate")
                     and said[i + 1] in _TURNS), None)
        if turn is not None:
            heading = (heading + _TURNS[turn] * (2 if "twice" in said else 1)) % 360
            continue
        place = next((xy for name, xy in sorted(places.items(), key=lambda p: -len(p[0])) if f" {name}" in f" {clause}"
                      and ("go" in said or "head" in said)), None)
        if place is not None and math.hypot(place[0] - x, place[1] - y) > 0.1:
            heading = math.degrees(math.atan2(place[1] - y, place[0] - x)) % 360
            x, y = place
    return x, y, heading


def _named(talk: Conversation, scene: Scene, lexicon: Lexicon) -> Related | None:
    """The doorway the last task goes to, named ("go to the kitchen doorway"), as if picked from where the robot
    stands now: what "no, the next one" and "the other door" correct."""
    doors = {e.symbol for e in lexicon.entities if e.kind == "doorway"}
    said = [a.symbol for a in talk.parts[-1].said.args if a.symbol in doors] if talk.parts else []
    if len(said) != 1:
        return None
    pose = (scene.at.pose[0], scene.at.pose[1], math.degrees(scene.at.pose[2]) % 360)
    return Related(Relation("doorway"), pose, said[0])


def _still_meant(memo: Related, talk: Conversation) -> bool:
    """Whether the place picked by relation is still what the last task is about (a correction may reach it)."""
    return bool(talk.parts) and any(a.symbol == memo.chosen for p in talk.parts for a in p.said.args)
