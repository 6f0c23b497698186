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
from nlu.ending_frames import CONTRACTED, MODALS, SUBJECTS
from nlu.step_forms import prefix

# Said before the opening and carrying nothing of it: "yo", "ok so", "hey dear", "alright then".
LEADS = ("yo", "ok", "okay", "so", "hey", "hi", "alright", "right", "now", "well", "um", "uh", "erm", "and", "oh",
         "ah", "listen", "look", "then", "lol", "ayy", "ay", "oi", "cool", "great", "good", "here", "robot", ",")
# Who will do the teaching, and when: "let me", "i'll", "i'm going to", "allow me to", "now i".
OPENERS = ("let me", "allow me to", "i'll", "i will", "i'm going to", "i am going to", "going to", "i'm about to",
           "i want to", "i would like to", "i'd like to", "i wish to", "i can", "i could", "i shall", "i", "now i",
           "i now", "i'm", "i am", "we'll", "we will", "let's", "i'm gonna", "i'm just going to", "i'll just",
           "let me just", "i'd love to", "i'm happy to", "i will now", "i'll now", "i want", "i go to", "i going to")
# The verb of the lesson, and whether its steps are done as they are taught ("show") or only said ("teach").
VERBS = {"show": "show", "demonstrate": "show", "teach": "teach", "explain": "teach", "tell": "teach",
         "train": "teach", "learn": "teach", "showing": "show", "teaching": "show", "demonstrating": "show"}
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
    kind = "show" if opener in _PRESENT else VERBS[words[i]]
    i += 1
    i += prefix(words[i:], HEARERS)
    i += prefix(words[i:], WHEN)
    if words[i:i + 1] == ["to"]:
        i += 1
    elif words[i:i + 1] == ["how"]:
        i += 1
        if i < len(words) and words[i] in CONTRACTED:
            i += 1
        else:
            i += prefix(words[i:], SUBJECTS)
        i += prefix(words[i:], MODALS)
    else:
        return None
    return (kind, i) if i < len(words) and words[i] != "," else None


def canonical_opening(words: list[str]) -> list[str]:
    """`words` with an opening said in any of its forms said as the tables' own of its kind; `words` as they
    are when they open with none."""
    got = opening_parts(words)
    if got is None:
        return words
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
