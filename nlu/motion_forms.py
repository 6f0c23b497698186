"""Everyday motion forms said again in the grammar's words, before the line is parsed (a world steered by
distance, angle and compass only): "the other way" reverses the last motion as a correction of it; "sorry,
metres" re-reads the last amount in another unit; "back up a little", "a bit more" and "a little to the left"
take their amount from one table (nlu/motion_words.py AMOUNTS); "spin around twice", "turn to face north",
"face due south", "proceed forward" and "take a picture of the shovel" are a turn, a facing, a drive, a picture."""
from __future__ import annotations

import re

from nlu import words as W
from nlu.context import Context
from nlu.numbers import as_digits
from nlu.motion_words import (
    AMOUNTS, DUE, FACE_FRAMES, FULL_TURN, HALF_SPINS, GO_ON_VERBS, MORE_WORDS, PICTURE_OF, REVERSE_PHRASES, REVERSE_VERBS,
    SIZE_WORDS, SPIN_FRAMES, TIMES,
)
from nlu.semantics import Instruction

# What may open a line before its motion ("no,", "wait", "um", "okay so", "please") and close it ("please").
_LEAD = tuple(sorted({*W.EDITING_TERMS, *W.EVERYDAY_EDITING_TERMS, *W.FILLERS, "please", "ok", "okay", "now", "just",
                      "and", "then", "so", "hey", "robot", "hey robot", "alright", "all right", "can you", "could you",
                      "would you", "i want you to", "i need you to", "go ahead and", "actually", "instead",
                      "negative", "oh dear", "dear", "whoa", "hmm", "oh dear no", "my mistake"},
                     key=lambda p: -len(p.split())))
_TAIL = ("please", "now", "instead", "for me", "thanks", "thank you", "then", "ok", "okay", "again")
_EDITS = frozenset((*W.EDITING_TERMS, *W.EVERYDAY_EDITING_TERMS, "actually"))
_SIDES = {"left": "left", "right": "right", "leftward": "left", "rightward": "right", "clockwise": "right",
          "counterclockwise": "left", "anticlockwise": "left", "counter clockwise": "left", "anti clockwise": "left"}
_TURN_VERBS = ("turn", "rotate", "pivot", "swing", "veer", "spin", "angle", "bear")
_DRIVE_VERBS = ("go", "move", "drive", "roll", "inch", "nudge", "scoot", "creep", "edge", "come", "head", "back up",
                "reverse", "back off", "advance")
_BACKWARDS = ("back up", "reverse", "back off", "backwards", "backward", "back", "in reverse")
_OPPOSITE = {"left": "right", "right": "left", "up": "down", "down": "up"}  # a compass word's: across the rose
# The note on a reading said as one motion more ("a bit more"): the motion is done again, never a refinement.
MORE = "one motion more, not a refinement of the last"
MORE_MARK = "\0"  # a form's said text opening with it is one motion more
_UNIT = "|".join(sorted(map(re.escape, W.UNITS), key=len, reverse=True))
_UNIT_SWAP = (
    re.compile(rf"^(?:(?:make it|make that|make those|in|i meant|i mean|i said|it's|its|it was|that's|that was|"
               rf"that should be|it should be|should be|should have been|use|those are|i meant in|i mean in|"
               rf"that's in|that was in|not feet|measure in|do it in)\s+)?(?P<u>{_UNIT})"
               rf"(?:\s+(?:not|instead of|rather than|not in)\s+(?:{_UNIT}))?(?:\s+(?:not\s+(?:{_UNIT})))?$"),
    re.compile(rf"^not (?:in )?(?:{_UNIT}),? (?:but |i meant |i mean )?(?:in )?(?P<u>{_UNIT})$"),
    # "twelve metres, not feet", "12 metres not 12 feet": the amount said again in the other unit
    re.compile(rf"^(?P<n>\d+(?:\.\d+)?) (?P<u>{_UNIT}),? (?:not|instead of|rather than) (?:\d+(?:\.\d+)? )?(?:{_UNIT})$"),
)


