"""Places said by how they lie from the robot ("the doorway on your left", "the second door on the right", "the
nearest doorway", "the one by the exit sign"): the words of such a reference, read into a Relation. Which place
it picks is the robot's pose's business (planner/by_relation.py); here are only the words."""
from __future__ import annotations

import re
from dataclasses import dataclass, replace

# Nouns that name a way through a wall: all of them pick among the world's doorways (and "door" its doors too).
DOOR_WORDS = ("doorway", "door", "entrance", "entry", "entryway", "opening", "gap", "archway", "exit")
ROOM_NOUNS = ("room",)
# Which one in order, counted from the robot along its heading (-1: the last one).
ORDINALS = {"first": 1, "1st": 1, "next": 1, "second": 2, "2nd": 2, "third": 3, "3rd": 3, "fourth": 4, "4th": 4,
            "fifth": 5, "5th": 5, "last": -1, "final": -1, "far": -1}
NEAREST = ("nearest", "closest", "near", "nearer", "closer")
FURTHEST = ("furthest", "farthest", "further", "farther")
SIDES = {"left": "left", "right": "right", "lefthand": "left", "righthand": "right", "left-hand": "left",
         "right-hand": "right"}
_DETS = ("the", "a", "an", "that", "this", "your", "ur", "my")
# After the noun: "on your left", "to the right hand side of you", "ahead", "behind you", "by the exit sign".
_SIDE_PP = re.compile(r"^(?:on|to|at|towards|toward|off|along|on to)\s+(?:your|the|my|ur|yr)?\s*(?P<s>left|right)"
                      r"(?:[\s-]hand)?(?:\s+side)?(?:\s+of\s+(?:you|me|the\s+(?:hallway|hall|corridor)))?\b")
_BARE_SIDE = re.compile(r"^(?:your|the|my|ur)?\s*(?P<s>left|right)(?:[\s-]hand)?(?:\s+side)\b")  # "right side"
_AHEAD = re.compile(r"^(?:straight ahead|up ahead|dead ahead|ahead of (?:you|me|us)|ahead|in front of (?:you|me|us)|"
                    r"in front|facing (?:you|me))\b")
# "the table in the kitchen", "the chair inside the office", "the crate down in the lab": the room it stands in.
_IN_ROOM = re.compile(r"^(?:(?:over|down|up|back|out)\s+)?(?:in|inside|in\s+the\s+middle\s+of|within|from)\s+(?:the\s+)?"
                      r"(?P<r>(?!there\b|here\b|it\b)[a-z]+)\b")
_ALSO = re.compile(r"^,?\s*(?:and\s+)?(?:on|to)\s+(?:your|the|my|ur)\s+(?:left|right)(?:[\s-]hand)?(?:\s+side)?\b")
_BEHIND = re.compile(r"^(?:behind (?:you|me|us)|behind|at your back|to your back|at the back)\b")
_ANCHOR = re.compile(r"^(?:(?:just|right|immediately|straight)\s+)?(?P<p>by|near|next to|beside|besides|close to|"
                     r"closest to|nearest to|nearest|closest|past|after|beyond|opposite|across from|near to|before|"
                     r"short of|this side of|the other side of|on the far side of|on the near side of|"
                     r"on this side of|on the other side of)\s+(?:the\s+)?(?P<a>[a-z][a-z ]*?)"
                     r"(?=\s*(?:,|\.|;|!|\?|$|\s+then\b|\s+and\b|\s+please\b|\s+instead\b|\s+now\b|\s+on\b|"
                     r"\s+to\s+(?:your|the|my|ur)\b|\s+in\b|\s+go\b|\s+(?:head|drive|move|walk)\b))")
# How a place lies from the one it is said by, along the way the robot faces: past it, short of it, or by it.
ANCHOR_WAYS = {"past": "past", "after": "past", "beyond": "past", "the other side of": "past",
               "on the far side of": "past", "on the other side of": "past", "before": "before", "short of": "before",
               "this side of": "before", "on this side of": "before", "on the near side of": "before"}


FLIP = "the other side"  # a side said only as across from the one said before
_ACROSS = {"left": "right", "right": "left", "ahead": "behind", "behind": "ahead"}
_FLIPS = re.compile(r"(?:on\s+)?(?:the\s+)?(?:other|opposite)\s+side(?:\s+of\s+the\s+(?:hallway|hall|corridor))?|"
                    r"(?:the\s+)?(?:one\s+)?across\s+(?:the\s+)?(?:hallway|hall|corridor|from\s+it)")


