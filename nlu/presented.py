"""A thing presented first, then acted on by a pronoun: "There's a wooden box in the lab, I think, could you go
over to it?", "See the green square? Grab it.", "Look, there's a plant in the kitchen. Head over to it." -- said
again as the act on the thing named ("could you go over to the wooden box in the lab"), in every world. The
presenting clause asks nothing by itself; the pronoun of the clause after it is what ties the two."""
from __future__ import annotations

import re

# How a thing is presented, after any opening filler ("look,", "so", "hey").
_OPENING = r"(?:(?:look|hey|ok|okay|so|um|uh|well|right|oh|now)[\s,]+)*"
_PRESENTS = r"(?:there's|theres|there is|there are|you see|do you see|can you see|see|you'll see|you will see)"
# Said between the two clauses: a hedge, a tag, an agreement ("I think", "right?", "ok").
_BETWEEN = r"(?:\s+(?:i think|i guess|i believe|i reckon))?\s*(?:[,.;:?!]+|\s-+|\s—)\s*" \
           r"(?:(?:i think|i guess|i believe|right|ok|okay|yeah|so|and|now|well|then)[\s,.?!]+)*"
_LINE = re.compile(rf"^{_OPENING}{_PRESENTS}\s+(?P<np>(?:a|an|the|that|this|some)\s+[^,.;:?!—]+?){_BETWEEN}"
                   r"(?P<rest>[a-z].*)$")
# The pronoun that picks the thing up again: "it", "that one", "that"; "there" after a verb of going.
_PRONOUN = re.compile(r"\b(?:it|that one|this one|that|(?<=\bto\s)there)\b|"
                      r"\b(?P<go>go|head|drive|move|walk|get|come|roll|pop)\s+(?P<way>(?:over|up|down|back|on)\s+)?"
                      r"there\b")


def presented_then_said(text: str) -> str | None:
    """The line with the thing it presents put in place of the pronoun that follows; None when it is no such line."""
    line = text.strip().lower().replace("’", "'")
    m = _LINE.match(line)
    if m is None:
        return None
    thing = "the " + m["np"].split(None, 1)[1]
    rest = m["rest"]
    p = _PRONOUN.search(rest)
    if p is None:
        return None
    instead = f"{p['go']} {p['way'] or ''}to {thing}" if p["go"] else thing
    before, after = rest[:p.start()], rest[p.end():]
    particle = re.match(r"\s+(up|down|out|off|back|away)\b", after)
    if particle and not p["go"]:  # "pick it up": pick up the red block
        before, after = f"{before}{particle[1]} ", after[particle.end():]
    return before + re.sub(r"\s+", " ", instead) + after