def _phrase(words: list[str], phrases: tuple[str, ...] | list[str]) -> int:
    """How many words of `words` the longest phrase that opens it has (0: none)."""
    best = 0
    for p in phrases:
        n = len(p.split())
        if n > best and words[:n] == p.split():
            best = n
    return best


def _split(text: str) -> tuple[list[str], list[str]]:
    """The words that open the line (editing terms, fillers, politeness) and the rest, without a closing please."""
    words = as_digits(re.findall(r"[a-z0-9']+", text.lower().replace("’", "'")))[0]  # "three metres": 3 metres
    lead: list[str] = []
    while words and (n := _phrase(words, _LEAD)):
        lead, words = lead + words[:n], words[n:]
    while words and (n := max((len(t.split()) for t in _TAIL if words[-len(t.split()):] == t.split()), default=0)):
        words = words[:-n]
    return lead, words


def _said(lead: list[str], body: str, correcting: bool = False) -> str:
    """The line said plainly: its editing terms kept (a correction stays one), then the body."""
    edits = [w for w in lead if w in _EDITS or w in ("wait", "no", "sorry", "oops")]
    if correcting and not edits:
        edits = ["no"]
    return f"{' '.join(edits)}, {body}" if edits else body


def _arg(ins: Instruction | None, sem_type: str) -> str | None:
    return next((a.symbol for a in ins.args if a.sem_type == sem_type), None) if ins is not None else None


def _compass_word(bearing: float) -> str | None:
    return next((w for w, b in W.COMPASS.items() if abs((b - bearing) % 360) < 1e-6 and " " not in w), None)


def reversed_motion(ins: Instruction | None) -> str | None:
    """The part that says the last motion the other way: "right" after a left turn, "backwards" after a drive."""
    if ins is None:
        return None
    if ins.action == "turn":
        return _OPPOSITE.get(_arg(ins, "direction") or "")
    if ins.action == "drive":
        return "backwards" if float(_arg(ins, "sense") or 1) > 0 else "forward"
    if ins.action in ("driveHeading", "face"):
        return _compass_word((float(_arg(ins, "heading") or 0) + 180) % 360)
    way = _arg(ins, "direction") or ""  # a move on a grid map, by side or by compass
    return _OPPOSITE.get(way) or (_compass_word((W.COMPASS[way] + 180) % 360) if way in W.COMPASS else None)


_AMOUNT = re.compile(rf"^(?:another |a further |for another |for )?(?P<n>\d+(?:\.\d+)?|a|an|one) (?P<u>{_UNIT})$")


def _reverse(lead: list[str], body: list[str], ctx: Context) -> str | None:
    at = next((i for i in range(1, len(body)) if _AMOUNT.match(" ".join(body[i:]))), None)
    if at is not None:  # "go back the way you came, three metres": that far the other way, a motion more
        other = reversed_motion(ctx.last) if ctx.last is not None and ctx.last.action != "turn" else None
        m = _AMOUNT.match(" ".join(body[at:]))
        if other is not None and m and _reverse([], body[:at], ctx) is not None:
            return MORE_MARK + _said(lead, f"go {other} {m['n']} {m['u']}")
        return None
    n = _phrase(body, REVERSE_VERBS)
    rest = body[n:] if n and _phrase(body[n:], REVERSE_PHRASES) else body
    rest = rest[:-1] if rest[-1:] in (["around"], ["round"], ["instead"]) else rest
    if not rest or _phrase(rest, REVERSE_PHRASES) != len(rest):
        return None
    other = reversed_motion(ctx.last)
    if other is None and ctx.last is not None and ctx.last_motion is not None:
        return _again_reversed(lead, ctx.last_motion)  # a picture since: the last motion again, the other way
    if other is None:
        return "go back where you were" if "came" in rest else None
    return _said(lead, other, correcting=True)


