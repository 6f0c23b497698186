"""Routes said as commanders say them, said again in the grammar's words before the line is parsed (worlds steered
by distance, angle and compass): going on until a place ("keep going until the lab doorway", "drive forward till
you reach the exit sign") is going to it; doors counted down the hall ("go two doors down") is going to that
doorway in order; passing some and stopping at one ("go past the first doorway and stop at the second") is going
to the one stopped at. Which doorway that is, is the robot's pose's business (planner/by_relation.py)."""
from __future__ import annotations

import re
from typing import Iterable

from nlu.lexicon import Entity
from sim2d.catalog import SMALL_NUMBERS

# doors counted: "a", one to five in words (sim2d/catalog.py's number words) or in digits
_COUNTS = {"a": 1, **{w: n for w, n in SMALL_NUMBERS.items() if n <= 5}, **{str(n): n for n in range(1, 6)}}
_NTH = {1: "first", 2: "second", 3: "third", 4: "fourth", 5: "fifth"}
_ORDINALS = {"first": 1, "1st": 1, "second": 2, "2nd": 2, "third": 3, "3rd": 3, "fourth": 4, "4th": 4, "next": 0,
             "last": -1}
_OPEN = r"^(?:(?:ok|okay|now|so|right|alright|please|robot|hey|then|and|um|uh|just|go ahead and|can you|could you|" \
        r"would you|i want you to|i need you to)\s+)*"
_CLOSE = r"(?:\s+(?:please|pls|now|then|for me|thanks|thank you|ok|okay|dear|mate|love|sir|ma'am|would you|will you))*$"
_MOVING = r"(?:keep|carry on|continue|go on|proceed|go|move|drive|head|roll|travel|walk|advance|push on)"
_MOVING_ON = rf"(?:{_MOVING}(?:\s+(?:going|goin|driving|drivin|moving|movin|heading|rolling|on|along|ahead|forward|" \
             r"forwards|straight|straight ahead|(?:down|along|up) the (?:hallway|hall|corridor)))*)"
_UNTIL = r"(?:until|till|til|'til|untill|up until|up to|as far as)"
_REACH = r"(?:(?:you|u)(?:'re| are)? (?:reach|get to|hit|come to|arrive at|are at|at|see|find|pass)|(?:you|u) reach|" \
         r"(?:you|u) get to|reaching|getting to|you're at|you are at|you've reached|you have reached)"
_GO_UNTIL = re.compile(rf"{_OPEN}{_MOVING_ON}\s+{_UNTIL}\s+(?:{_REACH}\s+)?(?P<p>(?:the|that|a)\s+[a-z' ]+?)"
                       r"(?:\s+(?:and|then|and then)\s+(?:stop|halt|wait|stop there))?" + _CLOSE)
_DOORS = r"(?:doors|doorways|door|doorway|rooms|room|openings|entrances)"
_HALL = r"(?:\s+the\s+(?:hallway|hall|corridor))?"
_N = "|".join(_COUNTS)
_DOORS_DOWN = re.compile(rf"{_OPEN}(?:go|move|drive|head|roll|walk|travel)\s+(?:(?:down|along){_HALL}\s+)?"
                         rf"(?P<n>{_N})\s+{_DOORS}(?:\s+(?:down|along|further|on|up){_HALL})?" + _CLOSE)
_SIDE_SAID = r"(?:\s+(?:on|to)\s+(?:the|your|ur)\s+(?P<s>left|right)(?:\s+side)?)?"
_PAST_STOP = re.compile(rf"{_OPEN}(?:(?:go|drive|move|head|roll|keep going|continue|carry on)\s+(?:on\s+)?)?"
                        rf"(?:past|by|pass|beyond)\s+the\s+(?P<a>{'|'.join(_ORDINALS)})\s+(?P<k>{_DOORS}|one)"
                        rf"{_SIDE_SAID}\s+(?:and\s+)?(?:then\s+)?(?:stop|halt|pull up|wait|park)\s+(?:at|by|in front of)\s+"
                        rf"the\s+(?P<b>{'|'.join(_ORDINALS)})(?:\s+(?:one|{_DOORS}))?(?:\s+one)?" + _CLOSE)
