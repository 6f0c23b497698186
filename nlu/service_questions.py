"""Questions about the service, in a world with a belt and meals: what was served and on which plate ("what have
you served?", "which meals are done?", "is meal one ready?", "what was on the first plate?"), which plate is at the
arm ("how many plates are left?"), and what the bins still hold ("what's left in the bins?", "any milk left?").
Read before the general questions (nlu/questions.py), whose cues ("meal", "what ... on") would take them."""
from __future__ import annotations

import re

from nlu import topics as T
from nlu.lexicon import Lexicon
from nlu.questions import expanded
from nlu.semantics import Question
from sim2d.catalog import SMALL_NUMBERS

_ORDINALS = {"first": 1, "second": 2, "third": 3, "fourth": 4, "fifth": 5, "sixth": 6, "1st": 1, "2nd": 2, "3rd": 3,
             "last": 0, "previous": 0, "latest": 0}
# A question's shape: asked with a question word or an auxiliary first, or with "?" (checked on the text).
_ASKS = re.compile(r"^(?:(?:so|and|ok|okay|hey|um|robot|please|tell me|can you tell me|do you know|remind me)\s)*"
                   r"(?:what|which|how|have|has|did|is|are|was|were|any|anything|whats|wat|is there|are there)\b")
_DONE = r"(?:(?:did|have) (?:you|u|we) (?:\w+ )?(?:serve|deliver|make|plate|send out|finish|dish up|do)|served|delivered|dished up|dished out|sent out|sent off|sent on|gone out|went out|plated|made|done|finished" \
        r"|completed|complete|ready|out the door|carried on|gone)"
_SERVED = re.compile(rf"\b{_DONE}\b")
_PLATE_N = re.compile(r"\b(?:(?P<ord>" + "|".join(_ORDINALS) + r") (?:plate|dish)|(?:plate|dish) (?:number |no |#)?"
                      r"(?P<num>\d+|" + "|".join(SMALL_NUMBERS) + r"))\b")
_AT_ARM = re.compile(r"\b(?:which|what) (?:plate|dish)\b|\b(?:plate|dish) (?:is )?(?:at|by|under|in front of|near) "
                     r"(?:the |your |you )?(?:arm|station|you)\b|\bhow many (?:plates?|dishes)\b|\b(?:plates?|dishes) "
                     r"(?:are |is )?(?:left|remaining|gone|served|used|done|so far)\b")
_STOCK = re.compile(r"\b(?:left|remaining|remain|supply|supplies|stock|stocked|run out|ran out|running out|running low"
                    r"|out of|still (?:have|got))\b")
_BINS = re.compile(r"\b(?:bins?|containers?|food|foods|ingredients|stuff)\b")


def read_service_question(text: str, lexicon: Lexicon) -> Question | None:
    """The question `text` asks about the service, or None: only where there are meals and a plate."""
    if not any(e.sem_type == "meal" for e in lexicon.entities) or not any(e.kind == "plate" for e in lexicon.entities):
        return None
    said = expanded(text)
    if not (_ASKS.search(said) or text.rstrip().endswith("?")):
        return None
    topic = _topic(said, lexicon)
    return Question(topic) if topic is not None else None


def _topic(said: str, lexicon: Lexicon) -> T.Topic | None:
    food = _named(said, lexicon, "food")
    empty_bin = food is not None and re.search(r"\bbin (?:is |are )?(?:empty|out|bare)\b|\bempty\b.*\bbin\b", said)
    if (_STOCK.search(said) or empty_bin) and (food is not None or _BINS.search(said)) \
            and not re.search(r"\b(?:plates?|dishes)\b", said):
        return T.Stock(food, empty=bool(empty_bin) or bool(re.search(r"\b(?:out of|run out|ran out)\b", said)))
    if _AT_ARM.search(said) and not _SERVED_MEAL.search(said):
        return T.AtArm(count=bool(re.search(r"\bhow many\b|\bleft\b|\bremaining\b", said)))
    plate = _PLATE_N.search(said)
    if plate is not None:  # "what was on the first plate?", "what's on plate 1?"
        n = plate["num"]
        return T.Served(plate=_ORDINALS[plate["ord"]] if plate["ord"] else int(n) if n.isdigit() else SMALL_NUMBERS[n])
    if _SERVED.search(said) and not re.search(r"\b(?:doing|going to|will you|are you (?:making|serving))\b", said):
        meal = _named(said, lexicon, "meal")
        if meal is not None or re.search(r"\b(?:what|which|how many|meals|anything|so far|yet|plates)\b", said):
            return T.Served(meal=meal)
    return None


_SERVED_MEAL = re.compile(rf"\bmeal\b.*\b{_DONE}\b")


def _named(said: str, lexicon: Lexicon, sem_type: str) -> str | None:
    """The one meal (by its number: "meal two", "meal number 2") or food (by its kind) the words name."""
    for e in lexicon.entities:
        if e.sem_type != sem_type:
            continue
        if sem_type == "meal":
            number = e.names[0] if e.names else ""
            digit = str(SMALL_NUMBERS.get(number, ""))
            if re.search(rf"\bmeal (?:number |no |#)?(?:{re.escape(number)}|{digit or 'x^'})\b", said):
                return e.symbol
        elif re.search(rf"\b{re.escape(e.kind)}\b", said):
            return e.symbol
    return None
