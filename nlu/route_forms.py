"""Routes said as commanders say them, said again in the grammar's words before the line is parsed (worlds steered
by distance, angle and compass): going on until a place ("keep going until the lab doorway", "drive forward till
you reach the exit sign") is going to it; doors counted down the hall ("go two doors down") is going to that
doorway in order; passing some and stopping at one ("go past the first doorway and stop at the second") is going
to the one stopped at. Which doorway that is, is the robot's pose's business (planner/by_relation.py)."""
from __future__ import annotations

import re

_COUNTS = {"one": 1, "1": 1, "a": 1, "two": 2, "2": 2, "three": 3, "3": 3, "four": 4, "4": 4, "five": 5, "5": 5}
_NTH = {1: "first", 2: "second", 3: "third", 4: "fourth", 5: "fifth"}
_ORDINALS = {"first": 1, "1st": 1, "second": 2, "2nd": 2, "third": 3, "3rd": 3, "fourth": 4, "4th": 4, "next": 0,
             "last": -1}
_OPEN = r"^(?:(?:ok|okay|now|so|right|alright|please|robot|hey|then|and|um|uh|just|go ahead and|can you|could you|" \
        r"would you|i want you to|i need you to)\s+)*"
_CLOSE = r"(?:\s+(?:please|now|then|for me|thanks|thank you|ok|okay))*$"
_MOVING = r"(?:keep|carry on|continue|go on|proceed|go|move|drive|head|roll|travel|walk|advance|push on)"
_MOVING_ON = rf"(?:{_MOVING}(?:\s+(?:going|driving|moving|heading|rolling|on|along|ahead|forward|forwards|straight|" \
             r"straight ahead|down the (?:hallway|hall|corridor)|along the (?:hallway|hall|corridor)))*)"
_UNTIL = r"(?:until|till|til|'til|untill|up until|up to|as far as)"
_REACH = r"(?:you(?:'re| are)? (?:reach|get to|hit|come to|arrive at|are at|at|see|find|pass)|you reach|you get to|" \
         r"reaching|getting to|you're at|you are at|you've reached|you have reached)"
_GO_UNTIL = re.compile(rf"{_OPEN}{_MOVING_ON}\s+{_UNTIL}\s+(?:{_REACH}\s+)?(?P<p>(?:the|that|a)\s+[a-z' ]+?){_CLOSE}")
_DOORS = r"(?:doors|doorways|door|doorway|rooms|room|openings|entrances)"
_DOORS_DOWN = re.compile(rf"{_OPEN}(?:go|move|drive|head|roll|walk|travel)\s+(?:(?:down|along)\s+)?"
                         rf"(?P<n>{'|'.join(_COUNTS)})\s+{_DOORS}\s+(?:down|along|further|on|up)"
                         r"(?:\s+the\s+(?:hallway|hall|corridor))?" + _CLOSE)
_DOWN_DOORS = re.compile(rf"{_OPEN}(?:go|move|drive|head|roll|walk|travel)\s+(?:down|along)\s+"
                         rf"(?P<n>{'|'.join(_COUNTS)})\s+{_DOORS}" + _CLOSE)
_PAST_STOP = re.compile(rf"{_OPEN}(?:(?:go|drive|move|head|roll|keep going|continue|carry on)\s+(?:on\s+)?)?"
                        rf"(?:past|by|pass|beyond)\s+the\s+(?P<a>{'|'.join(_ORDINALS)})\s+(?P<k>{_DOORS}|one)\s*,?\s+"
                        r"(?:and\s+)?(?:then\s+)?(?:,\s+)?(?:stop|halt|pull up|wait|park)\s+(?:at|by|in front of)\s+"
                        rf"the\s+(?P<b>{'|'.join(_ORDINALS)})(?:\s+(?:one|{_DOORS}))?(?:\s+one)?\s*,?" + _CLOSE)
_NOT_PLACES = ("i say", "i tell", "told", "further notice")


def plain_route(text: str, motion: bool) -> str | None:
    """`text` said in the grammar's words ("go to the lab doorway", "go to the second doorway"), or None when it
    holds none of these forms."""
    if not motion:
        return None
    line = " ".join(re.findall(r"[a-z0-9']+", text.lower().replace("’", "'")))
    m = _GO_UNTIL.match(line)
    if m and not any(w in m["p"] for w in _NOT_PLACES):
        return f"go to {m['p'].strip()}"
    m = _DOORS_DOWN.match(line) or _DOWN_DOORS.match(line)
    if m:
        return f"go to the {_NTH[_COUNTS[m['n']]]} doorway"
    m = _PAST_STOP.match(line)
    if m:
        passed, stop = _ORDINALS[m["a"]], _ORDINALS[m["b"]]
        stop = passed + 1 if stop == 0 and passed > 0 else stop  # "past the first, then stop at the next one"
        if stop == 0 or (0 < stop <= passed):
            return None
        return f"go to the {'last' if stop < 0 else _NTH.get(stop, 'last')} doorway"
    return None
