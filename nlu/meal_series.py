"""Several meals in one line, each on its own plate: "serve meals one and three", "deliver meal number one and meal
number three", "meal two twice", "make meal two three times", "serve meal one, then meal two". Read as a sequence
of deliveries (the planner puts each after the first on the next plate the belt brings); a line it does not read
whole is left to the grammar."""
from __future__ import annotations

import re
from typing import Callable

from nlu.context import Context
from nlu.lexicon import Lexicon
from nlu.semantics import Instruct, Instruction, Problem, Reading
from sim2d.catalog import SMALL_NUMBERS

Read = Callable[[str], Reading]

_VERB = r"(?:serve|deliver|make|prepare|cook|fix|do|plate|bring|get|give)"
_LEAD = r"(?:(?:please|pls|could you|can you|would you|will you|now|ok|okay|so|and|then|hey|yo|um|dear|just|i'd like" \
        r"|id like|i want|i need|we need|let's have|lets have|i'll have|ill have|can i get|could i get|can i have|could i" \
        r" have|may i have|can we get|can we have|we'll have|we will have|and then|also|next) )*"
_TIMES = {"twice": 2, "two times": 2, "2 times": 2, "thrice": 3, "three times": 3, "3 times": 3, "x2": 2, "x3": 3,
          "four times": 4, "4 times": 4}
_NUMBER = r"(?:\d+|" + "|".join(SMALL_NUMBERS) + r")"
_MEAL = rf"(?:the )?(?:meals?|meal number|meal no|meals number)? ?(?:number )?(?P<n{{k}}>{_NUMBER})"
_AND = r"(?:,? and then|,? then|,? and|,|,? plus|,? followed by|,? after that|,? and after that)"


def read_meal_series(text: str, lexicon: Lexicon, ctx: Context, read: Read) -> Reading | None:
    """The meals `text` asks for one after another, or None when it asks for fewer than two (one said "again" or
    "another meal two" counts: it is a new meal, not a correction of the last)."""
    if ctx.teaching or not any(e.sem_type == "meal" for e in lexicon.entities):
        return None
    said = " ".join(re.findall(r"[a-z0-9']+|,", text.lower().replace("’", "'"))).replace(" ,", ",")
    said = re.sub(r"(?:,? (?:please|pls|thanks|thank you|for me|love|dear|mate|hun|sir))+$", "", said)
    times = next((n for w, n in _TIMES.items() if said.endswith(" " + w)), 1)
    if times > 1:
        said = said[: -len(next(w for w in _TIMES if said.endswith(" " + w)))].rstrip(" ,")
    again = bool(re.search(r" (?:again|once more|one more time)$", said))
    said = re.sub(r" (?:again|once more|one more time)$", "", said)
    counted = re.fullmatch(rf"{_LEAD}(?:(?P<verb>{_VERB})(?: me| us)? )?(?P<k>two|three|four|2|3|4) (?:of )?meals? "
                           rf"(?:number )?(?P<n>{_NUMBER})s?", said)
    if counted is not None:  # "two meal threes"
        said, times = f"{counted['verb'] or 'serve'} meal {counted['n']}", SMALL_NUMBERS.get(counted["k"], 0) or int(counted["k"])
    m = re.fullmatch(rf"{_LEAD}(?:(?P<verb>{_VERB})(?: me| us)? )?(?P<another>(?:another|one more|a second|a third) )?"
                     rf"(?P<meals>.+)", said)
    if m is None:
        return None
    numbers = []
    for part in re.split(rf"\s*{_AND}\s+", m["meals"]):
        one = re.fullmatch(_MEAL.format(k=0), part.strip())
        if one is None:
            return None
        numbers.append(one["n0"])
    single = bool(m["verb"] and (again or m["another"])) or bool(m["another"] and re.search(r"\bmeal\b", m["meals"]))
    if len(numbers) * times < 2 and not single:
        return None
    if m["verb"] is None and len(numbers) * times < 2 and not m["another"]:
        return None
    steps: list[Instruction] = []
    for number in numbers:
        reading = read(f"serve meal {number}")
        if reading.problem is not None:
            return reading
        if reading.resolved is None or reading.resolved.action != "deliver":
            return None
        steps.append(reading.resolved)
    steps = steps * times
    out = Reading(said=text, utterance=Instruct(text=text, instruction=steps[0]), resolved=steps[0],
                  steps=steps if len(steps) > 1 else [])
    out.notes.append("meals one after another: " + ", ".join(map(str, steps)))
    return out


_ANOTHER = re.compile(rf"{_LEAD}(?:another(?: one| plate| serving| portion)?|one more(?: time| plate| serving| portion| of (?:those|them|that))?"
                      r"|(?:the )?same again|same thing again|(?:same|ditto) (?:for|on) the next (?:plate|one)|"
                      r"another (?:one|plate) (?:of|like) (?:that|those|it)|and another|make it two|once more)"
                      r"(?: please| pls| thanks| for me| love| dear| mate| hun| sir)*")
_NEXT = re.compile(rf"{_LEAD}(?:(?:{_VERB})(?: me| us)? )?(?:the )?next (?:meal|one on the menu|meal on the menu|one)"
                   r"(?: please| pls| for me)*")


def read_another(text: str, lexicon: Lexicon, ctx: Context, read: Read) -> Reading | None:
    """'another one', 'one more', 'same again' after a meal: that meal once more, on the next plate; 'serve the
    next meal': the meal after the last one served, by number. None when the last task was no meal."""
    last = ctx.last
    if ctx.teaching or last is None or last.action != "deliver" or not last.args:
        return None
    said = " ".join(re.findall(r"[a-z0-9']+", text.lower().replace("’", "'")))
    if _ANOTHER.fullmatch(said):
        ins = Instruction("deliver", last.args[:1], verb=last.verb, swaps=last.swaps)
        out = Reading(said=text, utterance=Instruct(text=text, instruction=ins), resolved=ins)
        out.notes.append(f"the same meal again: {ins}")
        return out
    if not _NEXT.fullmatch(said):
        return None
    meals = sorted((SMALL_NUMBERS.get(e.names[0], 0), e.names[0]) for e in lexicon.entities if e.sem_type == "meal" and e.names)
    now = next((n for n, w in meals if f"meal_{w}" == last.args[0].symbol), None)
    later = [w for n, w in meals if now is not None and n > now]
    if not later:
        return Reading(said=text, problem=Problem("That was the last meal I know. Which meal should I serve next?"))
    return read(f"serve meal {later[0]}")