def _again_reversed(lead: list[str], motion: Instruction) -> str | None:
    """The last motion reversed as a correction of it would, said whole as one motion more ("turn left" ...
    picture ... "the other way"): a relative one back through what it did and as far again the other way (the
    picture's task replaced it, so there is no part left to correct)."""
    other = reversed_motion(motion)
    if other is None:
        return None
    if motion.action == "turn":
        body = f"turn {other} {2 * float(_arg(motion, 'angle') or 90):g} degrees"
    elif motion.action == "drive":
        body = f"go {other} {2 * float(_arg(motion, 'distance') or 1):g} metres"
    elif motion.action == "driveHeading":
        body = f"go {other} {float(_arg(motion, 'distance') or 1):g} metres"
    else:
        body = f"face {other}"
    return MORE_MARK + _said([w for w in lead if w not in _EDITS and w not in ("no", "sorry", "oops")], body)


def _units(lead: list[str], body: list[str], ctx: Context) -> str | None:
    m = next((m for r in _UNIT_SWAP if (m := r.match(" ".join(body)))), None)
    if m is None or ctx.last is None:
        return None
    said = next((a.ref for a in ctx.last.args if a.sem_type in ("distance", "angle")), None)
    number = next((w for w in (said.words.split() if said else []) if re.fullmatch(r"\d+(?:\.\d+)?", w)), None)
    if number is None and ctx.last.action == "turn":
        number = _arg(ctx.last, "angle")  # a length for an angle: asked about, never taken (nlu/grounding.py)
    number = m["n"] if "n" in m.groupdict() and m["n"] else number
    return _said(lead, f"{number} {m['u']}", correcting=True) if number else None


def _times(words: list[str]) -> tuple[int, list[str]]:
    for phrase, n in TIMES.items():
        k = len(phrase.split())
        if words[-k:] == phrase.split():
            return n, words[:-k]
    m = re.fullmatch(r"(\d+) times?", " ".join(words[-2:]))
    return (int(m[1]), words[:-2]) if m else (1, words)


def _side(words: list[str]) -> str | None:
    return next((_SIDES[w] for w in words if w in _SIDES), None)


def _spin(lead: list[str], body: list[str]) -> str | None:
    n = _phrase(body, SPIN_FRAMES)
    if not n:
        return None
    times, rest = _times(body[n:])
    side = _side(rest)
    if [w for w in rest if w not in (*_SIDES, "to", "the", "your", "around", "round")]:
        return None
    half = _phrase(body, HALF_SPINS) == n
    return _said(lead, f"turn {side or 'right'} {(FULL_TURN // 2 if half else FULL_TURN) * times} degrees")


def _face(lead: list[str], body: list[str]) -> str | None:
    n = _phrase(body, FACE_FRAMES)
    if not n:
        return None
    rest = body[n:]
    rest = rest[1:] if rest[:1] and rest[0] in DUE else rest
    if not rest or (body[:n] == ["face"] and rest == body[1:]):
        return None
    return _said(lead, f"face {' '.join(rest)}")


def _going_on(lead: list[str], body: list[str], ctx: Context) -> str | None:
    n = _phrase(body, GO_ON_VERBS)
    rest = body[n:]
    m = _AMOUNT.match(" ".join(rest)) if n else None
    if m and body[0] in ("advance", "proceed"):  # "advance twenty feet": forward, whatever went before
        return _said(lead, f"go forward {m['n']} {m['u']}")
    if m and ctx.last is not None and ctx.last.action in ("drive", "driveHeading"):  # "keep going, another 3 metres"
        way = _compass_word(float(_arg(ctx.last, "heading") or 0)) if ctx.last.action == "driveHeading" else \
            "forward" if float(_arg(ctx.last, "sense") or 1) > 0 else "backwards"
        return MORE_MARK + _said(lead, f"go {way} {m['n']} {m['u']}")
    if not n and body[:1] and body[0] in W.SENSES and _AMOUNT.match(" ".join(body[1:])):
        return _said(lead, f"go {' '.join(body)}")  # "Forward sixteen metres."
    if not n or not rest or rest[0] not in (*W.SENSES, "to", "towards", "toward", "into", "through", "thru", *W.COMPASS):
        return None
    if rest[0] in ("ahead", "straight"):  # "go ahead" is going on after a halt: the drive says "forward"
        rest = ["forward", *rest[1:]]
    return _said(lead, f"go {' '.join(rest)}")


