"""A mistake reported in the past tense, said plainly as the correction it is: "I gave you the wrong place. It should
have been the bridge." and "that was supposed to be the orange juice" are "no, the bridge" and "no, the orange
juice"; "I said the Alpha desk but I meant the Beta desk" is "no, the Beta desk"; "it was the blue table I wanted"
is "no, the blue table"."""
from __future__ import annotations

import re

_W = r"[a-z']+"
# Clauses that report a mistake and name no value: any number of them open the line.
_REPORT = re.compile(
    r"^(?:(?:no|oh|sorry|oops|wait|actually|hmm|ugh|shoot|oh shoot|oh dear|dear|excuse me|whoops|damn|darn|argh|my bad|"
    r"goodness|oh goodness|my goodness|gosh|oh gosh|oh my|oh my goodness|good grief|silly me|oh no|oh man|oh boy|"
    r"dear me|oh dear me|heavens|oh heavens|bother|oh bother|drat|oh drat|blimey|"
    r"my mistake|error on my part|correction to (?:the|my) (?:previous|last) (?:command|instruction|one)|correction|"
    rf"(?:that|it|this) (?:was|is) (?:the )?wrong(?: {_W})?|"
    rf"i (?:gave|told|said|was saying|was giving|asked for|picked|chose) (?:you )?(?:the )?wrong(?: {_W})?|"
    rf"(?:you have|you've|youve|you got|you have got) (?:got )?the wrong {_W}|wrong {_W}|"
    r"i (?:made|have made) (?:a|an) (?:mistake|error)|i got (?:it|that) wrong|i messed (?:it|that) up)"
    r"(?: ,)? )+")
# What opens the right value: "it should have been", "the block should've been", "I meant", "I should have said".
_VALUE = re.compile(
    rf"^(?:(?:it|that|this|the {_W}(?: {_W})?) (?:should have been|should've been|shouldve been|should be|was meant to be|"
    r"was supposed to be|is supposed to be|was to be|ought to be|ought to have been|needed to be|must be|has to be|"
    r"had to be|is meant to be)|"
    r"i (?:should have said|should've said|shouldve said|meant to say|meant|wanted to say|wanted|mean to say|mean)|"
    r"it should be|use|take)(?: ,)? (?P<rest>.+)$")
_PAST = re.compile(r"should have been|should've been|shouldve been|was supposed|was meant|ought to have been|was to be")
# "it was the blue table I wanted": the value between.
_WANTED = re.compile(r"^(?:it|that) (?:was|is) (?P<rest>.+?) (?:that )?i (?:wanted|meant|needed|asked for)$")
# Words after the value that say nothing of it.
_TRAILING = re.compile(r"(?: ,)?(?: (?:i'm afraid|im afraid|sorry about that|sorry|lol|my bad|please|dear|"
                       r"thanks|i think|my mistake|oops))+$")


def reported(said: str) -> str | None:
    """`said` (lower case words and commas) as "no, VALUE" when it reports a mistake in the past tense and names
    the right value; None otherwise."""
    m = _REPORT.match(said + " ")
    body = said[m.end():].strip(" ,") if m else said
    opened = m is not None and re.search(r"wrong|mistake|error|correction|messed", m.group(0)) is not None  # a report
    w = _WANTED.match(body)
    v = _VALUE.match(body) if w is None else None
    if w is None and v is None:
        return None
    if v is not None and not opened and re.match(r"(?:use|take|i mean|i meant|i wanted) ", v.group(0)):
        return None  # "use the wrench", "I mean, go to the desk": the grammar reads them, with their editing term
    lead = v.group(0)[: len(v.group(0)) - len(v["rest"])] if v is not None else ""
    if not opened and lead.startswith("the ") and not _PAST.search(lead):
        return None  # "the bolt should be tight": what a thing should be now, no report of what was said
    rest = _TRAILING.sub("", (w or v)["rest"]).strip(" ,")  # type: ignore[index]
    return f"no, {rest}" if rest else None
