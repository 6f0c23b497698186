"""Answers about the service, read off the belt's facts: which plate is at the arm, what each plate carried on
held and which meal that was (by the meals the robot knows now, taught ones too), what the bins still hold."""
from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence

from nlu import topics as T
from planner.belt import on_plate, plate_number
from planner.dialogue import Scene
from planner.strips import Fact
from planner.undo_words import be, listed
from sim2d.catalog import small_number

Name = Callable[[str], str]


def service_answer(topic: T.Served | T.AtArm | T.Stock, scene: Scene) -> str:
    """The answer to a question about the service (nlu/service_questions.py)."""
    at, name = scene.at, _namer(scene.labels)
    facts, plate = at.facts, at.plate or "plate"
    plates = carried_on(facts)
    k = plate_number(facts) or 1
    here = on_plate(facts, plate)
    match topic:
        case T.Stock(food=food, empty=empty):
            said = _stock(facts, at.homes, food, name)
            return f"{'Yes' if said.endswith(' empty.') else 'No'}, {said[:1].lower()}{said[1:]}" if empty and food else said
        case T.AtArm(count=count):
            gone = f"{_number(len(plates))} {'has' if len(plates) == 1 else 'have'} gone on" if plates else "none has gone on yet"
            holding = f", with {_what(tuple(here), at.meals, name)}" if here else ", empty"
            lead = f"The belt brings a new plate for each meal: {gone}, and " if count else ""
            return _cap(f"{lead}plate {k} is at the arm{holding}.")
        case T.Served(plate=int() as n):
            n = n or len(plates)
            if n in plates:
                return f"Plate {n} carried {_what(plates[n], at.meals, name)}."
            if n == k:
                return f"Plate {n} is at the arm, with {_what(tuple(here), at.meals, name)}." if here else \
                    f"Plate {n} is at the arm, empty."
            return f"No plate {n} has been served; plate {k} is at the arm."
        case T.Served(meal=str() as meal):
            went = [n for n, foods in plates.items() if _meal_of(foods, at.meals) == meal]
            if went:
                return f"Yes, {name(meal)} went out on plate {listed([str(n) for n in went])}."
            if here and _meal_of(tuple(here), at.meals) == meal:
                return f"Yes, {name(meal)} is on the plate at the arm (plate {k})."
            return f"No, I have not served {name(meal)} yet."
        case T.Served():
            return _served(plates, tuple(here), k, at.meals, name)


def carried_on(facts: frozenset[Fact]) -> dict[int, tuple[str, ...]]:
    """Plate number -> the foods it carried on, plate 1 first."""
    out: dict[int, list[str]] = {}
    for f in sorted(facts):
        if f[0] == "served-on":
            out.setdefault(int(f[2].rsplit("_", 1)[1]), []).append(f[1])
    return {n: tuple(v) for n, v in sorted(out.items())}


def _meal_of(foods: Sequence[str], meals: Mapping[str, Sequence[str]]) -> str | None:
    return next((m for m, parts in meals.items() if sorted(parts) == sorted(foods)), None)


def _what(foods: Sequence[str], meals: Mapping[str, Sequence[str]], name: Name) -> str:
    """'meal number two (the peanut butter, ...)', or the foods alone when they make no meal known."""
    if not foods:
        return "nothing"
    meal = _meal_of(foods, meals)
    if meal is not None:  # in the meal's own order
        foods = sorted(foods, key=lambda f: list(meals[meal]).index(f))
    things = listed([name(f) for f in foods])
    return f"{name(meal)} ({things})" if meal is not None else things


def _served(plates: Mapping[int, Sequence[str]], here: tuple[str, ...], k: int,
            meals: Mapping[str, Sequence[str]], name: Name) -> str:
    said = [f"plate {n}, {_what(foods, meals, name)}" for n, foods in plates.items()]
    done = f"I have served {_number(len(plates))} plate{'s' if len(plates) != 1 else ''}: {'; '.join(said)}." \
        if plates else "I have not served a plate yet."
    if here:
        return f"{done} On plate {k}, at the arm: {_what(here, meals, name)}."
    return done


def _stock(facts: frozenset[Fact], homes: Mapping[str, str], food: str | None, name: Name) -> str:
    """'Every bin has 3 left, but the grapes bin has 1 and the milk bin is empty.'"""
    held = {f[1]: int(f[2][1:]) for f in facts if f[0] == "stock"}
    if food is not None:
        bin_ = homes.get(food)
        if bin_ not in held:
            return f"I don't keep count of {name(food)}."
        n = held[bin_]
        return f"{_cap(be(name(bin_)))} empty." if not n else f"{_cap(name(bin_))} has {_number(n)} left."
    if not held:
        return "There are no bins here."
    counts = sorted(held.values())
    usual = max(set(counts), key=counts.count)
    odd = [f"{name(b)} is empty" if not n else f"{name(b)} has {_number(n)}"
           for b, n in sorted(held.items(), key=lambda x: (x[1], x[0])) if n != usual]
    lead = f"Every bin has {_number(usual)} left" if usual else "Every bin is empty"
    return f"{lead}, but {listed(odd)}." if odd else f"{lead}."


def _number(n: int) -> str:
    return small_number(n) if n else "none"


def _namer(labels: Mapping[str, str]) -> Name:
    return lambda symbol: labels.get(symbol, symbol.replace("_", " "))


def _cap(text: str) -> str:
    return text[:1].upper() + text[1:]