def _picture(lead: list[str], body: list[str]) -> str | None:
    n = _phrase(body, PICTURE_OF)
    return _said(lead, "take a picture") if n and body[n:] else None


def _size(lead: list[str], body: list[str], ctx: Context) -> str | None:
    """"back up a little", "a bit more", "a little to the left": the motion, by the table's amount."""
    at = next(((i, k) for i in range(len(body)) for k in (3, 2, 1)
               if " ".join(body[i:i + k]) in SIZE_WORDS), None)
    if at is None:
        return None
    i, k = at
    amount = AMOUNTS[SIZE_WORDS[" ".join(body[i:i + k])]]
    rest = [w for w in body[:i] + body[i + k:] if w not in MORE_WORDS and w not in ("to", "the", "your", "of", "and")]
    text = " ".join(rest)
    side, compass = _side(rest), next((w for w in rest if w in W.COMPASS), None)
    backwards = any(re.search(rf"\b{b}\b", text) for b in _BACKWARDS)
    sense = "backwards" if backwards else "forward" if any(w in W.SENSES for w in rest) else None
    last = ctx.last if ctx.last is not None and ctx.last.action in ("turn", "drive", "driveHeading") else None
    turning = side is not None or any(w in _TURN_VERBS for w in rest)
    driving = sense is not None or any(re.search(rf"\b{v}\b", text) for v in _DRIVE_VERBS)
    known = {*_SIDES, *W.COMPASS, *W.SENSES, *_TURN_VERBS, *(w for v in _DRIVE_VERBS for w in v.split()), "up", "off"}
    if [w for w in rest if w not in known]:
        return None  # "a little bit of milk": no motion
    if compass is not None:
        return _said(lead, f"go {compass} {amount.drive}")
    if turning and not (driving and side is None):
        side = side or (_arg(last, "direction") if last is not None and last.action == "turn" else None) or "right"
        return _said(lead, f"turn {side} {amount.turn}")
    if driving or (last is not None and last.action == "drive"):
        if sense is None and last is not None and last.action == "drive":
            sense = "forward" if float(_arg(last, "sense") or 1) > 0 else "backwards"
        return _said(lead, f"go {sense or 'forward'} {amount.drive}")
    if last is not None and last.action == "turn":
        return _said(lead, f"turn {_arg(last, 'direction') or 'right'} {amount.turn}")
    if last is not None and last.action == "driveHeading":
        return _said(lead, f"go {_compass_word(float(_arg(last, 'heading') or 0))} {amount.drive}")
    return None


def plain_motion(text: str, motion: bool, ctx: Context) -> tuple[str, bool] | None:
    """`text` said in the grammar's words, and whether it asks for one motion more ("a bit more"); None when
    it is no everyday motion form (or the world is not steered by distance and angle)."""
    if not motion:
        return None
    lead, body = _split(text)
    if not body:
        return None
    forms = (lambda: _reverse(lead, body, ctx), lambda: _units(lead, body, ctx), lambda: _spin(lead, body),
                 lambda: _face(lead, body), lambda: _going_on(lead, body, ctx), lambda: _picture(lead, body),
                 lambda: _size(lead, body, ctx))
    for form in forms:
        said = form()
        if said is not None:
            more = form is forms[-1] or said.startswith(MORE_MARK)
            return said.removeprefix(MORE_MARK), more
    return None