@dataclass(frozen=True)
class Relation:
    """How a place was picked out: its kind noun (None: "the one", the kind of what it corrects), the side it is
    on from the robot ("left", "right", "ahead", "behind"), which one in order (1 first, -1 last), nearest or
    furthest, the place it is by, and whether it is "the other" one."""

    kind: str | None = None
    side: str | None = None
    order: int | None = None
    nearest: bool = False
    furthest: bool = False
    anchor: str | None = None
    other: bool = False
    room: str | None = None  # "the table in the kitchen": the room it stands in, by the words said
    # "by" the anchor, or along the robot's heading "past" it or "before" it ("the first door past the cone")
    way: str = "by"

    @property
    def relational(self) -> bool:
        return bool(self.side or self.order or self.nearest or self.furthest or self.anchor or self.other or self.room)

    def instead(self, newer: Relation) -> Relation:
        """This relation corrected by `newer` ("No, on your right.", "the second one", "the other door"): what
        newer says replaces, the rest stays; a new side counts from the first again."""
        said = replace(self, kind=newer.kind or self.kind, other=newer.other, anchor=newer.anchor or self.anchor,
                       way=newer.way if newer.anchor else self.way)
        if newer.side == FLIP:  # "no, the other side": the side across from the one said
            newer = replace(newer, side=_ACROSS.get(self.side or "", self.side))
        if newer.side is not None:
            said = replace(said, side=newer.side, order=newer.order, anchor=newer.anchor)
        if newer.order is not None or newer.nearest or newer.furthest:
            said = replace(said, order=newer.order, nearest=newer.nearest, furthest=newer.furthest)
        return said


@dataclass(frozen=True)
class Said:
    """A relational reference found in a line of words: the relation, and the span of words it takes."""

    relation: Relation
    start: int
    end: int


# "Hang a left at the next doorway", "take a right into the second door": going through it, on that side.
_HANG = re.compile(r"\b(?:hang|take|make|do|turn|swing|hook)\s+(?:a\s+)?(?P<s>left|right)\s+(?:at|into|in at|through|"
                   r"in through|in)\s+(?:the\s+)?(?P<o>(?:" + "|".join(ORDINALS) + r")\s+)?(?P<k>door|doorway|"
                   r"entrance|opening|room)s?\b")


def words_of(text: str) -> list[str]:
    """The line as words and marks: "Go to the door, then left." -> go to the door , then left ."""
    said = text.lower().replace("’", "'")
    said = _HANG.sub(lambda m: f"go {'to' if m['k'] == 'room' else 'through'} the {m['o'] or 'first '}{m['k']} "
                     f"on your {m['s']}", said)
    return re.findall(r"[a-z0-9]+(?:['-][a-z0-9]+)*|[,.;!?]", said)


def _kind_at(word: str, kinds: frozenset[str]) -> str | None:
    for w in (word, word[:-1] if word.endswith("s") else word, word[:-2] if word.endswith("es") else word):
        if w in kinds or w in DOOR_WORDS or w in ROOM_NOUNS or w == "one":
            return w
    return None


def _after(words: list[str], at: int) -> tuple[Relation, int]:
    """What follows the noun at `at`, one modifier after another ("on your left past the kitchen", "past the cone
    on the right"): a side, ahead or behind, a place it is by, past or before, a room; and where it ends."""
    said, end = _one_after(words, at)
    while end > at:
        more, further = _one_after(words, end)
        if further == end or any((getattr(said, f) is not None) and (getattr(more, f) is not None)
                                 for f in ("side", "anchor", "room", "order")):
            break
        said = replace(said, side=said.side or more.side, order=said.order or more.order,
                       anchor=said.anchor or more.anchor, way=more.way if more.anchor else said.way,
                       room=said.room or more.room)
        at, end = end, further
    return said, end


