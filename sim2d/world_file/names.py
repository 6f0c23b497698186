"""The world-file sections about names: [[meal]], [synonyms], and objects' labels told apart from other words."""

from __future__ import annotations

import re
from dataclasses import replace
from typing import Any

from sim2d.catalog import OWN_WORDS, own_words_in

from .spec import MealSpec, ObjectSpec, PlaceSpec
from .table import Lines, Table, WorldError, as_written

_MEAL = {"name", "number", "foods"}


def read_meals(raws: list[Any], seen: dict[str, str], file: str, lines: Lines) -> tuple[MealSpec, ...]:
    """[[meal]] tables: a named, numbered set of foods (object names) to put on the plate."""
    objects = [n for n, what in seen.items() if what == "an object"]
    meals: list[MealSpec] = []
    for i, raw in enumerate(raws):
        t = Table(raw, f"meal #{i + 1}", file, lines, lines.header("meal", i))
        t.only(_MEAL)
        mname = t.named("meal", seen)
        number = t.get("number", int, desc="a whole number")
        if number <= 0:
            t.fail(f"{t.what}: 'number' must be positive, not {number!r}", "number")
        for m in meals:
            if m.number == number:
                t.fail(f"{t.what}: number {number} is already meal {m.name!r}", "number")
        foods = t.get("foods", list, desc="an array of object names")
        if not foods:
            t.fail(f"{t.what}: 'foods' must name at least one object", "foods")
        at = lines.key("foods", t.line)
        for food in foods:
            if not isinstance(food, str):
                t.fail(f"{t.what}: 'foods' must be an array of object names, not {as_written(foods)}", "foods")
            line = lines.value(food, at)  # the element's own line when the array spans several
            if food not in objects:
                known = ", ".join(objects) or "none"
                raise WorldError(f"{t.what} names unknown object {food!r} (known: {known})", file, line)
            if foods.count(food) > 1:
                raise WorldError(f"{t.what} names {food!r} twice", file, line)
        meals.append(MealSpec(mname, number, tuple(foods)))
    return tuple(meals)


_NOUN = re.compile(r"[a-z]+(?: [a-z]+)*")  # lowercase words, one space apart: "table", "work table"


_LABEL = re.compile(r"[A-Za-z]+(?: [A-Za-z]+)*")  # words of letters, one space apart: "seven up", "Energy Drink"


def refuse_own_words(name: str, t: Table, key: str, what: str = "label") -> None:
    """A name holding one of the robot's own words ("stop", "no", "wait", "actually") is read as steering the
    robot whenever it is said, so the thing it names could never be reached: refused at its line."""
    if (own := own_words_in(name)) is not None:
        t.fail(f"{t.what}: {what} {name!r} holds {own!r}, {OWN_WORDS[own]}: a person saying it would steer the "
               f"robot, not name this; choose other words", key)


def check_place_labels(places: list[PlaceSpec], tables: list[Table]) -> None:
    """Place labels and kinds are what a person says to send the robot there: none of the robot's own words."""
    for p, t in zip(places, tables):
        refuse_own_words(p.label, t, "label")
        refuse_own_words(p.kind, t, "kind", "kind")


def check_object_labels(places: list[PlaceSpec], objects: list[ObjectSpec], tables: list[Table]) -> None:
    """An object's label is a name said whole; it must be words, and tell that object apart: no other
    object's label, nor a word the world already uses for something else (a kind, colour, shape ...)."""
    words = world_words(places, [replace(o, label="") for o in objects])
    given: dict[str, str] = {}
    for o, t in zip(objects, tables):
        refuse_own_words(o.kind, t, "kind", "kind")
        if not o.label:
            continue
        refuse_own_words(o.label, t, "label")
        if not _LABEL.fullmatch(o.label):
            t.fail(f"{t.what}: label {o.label!r} must be words of letters, one space apart, e.g. \"seven up\"",
                   "label")
        said = o.label.lower()
        if said in given:
            t.fail(f"{t.what}: label {o.label!r} is already the label of {given[said]!r}", "label")
        if said in words:
            t.fail(f"{t.what}: label {o.label!r} is already {words[said]} in this world", "label")
        given[said] = o.name


def world_words(places: list[PlaceSpec], objects: list[ObjectSpec]) -> dict[str, str]:
    """Every word language already reads off this world's things -> what it is, for messages.
    Kinds first, so a word both a kind and a descriptor is reported as the kind."""
    words: dict[str, str] = {}
    for p in places:
        words.setdefault(p.kind, f"the kind of {p.name!r}")
    for o in objects:
        words.setdefault(o.kind, f"the kind of {o.name!r}")
    for p in places:
        for w in p.label.lower().split():
            if w != p.kind:
                words.setdefault(w, f"a word of the label of {p.name!r}")
    for o in objects:
        # the shape counts even when left at its default ("cube"): language reads it as a descriptor
        for what, word in (("colour", o.colour), ("shape", o.shape), ("size word", o.size_word)):
            if word:
                words.setdefault(word.lower(), f"the {what} of {o.name!r}")
        if o.label:
            words.setdefault(o.label.lower(), f"the label of {o.name!r}")
    return words


def read_synonyms(
    raw: Any, places: list[PlaceSpec], objects: list[ObjectSpec], file: str, lines: Lines,
) -> tuple[tuple[str, tuple[str, ...]], ...]:
    """[synonyms]: a kind noun -> other nouns people use for it, e.g. desk = ["table"]."""
    if raw is None:
        return ()
    t = Table(raw, "[synonyms]", file, lines, lines.header("synonyms", array=False))
    kinds = list(dict.fromkeys([p.kind for p in places] + [o.kind for o in objects]))
    words = world_words(places, objects)
    given: dict[str, str] = {}  # synonym -> the kind it was given for
    out: list[tuple[str, tuple[str, ...]]] = []
    for kind, nouns in t.data.items():
        if kind not in kinds:
            t.fail(f"[synonyms]: {kind!r} is not the kind of any place or object "
                   f"(kinds: {', '.join(kinds) or 'none'})", kind)
        if not isinstance(nouns, list) or not nouns:
            t.fail(f"[synonyms]: {kind!r} must be an array of other nouns for it, e.g. [\"table\"], "
                   f"not {as_written(nouns)}", kind)
        at = lines.key(kind, t.line)
        for j, noun in enumerate(nouns):
            if not isinstance(noun, str) or not _NOUN.fullmatch(noun):
                t.fail(f"[synonyms]: {kind!r} holds {as_written(noun)}, not a noun in lowercase words "
                       f"(e.g. \"table\")", kind)
            # the element's own line when the array spans several (a repeat's, not the first's)
            line = lines.value(noun, at, nouns[:j].count(noun))
            if (own := own_words_in(noun)) is not None:
                raise WorldError(f"[synonyms]: {kind!r} lists {noun!r}, which holds {own!r}, {OWN_WORDS[own]}: "
                                 f"a person saying it would steer the robot, not name this", file, line)
            if noun == kind:
                raise WorldError(f"[synonyms]: {kind!r} lists itself", file, line)
            if noun in given:
                again = "twice" if given[noun] == kind else f"already as a synonym of {given[noun]!r}"
                raise WorldError(f"[synonyms]: {kind!r} lists {noun!r} {again}", file, line)
            if noun in words:
                raise WorldError(f"[synonyms]: {kind!r} lists {noun!r}, which is already {words[noun]} "
                                 f"in this world", file, line)
            given[noun] = kind
        out.append((kind, tuple(nouns)))
    return tuple(out)


# -- a possible world: bodies apart, objects resting on something, the robot free, zones reachable --------
