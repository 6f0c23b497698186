"""An opening of a lesson in whatever order and spelling people put its parts: who will do it, the verb of
teaching, to whom, when, and how the name is joined ("yo lemme show u how to ...", "I show you how you ...",
"I teach you now how to ...", "Allow me to demonstrate how one ...", "ok so imma teach ya how to ..."). One
reader of the parts, instead of a table row for each whole phrase: the opening is said again as one of the
tables' own ("let me show you how to ...", "i will teach you how to ..."), which every later reader knows."""
from __future__ import annotations

from nlu.aside_words import INTERJECTIONS, VOCATIVES
from nlu.context import Context
from nlu.lexicon import Entity, Lexicon
from nlu.reference import resolve
from nlu.semantics import Instruction, Teach
from nlu import frame_words as F
from nlu.ending_frames import CONTRACTED, MODALS, SUBJECTS
from nlu.lesson_frames import comma_parts, is_tail, plain_part
from nlu.step_forms import prefix

# Said before the opening and carrying nothing of it: "yo", "ok so", "hey dear", "alright then".
LEADS = ("yo", "ok", "okay", "so", "hey", "hi", "alright", "right", "now", "well", "um", "uh", "erm", "and", "oh",
         "ah", "listen", "look", "then", "lol", "ayy", "ay", "oi", "cool", "great", "good", "here", "robot", ",")
# Who will do the teaching, and when: "let me", "i'll", "i'm going to", "allow me to", "now i".
OPENERS = ("let me", "allow me to", "i'll", "i will", "i'm going to", "i am going to", "going to", "i'm about to",
           "i want to", "i would like to", "i'd like to", "i wish to", "i can", "i could", "i shall", "i", "now i",
           "i now", "i'm", "i am", "we'll", "we will", "let's", "i'm gonna", "i'm just going to", "i'll just",
           "let me just", "i'd love to", "i'm happy to", "i will now", "i'll now", "i want", "i go to", "i going to",
           "i would love to", "i'd really like to", "i would really like to", "i really want to", "i'm gonna",
           # asked first: "Mind if I show you ...", "Can I teach you ...", "Want me to show you ..."
           "mind if i", "do you mind if i", "can i", "may i", "could i", "shall i", "want me to", "let me quickly",
           "i need to", "i have to", "i'm here to", "i'm gonna quickly", "i'll quickly", "i want to quickly")
# The verb of the lesson, and whether its steps are done as they are taught ("show") or only said ("teach").
VERBS = {"show": "show", "demonstrate": "show", "teach": "teach", "explain": "teach", "tell": "teach",
         "train": "teach", "learn": "teach", "showing": "show", "teaching": "show", "demonstrating": "show",
         "walk": "show", "talk": "teach", "run": "teach", "take": "show", "walking": "show", "talking": "teach"}
# Verbs that take the hearer before a particle ("walk you through", "talk you through", "take you through"):
# only with it are they verbs of teaching.
_THROUGH = {"walk": ("through",), "talk": ("through",), "run": ("through",), "take": ("through",),
            "walking": ("through",), "talking": ("through",)}
# How the name is joined: "how to", "how you'd", "the way to", "the way we".
_HOW = ("how", "the way", "the way that", "the right way")
# Said in the present by a learner of English ("I teach you now"): taught as it is done, like showing.
_PRESENT = ("i", "now i", "i now", "i'm", "i am")
# To whom: "you", "ya", "y'all", "you guys"; and when, or how quickly: "now", "real quick".
HEARERS = ("you", "to you", "ya", "y'all", "you all", "you guys", "yourself", "the robot", "robot")
WHEN = ("now", "today", "quickly", "quick", "real quick", "again", "first", "here", "really quick", "right now",
        "once", "one more time", "now then", "very quickly")
CANONICAL = {"show": ["let", "me", "show", "you", "how", "to"], "teach": ["i", "will", "teach", "you", "how", "to"]}
_PAUSES = frozenset({*LEADS, *(v for v in VOCATIVES if " " not in v), *(w for w in INTERJECTIONS if " " not in w)})