# "the second door down", "the next doorway along the hall": in order along the hall, the word "down" said
_NTH_DOWN = re.compile(rf"\b(?P<o>{'|'.join(_ORDINALS)})\s+(?P<k>door|doorway|room|entrance)\s+(?:down|along){_HALL}\b")
# "the far end of the hallway", "the other end of the hall": its end, the one the world has
_FAR_END = re.compile(r"\bthe\s+(?:far|other|opposite|very|furthest|farthest)\s+end\s+of\b")
_NOT_PLACES = ("i say", "i tell", "told", "further notice")


# "hang a right", "take a left", "hook a left": a turn that way (one "at the next door" is a doorway's, by relation)
_HANG = re.compile(r"\b(?:hang|take|make|hook|swing|do|pull|chuck|bang)\s+a\s+(?P<s>left|right|louie|lefty|righty)\b"
                   r"(?!\s+(?:at|into|in|through|onto)\b)")
_SIDE = {"left": "left", "louie": "left", "lefty": "left", "right": "right", "righty": "right"}


def plain_route(text: str, motion: bool, synonyms: dict[str, str] | None = None) -> str | None:
    """`text` said in the grammar's words ("go to the lab doorway", "go to the second doorway"), or None when it
    holds none of these forms. `synonyms`: each other noun for a kind the world has, to the kind ("hall":
    "hallway"), for "the end of the hall"."""
    if not motion:
        return None
    line = " ".join(re.findall(r"[a-z0-9']+", text.lower().replace("’", "'")))
    swapped = _HANG.sub(lambda m: f"turn {_SIDE[m['s']]}", line)
    swapped = _FAR_END.sub("the end of", _NTH_DOWN.sub(lambda m: f"{m['o']} {m['k']}", swapped))
    for noun, kind in sorted((synonyms or {}).items(), key=lambda p: -len(p[0])):  # "the end of the hall"
        if " door" in f" {noun}" or "entrance" in noun:  # "the office door", "the lab's door": its doorway
            swapped = re.sub(rf"\b{re.escape(noun)}\b(?!way)", kind, swapped)
        else:
            swapped = re.sub(rf"\bof the {re.escape(noun)}\b", f"of the {kind}", swapped)
    return _whole(swapped) or (swapped if swapped != line else None)


def nouns_of(entities: Iterable[Entity]) -> dict[str, str]:
    """Other nouns for a world's things, to the words it knows them by: each synonym to its kind ("hall":
    "hallway"), and a doorway's name said with "door" to its name ("office door": "office doorway") when no
    place is called that."""
    things = list(entities)
    labels = {e.label.lower().removeprefix("the ") for e in things if e.label}
    nouns = {n: e.kind for e in things for n in e.synonyms}
    for label in labels:
        if not label.endswith(" doorway"):
            continue
        room = label.removesuffix(" doorway")
        said = [f"{room} door", f"{room}'s doorway", f"{room}'s door", f"{room}'s entrance", f"{room} entrance",
                *(f"{d} {p} the {room}" for d in ("door", "doorway", "entrance") for p in ("of", "to", "into", "for"))]
        nouns.update({w: label for w in said if w not in labels})
    return nouns


def _whole(line: str) -> str | None:
    m = _GO_UNTIL.match(line)
    if m and not any(w in m["p"] for w in _NOT_PLACES):
        return f"go to {m['p'].strip()}"
    m = _DOORS_DOWN.match(line)
    if m:
        return f"go to the {_NTH[_COUNTS[m['n']]]} doorway"
    m = _PAST_STOP.match(line)
    if m:
        passed, stop = _ORDINALS[m["a"]], _ORDINALS[m["b"]]
        stop = passed + 1 if stop == 0 and passed > 0 else stop  # "past the first, then stop at the next one"
        if stop == 0 or (0 < stop <= passed):
            return None
        side = f" on your {m['s']}" if m["s"] else ""
        return f"go to the {'last' if stop < 0 else _NTH.get(stop, 'last')} doorway{side}"
    return None