def _one_after(words: list[str], at: int) -> tuple[Relation, int]:
    """One modifier after the noun at `at`: a side, ahead or behind, or a place it is by; and where it ends."""
    rest = " ".join(words[at:])
    for pattern, side in ((_SIDE_PP, None), (_BARE_SIDE, None), (_AHEAD, "ahead"), (_BEHIND, "behind")):
        m = pattern.match(rest)
        if m:
            end = at + len(m[0].split())
            also = _ALSO.match(" ".join(words[end:])) if side else None  # "behind you, on the right side"
            return Relation(side=side or m["s"]), end + (len(also[0].split()) if also else 0)
    m = _ANCHOR.match(rest)
    if m and m["a"].strip() in ("that", "it", "this", "there", "that one", "this one"):  # "the (next) one after that"
        following = m[0].split()[0] in ("past", "after", "beyond")
        return Relation(order=1 if following else None), at + len(m[0].split())
    if m:
        return Relation(anchor=m["a"].strip(), way=ANCHOR_WAYS.get(m["p"], "by")), at + len(m[0].split())
    m = _IN_ROOM.match(rest)
    if m:
        return Relation(room=m["r"]), at + len(m[0].split())
    return Relation(), at


def _before(words: list[str], at: int) -> tuple[Relation, int]:
    """What precedes the noun at `at`: "the second left", "the nearest", "the other"; and where it starts."""
    said, i = Relation(), at
    while i > 0:
        w = words[i - 1]
        if w in ORDINALS:
            said = replace(said, order=ORDINALS[w])
        elif w in NEAREST:
            said = replace(said, nearest=True)
        elif w in FURTHEST:
            said = replace(said, furthest=True)
        elif w in SIDES:
            said = replace(said, side=SIDES[w])
        elif w == "hand" and i > 1 and words[i - 2] in SIDES:
            said, i = replace(said, side=SIDES[words[i - 2]]), i - 1
        elif w in ("other", "another"):
            said = replace(said, other=True)
        elif w in ("one", "very"):
            pass
        else:
            break
        i -= 1
    if i > 0 and words[i - 1] in _DETS:
        i -= 1
    return said, i


def find(words: list[str], kinds: frozenset[str], fragment: bool = False) -> Said | None:
    """The first relational reference in `words` to a thing of one of `kinds` (or a doorway, a room); with
    `fragment`, "the second one" and "the other one" count too (a correction of one said before)."""
    named: tuple[str, int] | None = None  # the last noun said, and where its phrase starts
    for at, word in enumerate(words):
        kind = _kind_at(word, kinds)
        appositive = kind == "one" and named is not None and words[max(0, at - 2):at] == [",", "the"]
        if kind is None or (kind == "one" and not fragment and not appositive):
            continue
        pre, start = _before(words, at)
        if appositive and named is not None:  # "the plant, the one past the doorway": the plant, so picked
            kind, start = named
        elif kind != "one":
            named = (kind, start)
        post, end = _after(words, at + 1)
        said = Relation(None if kind == "one" else kind, post.side or pre.side, pre.order or post.order, pre.nearest,
                        pre.furthest, post.anchor, pre.other, post.room, post.way)
        if said.relational and (kind != "one" or start < at or post.relational):
            return Said(said, start, end)
    return _turning(words, kinds)


def _turning(words: list[str], kinds: frozenset[str]) -> Said | None:
    """"Take the next left", "the second right": a way off to that side, in order (a doorway), its noun unsaid."""
    for at, word in enumerate(words[1:], start=1):
        ahead = words[at + 1] if at + 1 < len(words) else ""
        if word in ("left", "right") and words[at - 1] in ORDINALS and _kind_at(ahead, kinds) is None:
            start = at - 2 if at > 1 and words[at - 2] in _DETS else at - 1
            return Said(Relation("doorway", side=word, order=ORDINALS[words[at - 1]]), start, at + 1)
    return None


def bare(words: list[str]) -> Relation | None:
    """A relation said alone, as a correction: "on your right", "to the left", "right side", "the second",
    "the next", "further along"; None when the words say more than that."""
    text = " ".join(w for w in words if w not in (",", ".", "!", "?"))
    if _FLIPS.fullmatch(text):
        return Relation(side=FLIP)
    for pattern in (_SIDE_PP, _BARE_SIDE):
        m = pattern.fullmatch(text) or pattern.match(text)
        if m and len(m[0]) == len(text):
            return Relation(side=m["s"])
    m = re.fullmatch(r"(?:the\s+)?(?P<o>" + "|".join(ORDINALS) + r")(?:\s+(?P<s>left|right))?(?:\s+one)?", text)
    if m:
        return Relation(side=m["s"], order=ORDINALS[m["o"]])
    m = re.fullmatch(r"(?:the\s+)?(?:one\s+)?(?P<a>ahead|behind)(?:\s+(?:of\s+)?(?:you|me))?", text)
    if m:
        return Relation(side=m["a"])
    return None