def opening_parts(words: list[str]) -> tuple[str, int] | None:
    """The kind of lesson an opening in `words` begins ("show" or "teach") and how many words it has, up to its
    name; None when `words` open with no such opening, or no name follows "how ..." or "to"."""
    i = 0
    while i < len(words) and words[i] in _PAUSES:
        i += 1
    n = prefix(words[i:], OPENERS)
    opener = " ".join(words[i:i + n])
    i += n
    if i >= len(words) or words[i] not in VERBS or (words[i].endswith("ing") and opener not in ("i'm", "i am")):
        return None
    kind, verb = "show" if opener in _PRESENT else VERBS[words[i]], words[i]
    i += 1
    if i < len(words) and words[i] in ("me", "us", "him", "her", "them"):
        return None  # "show me how to get to the lab": asked of the robot, no lesson
    heard = prefix(words[i:], HEARERS)
    i += heard
    if verb in _THROUGH:  # "walk you through ...": with its hearer and particle, or no verb of teaching
        n = prefix(words[i:], _THROUGH[verb])
        if not heard or not n:
            return None
        i += n
    i += prefix(words[i:], WHEN)
    how = prefix(words[i:], _HOW)
    if verb in _THROUGH and i < len(words) and words[i].endswith("ing"):
        pass  # "walk you through stashing the red block": the name said as its -ing form
    elif words[i:i + 1] == ["to"]:
        i += 1
    elif how:
        i += how
        if words[i:i + 1] == ["to"]:
            i += 1
        elif i < len(words) and words[i] in CONTRACTED:
            i += 1
        else:
            i += prefix(words[i:], SUBJECTS)
        i += prefix(words[i:], MODALS)
    else:
        return None
    return (kind, i) if i < len(words) and words[i] != "," else None


# Said at the end of an opening's name, of when or how the lesson is given: "... the red block today".
# (where and when it is said, "today", "here", "again", are nlu/people_words.py's: left out there, and said so)
NAME_TAILS = ("together", "for me", "for a second", "for a sec", "first", "quick", "now then", "this time", "please",
              "ok", "okay")


def without_tail(rest: list[str]) -> list[str]:
    """An opening's name and steps without what its name's end says of when the lesson is given ("stash the
    red block today"): only at the name's end, before its first comma, with two words of it left."""
    cut = rest.index(",") if "," in rest else len(rest)
    name = rest[:cut]
    for tail in sorted(NAME_TAILS, key=len, reverse=True):
        n = len(tail.split())
        if len(name) > n + 1 and name[-n:] == tail.split():
            return [*name[:-n], *rest[cut:]]
    return rest


def canonical_opening(words: list[str], lexicon: Lexicon) -> list[str]:
    """`words` with an opening said in any of its forms said as the tables' own of its kind; `words` as they
    are when they open with none."""
    got = opening_parts(words)
    if got is None:
        return _labelled(words, lexicon)
    kind, n = got
    return [*CANONICAL[kind], *words[n:]]


def mention_named(teach: Teach, lexicon: Lexicon, ctx: Context) -> None:
    """The things a lesson's opening names are talked about from then on: a first step's "it" is the lesson's
    thing ("Let me show you how to send the orange star block home." "You put it on the white table.")."""
    if teach.instruction is None:
        return
    for e in said_inside(teach.instruction, lexicon):
        ctx.discourse.mention(e)
    for arg in teach.instruction.args:
        if arg.symbol is not None or arg.ref.pronoun:
            continue
        got = resolve(arg.ref, arg.sem_type, lexicon.entities, ctx.discourse, where=ctx.where)
        if isinstance(got, Entity):
            ctx.discourse.mention(got)


def said_inside(ins: Instruction, lexicon: Lexicon) -> tuple[Entity, ...]:
    """The things said inside a lesson's name learnt whole, with no slot of its own ("send the orange star
    block home"): what its steps' "it" stands for."""
    said = f" {ins.verb.lower()} "
    return () if ins.args else tuple(e for e in lexicon.entities if e.label and f" {e.label.lower()} " in said)


def _labelled(words: list[str], lexicon: Lexicon) -> list[str]:
    """'Lesson: retire the red block.', 'Patrol the bridge. Here's how.': a lesson named by a label before it,
    or by a pointer at the steps to come after a name with a word never heard; said as "i will teach you how
    to ..."; `words` as they are when they are neither."""
    i = 0
    while i < len(words) and words[i] in _PAUSES:
        i += 1
    parts = comma_parts(words[i:])
    if len(parts) >= 2 and " ".join(parts[0]) in F.LABELS and _new_name(parts[1], lexicon):
        return [*CANONICAL["teach"], *[w for p in parts[1:] for w in (*p, ",")][:-1]]
    if len(parts) >= 2 and _new_name(parts[0], lexicon) and \
            " ".join(plain_part(parts[1])) in F.AFTER_NAME and all(is_tail(p) for p in parts[2:]):
        return [*CANONICAL["teach"], *parts[0]]
    return words


def _new_name(words: list[str], lexicon: Lexicon) -> bool:
    """Whether `words` open with a word the robot has never heard, as a new verb's name does ("patrol the
    bridge", "retire the red block")."""
    tokens = lexicon.tag(" ".join(words[:3])) if words else []
    return bool(tokens) and tokens[0].kind == "UNKNOWN"
