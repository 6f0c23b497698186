"""Everyday words a person steering a robot uses, said again in the words the grammar knows before anything else
reads the line (worlds steered by distance, angle and compass): a phrase said twice for urgency ("other way,
other way", "stop stop") once; "nvm, actually continue" as going on; "do a u-turn" as turning around; "a couple
of metres" as two; "look to your left" as turning that way; "forward one metre" as a drive; "go in the kitchen"
as going into it; "face to the south" as facing south; "find the couch" as going to it; "enter in the lounge" as
entering it. Each kind one table row."""
from __future__ import annotations

import re

# a number as said before a unit, a fraction and all ("2.5", "seven and a half", "six point five", "half a")
_NUMBERS = r"(?:(?:\d+(?:[.,]\d+)?|one|two|three|four|five|six|seven|eight|nine|ten|a|an)(?:\s+(?:and\s+a\s+(?:half|" \
           r"quarter)|point\s+[a-z0-9]+))?|half a)"
_UNITS = r"(?:metres|meters|metre|meter|m|feet|foot|ft|yards|yard|inches|inch|centimetres|centimeters|cm|degrees)"
_COMPASS = r"(?:north|south|east|west|northeast|northwest|southeast|southwest|north east|north west|south east|" \
           r"south west)"

# (pattern, said instead), applied in order to the line in lower case
_SWAPS: tuple[tuple[re.Pattern[str], str], ...] = (
    # a phrase of one to three words said twice running, for urgency: once
    (re.compile(r"\b((?:[a-z']+\s+){0,2}[a-z']+)(?:\s*[,!.]?\s+\1\b)+"), r"\1"),
    (re.compile(r"^(?:(?:oh|ok|okay|sorry)[\s,]+)*(?:nvm|nevermind|never mind|nm)[\s,]+(?:(?:actually|just|ok|okay|"
                r"then|so)[\s,]+)*(?P<v>continue|keep going|carry on|go on|go ahead|resume|proceed)\b"), r"\g<v>"),
    (re.compile(r"^(?:(?:alright|all right|ok|okay|right|fine|good|great|yes|yeah|sure|now)[\s,]+)+(?P<v>go on|"
                r"carry on|keep going|continue|go ahead|resume|proceed)(?:[\s,]+(?:then|now|please))*[.!]?$"), r"\g<v>"),
    (re.compile(r"\b(?:do|make|pull|perform|execute|flip|bang|hang)\s+(?:a\s+)?u[\s-]?(?:turn|ey)\b|\bu[\s-]turn\b"),
     "turn around"),
    # "Oops, too close, back up": why, said by the way (the correction is the rest)
    (re.compile(r"(?:(?<=^)|(?<=,\s)|(?<=\.\s))(?:(?:you're|you are|that's|thats|way|much|a bit|bit|little)\s+)*too\s+"
                r"(?:close|far|near|much|fast|quick|far forward|far back)\s*[,.!]\s*"), ""),
    (re.compile(rf"\ba\s+couple\s+(?:of\s+)?(?={_UNITS}\b)"), "2 "),
    (re.compile(rf"\b(?:can you\s+|could you\s+)?back\s+up\s+(?={_NUMBERS}\s+{_UNITS}\b)"), "move back "),
    (re.compile(rf"\ba\s+few\s+(?=(?:metres|meters|feet|yards|steps)\b)"), "3 "),
    (re.compile(r"\blook\s+(?:to\s+|over\s+to\s+)?(?:your\s+|the\s+|ur\s+)?(?P<s>left|right)\b"), r"turn \g<s>"),
    (re.compile(r"\blook\s+(?:behind\s+(?:you|yourself)|back)\b"), "turn around"),  # "look around" is no turn
    # "have a look", "take a look around": what is in view is reported, as a picture's is ("have a look at the
    # chair" is left to the grammar: going to see it)
    (re.compile(r"\b(?:have|take|get)\s+a\s+(?:quick\s+|good\s+|little\s+|wee\s+)?(?:look|peek|peep|gander)"
                r"(?:\s+(?:a)?round)?\b(?!\s+(?:at|of|for)\b)"), "take a picture"),  # "look around" alone stays a name a lesson may take
    (re.compile(rf"\blook\s+(?:to\s+(?:the\s+)?)?(?P<c>{_COMPASS})\b"), r"face \g<c>"),
    (re.compile(rf"(?:^|(?<=[.;,!?]\s)|(?<=\bthen\s)|(?<=\band\s))(?P<d>forward|forwards|backward|backwards|"
                rf"straight ahead|ahead)\s+(?={_NUMBERS}\s+{_UNITS}\b)"), r"go \g<d> "),
    # "go ahead six metres" goes forward ("go ahead" alone goes on with what was stopped)
    (re.compile(rf"\bgo\s+(?:straight\s+)?ahead\s+(?={_NUMBERS}\s+{_UNITS}\b)"), "go forward "),
    (re.compile(r"\b(?P<v>go|head|walk|drive|move|step|get)\s+in\s+(?=the\s)"), r"\g<v> into "),
    (re.compile(r"\benter\s+(?:in|into|inside)\s+(?=the\s|[a-z])"), "enter "),
    (re.compile(rf"\b(?P<v>face|turn|point)\s+(?:to|towards|toward)\s+(?:the\s+)?(?P<c>{_COMPASS})\b"), r"face \g<c>"),
    (re.compile(rf"\b(?:turn|spin|rotate|swing)\s+(?:(?:a)?round\s+)?(?:to\s+)?face\s+(?:the\s+)?(?=(?:{_COMPASS}|due)\b)"),
     "face "),
    (re.compile(r"\b(?:find|locate|look for|search for|seek out)\s+(?=the\s|a\s|an\s)"), "go to "),
)


def everyday_said(text: str, motion: bool) -> str | None:
    """`text` in the words the grammar knows, or None when none of these forms is in it."""
    if not motion:
        return None
    line = text.lower().replace("’", "'")
    said = line
    for pattern, instead in _SWAPS:
        said = pattern.sub(instead, said)
    return said if said != line else None
