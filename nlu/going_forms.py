"""Everyday ways of saying where to go, said again in the grammar's words before the line is parsed (worlds
steered by distance, angle and compass): "go down to the end of the hallway", "pop over to the lounge", "pop into
the kitchen", "go and stand by the sofa", "go and have a look at the chair" are a going there; "I wonder if you
could ..." and "..., there's a good robot" wrap an instruction; "stop there a moment" is a stop and "sorry, my
mistake, go on then" going on after it; "make a photo of X" a picture. Each kind is one table row of phrases."""
from __future__ import annotations

import re

# Each kind of form: the phrases that say it, and what it is said as.
_GO_TO = ("go down to", "go up to", "go over to", "go on over to", "go along to", "go across to", "go round to",
          "go on down to", "head down to", "head over to", "head up to", "head along to", "head on over to",
          "pop over to", "pop down to", "pop along to", "pop round to", "pop across to", "pop up to", "pop to",
          "nip over to", "nip down to", "nip to", "wander over to", "wander down to", "scoot over to", "hop over to",
          "make your way over to", "make your way down to", "get yourself over to", "get over to", "run over to",
          "roll over to", "mosey over to", "trundle over to", "zip over to", "shoot over to",
          "go and stand by", "go and stand next to", "go and stand near", "go and stand under", "go and stand beside",
          "go and stand in front of", "go and stand at", "go stand by", "go stand next to", "go stand under",
          "go stand near", "stand by", "stand next to", "stand near", "stand under", "stand beside",
          "stand in front of", "stand at", "go and wait by", "go wait by", "go and park by", "go park by",
          "park by", "park next to", "park yourself by", "go and have a look at", "go have a look at",
          "go and look at", "go take a look at", "go and take a look at", "go and check out", "go check out",
          "go and check on", "go check on", "go and see", "go see", "come over to", "come down to",
          # issue 24: a stop on the way, said in passing ("then swing by the filing cabinet")
          "swing by", "swing past", "swing over to", "swing round to", "swing round by", "stop off at",
          "drop by", "call by", "call in at", "come back out to", "go back out to", "head back out to")
_GO_INTO = ("pop into", "pop in to", "pop inside", "nip into", "nip in to", "duck into", "step into", "enter",
            "head on into", "go on into", "wander into", "get into", "get yourself into", "hop into", "head inside",
            "go on in to", "go in to", "pop in")
_GO_BACK_INTO = ("pop back out into", "pop back out to", "go back out into", "go back out to", "head back out into",
                 "head back out to", "come back out into", "come back out to", "step back out into", "nip back out into",
                 "pop back into", "go back into", "head back into", "step back into", "get back into", "get back out into",
                 "back out into")
_GO_THROUGH = ("go back out through", "go out through", "head back out through", "head out through", "go back through",
               "head back through", "exit through", "exit via", "exit by", "leave through", "leave via", "leave by",
               "go out via", "go out by", "go via", "head out via", "come back out through", "come out through",
               "come back through", "get out through", "pass back through")
_PICTURE_OF = ("make a photo of", "make a picture of", "make a photograph of", "shoot a photo of", "snap a pic of",
               "get a shot of", "take a shot of", "make a snapshot of", "do a photo of")
_PICTURE = ("make a photo", "make a picture", "make a snapshot", "snap a pic", "snap a photo", "take a photo",
            "take a snap", "do a photo")
_OPENERS = ("i wonder if you could", "i wonder if you would", "i wonder if you'd", "i was wondering if you could",
            "i was wondering if you'd", "i wonder whether you could", "do you think you could", "would you be able to",
            "would you be so kind as to", "be a dear and", "be a love and", "be a good robot and", "right then",
            "right so", "right okay", "right ok", "alright then", "all right then", "okay then", "ok then")
_CLOSERS = ("there's a good robot", "there's a dear", "there's a love", "if you don't mind", "if you would",
            "if you could", "would you", "will you", "shall we", "could you", "can you", "if that's ok",
            "if that's okay", "when you're ready", "when you can")
_STOP = re.compile(r"^(?:(?:ooh|oh|okay|ok|right|hey|uh|um|and|now|just|please)\s+)*(?:stop|halt|pause|hold it|hold up)"
                   r"(?:\s+(?:there|here|right there|right here|where you are))?(?:\s+(?:for\s+)?(?:just\s+)?"
                   r"(?:a moment|a sec|a second|a minute|a bit|one moment|one sec|one second|a mo|a tick))?"
                   r"(?:\s+please)?$")
_GO_ON = re.compile(r"^(?:(?:sorry|oh|ok|okay|oops|no|so|right|well)\s+)*(?:my mistake|my bad|false alarm|"
                    r"it's fine|its fine|all good|that's fine|thats fine|sorry about that|never mind that|my fault|"
                    r"it's ok|it's okay|all clear)\s+(?:(?:you can|please|so)\s+)*(?P<v>go on|carry on|continue|"
                    r"keep going|proceed|resume|on you go)(?:\s+(?:then|now|please))*$")

# Telling the robot not to hurry is talk, never "take" something: "No rush, take your time."
_UNHURRIED = re.compile(r"^(?:(?:oh|ok|okay|and|so|hey|well)\s+)*(?:(?:there's\s+)?no rush|no hurry|there's no hurry|"
                        r"take your time|in your own time|no need to rush|no need to hurry|whenever you're ready|"
                        r"don't rush|don't hurry|easy does it|slow and steady)(?:\s+(?:take your time|no rush|"
                        r"no hurry|in your own time|don't rush|okay|ok|then|now))*$")


def _swap(line: str, phrases: tuple[str, ...], said: str) -> str:
    """Each phrase in the line said as `said`, the longest first: a long command may say several ("pop into the
    lab, then swing by the cabinet, and then come back out to the hallway")."""
    for phrase in sorted(phrases, key=len, reverse=True):
        line = re.sub(rf"(^|[\s,]){re.escape(phrase)}(?=\s|$|[,.!?])", lambda m: m[1] + said, line)
    return line


def plain_going(text: str, motion: bool) -> str | None:
    """`text` said in the grammar's words, or None when it holds none of these forms."""
    if not motion:
        return None
    line = re.sub(r"\s+", " ", text.lower().replace("’", "'")).strip().rstrip(".!?")
    words = " ".join(re.findall(r"[a-z0-9']+", line))
    if _STOP.match(words):
        return "stop"
    if _GO_ON.match(words):
        return "go on"
    if _UNHURRIED.match(words):
        return "okay"  # talk: "Mm-hm.", and what is under way goes on
    said = line
    for opener in sorted(_OPENERS, key=len, reverse=True):
        said = re.sub(rf"^(?:(?:oh|well|so|um|uh),?\s+)*{re.escape(opener)}\b,?\s*", "", said)
    # "Right, could you ...": "right" opening a request with a comma is a discourse marker, not a direction
    said = re.sub(r"^(?:right|alright|all right),\s*(?=(?:could|can|would|will|please|now|so|then|i|you)\b)", "", said)
    for closer in sorted(_CLOSERS, key=len, reverse=True):
        said = re.sub(rf",\s*{re.escape(closer)}\s*$", "", said)
    said = _swap(said, _GO_TO, "go to")
    said = _swap(said, _GO_BACK_INTO, "go into")  # "pop back out into the hallway": going into it again
    said = _swap(said, _GO_INTO, "go into")
    said = _swap(said, _GO_THROUGH, "go through")
    said = _swap(said, _PICTURE_OF, "take a picture of")
    said = _swap(said, _PICTURE, "take a picture")
    return said if said != line else None
