"""Lessons in people's words: the frames that open, end or make a whole lesson (nlu/words.py's tables), and the
name and things of a verb never heard before ("tidy the Beta desk" -> tidy(?x), "swap the blocks")."""
from __future__ import annotations

import re
from dataclasses import replace

from nlu import frame_words as F
from nlu import words as W
from nlu.context import Context
from nlu.ending_frames import SUBJECTS, before_how, how_frame, modal_at, named_end, pointer_at
from nlu.lesson_frames import (
    aside_tail, as_typed, comma_parts, ending_alone, evaluation_alone, ending_parts, is_done, is_tail, lesson_aside, opening_after_lead,
    steps_to_come, without_pointer,
)
from nlu.lesson_steps import ENDS, end_at, line_steps, place_alone, steps_start
from nlu.lesson_names import NAME_ARTICLES, POINTING, more_than_built_in, without_article
from nlu.named_endings import pointed_ending
from nlu.opening_forms import canonical_opening, without_tail
from nlu.noun_names import EVALUATIONS, noun_name, remark, thing_named
from nlu.lexicon import SKIPPED_KINDS, Lexicon, Token, getAllLemmas
from nlu.parser import parse
from nlu.people_words import without_people
from nlu.phrase_prefix import opening_length as _prefix  # how many words of a table's phrase open the words
from nlu.semantics import Again, Cannot, Social, Instruct, Instruction, Teach, TeachEnd, Utterance
from nlu.step_orders import in_order
from nlu.step_forms import base_name, echoes_the_tool_verb, lesson_words
from nlu.taught import action_name
from nlu.split_names import movable, split_name
from sim2d.catalog import TOOL_USES

# What may open an utterance before a lesson's frame: "OK, so, now I'll teach you ...".
_LEAD = frozenset({"ok", "okay", "so", "alright", "now", "right", "and", "well", "um", "uh", ",", "hey", "robot",
                   "great", "good", "next", "then", "oh", "cool", "also", "please", "hi", "hello", "listen", "lol"})
# Where the things a verb acts on may start: the verb's name is what comes before.
_ARG_START = frozenset({"DET", "NAME", "ADJ", "OTHER", "NOUN", "PRONOUN", "SOMETHING", "TO", "FROM", "WITH", "ON",
                        "AT", "FOOD", "GENERIC", "ONE", "NUM", "DIRECTION"})
# Kinds a name's first word may be: a verb, known, taught or not.
_VERB_LIKE = ("UNKNOWN",)
# Built-in frames that name only part of what they need ("set the table" is no putting down: it names no place).
_NEEDS = {"placeObject": 2, **{u.action: 2 for u in TOOL_USES}}
# Built-in verbs of meals, not things: said of things ("swap the soda for the milk", "serve the milk"), they
# name a new action on them, as a taught verb beats the built-in reading when it is used (nlu/parser.py). A bare
# noun after one is its name's ("change table for the blue block").
_ON_MEALS = ("V_SWAP", "V_DELIVER")
def read_lesson(text: str, lexicon: Lexicon, ctx: Context) -> Utterance | None:
    """The lesson frame `text` is said in, as a Teach, a TeachEnd or an Again; None when it is none."""
    if ctx.teaching and lesson_aside(lesson_words(text)):
        return Teach(None)  # "Are you ready?": said to the learner, no step; the lesson going on answers it
    words = lesson_words(text)
    if not ctx.teaching:  # "Lesson: retire ...", "Patrol the bridge. Here's how.": said as the tables' own
        words = canonical_opening(words, lexicon)
    words = _without_preamble(words, lexicon)
    if not ctx.teaching:  # "yo lemme show u how to ...", "I show you how you ...": said as the tables' own
        words = canonical_opening(words, lexicon)
    if not ctx.teaching and _OPENING_KINDS.get(" ".join(words[:_prefix(words, _OPENINGS)]), "watch") == "watch":
        words = opening_after_lead(words, _OPENINGS)  # "Quick, here's how you ...", "Watch closely, this is how we ..."
    while words and words[-1] == ",":
        words = words[:-1]
    joined = " ".join(w for w in words if w != ",")
    if not joined:
        return None
    if ctx.teaching and (joined in W.LESSON_DONE or evaluation_alone(words)):
        return TeachEnd(None)  # "that's it", and "ez" or "piece of cake" said alone after the steps
    if joined in W.AGAIN_PHRASES and not ctx.teaching:
        return Again()
    if not ctx.teaching and ending_alone(lesson_words(text)):
        return Social(NOT_LEARNING)  # "That's it, thanks!" with no lesson going on: told so, never a silent "OK."
    n = end_at(words) if ctx.teaching else _prefix(words, ENDS)  # with none going on, "this is how we" opens
    if n and (ctx.teaching or " ".join(words[:n]) not in _OPENING_KINDS):
        ended = _ending(words[n:], lexicon, ctx)
        if ctx.teaching or not isinstance(ended, TeachEnd) or ended.instruction is not None:
            return ended
    if ctx.teaching:  # "put it on the bench, done", "go to the pond and that's how you circle the pond"
        last = _step_then_end(words, lexicon, ctx)
        if last is not None:
            return last
    if ctx.teaching:
        ended = _loose_ending(words, lexicon, ctx) or pointed_ending(words, lexicon, ctx, line_steps, phrase_reading)
        if ended is not None:
            return ended
    n = _prefix(words, _OPENINGS)
    if n and words[n - 1] == "to" and place_alone(words[n:], lexicon):
        return None  # "Then to bridge.": a going said without its verb, no lesson named
    if n:
        kind = _OPENING_KINDS[" ".join(words[:n])]
        if words[n - 1] == "how":  # "let me show you how we'd store ...": who does it is no part of the name
            n += max(0, how_frame(["how", *words[n:]]) - 1)
        elif words[n - 1] in SUBJECTS:  # "watch how I would store ...": nor how they do it
            n += modal_at(words, n)
        return _opening(kind, without_tail(words[n:]), lexicon, ctx)  # "... the red block today"
    n = _prefix(words, (*W.LESSON_SAY, *F.MORE_SAY))
    if n:
        return _said_means(words[n:], lexicon, ctx)
    return _means(words, lexicon, ctx)


NOT_LEARNING = "I was not learning anything; say 'I will teach you how to do something.'"
_OPENING_KINDS = {**F.SHOW_OPENINGS, **F.MORE_OPENINGS, **W.LESSON_OPENINGS, **F.WATCH_OPENINGS}
_OPENINGS = tuple(_OPENING_KINDS)


def _loose_ending(words: list[str], lexicon: Lexicon, ctx: Context) -> Utterance | None:
    """An ending in people's words, after any last steps: "That's it, thanks!", "ok that's basically it",
    "Then go to the farm! That's a visit!"; an aside to the learner ("Are you ready?") is no step (a Teach
    without a name, which the lesson going on answers). None: neither."""
    if lesson_aside(words):
        return Teach(None)
    got = ending_parts(words, ctx.lesson_words)
    if got is None:
        return None
    before, named, _ = got
    said = _ending(named[end_at(named) or pointer_at(named):], lexicon, ctx) if named else TeachEnd(None)
    steps = line_steps(before)[0] if before else ()
    return replace(said, steps=steps) if isinstance(said, TeachEnd) else said


def _without_preamble(words: list[str], lexicon: Lexicon) -> list[str]:
    """The words after what may open a line before a lesson's frame: "OK, so, now ...", "Can I teach you
    something? ..." (a part up to a comma that is small talk before a lesson)."""
    while True:
        while words and words[0] in _LEAD:
            words = words[1:]
        cut = words.index(",") if "," in words else -1
        if cut <= 0 or " ".join(words[:cut]) not in W.LESSON_PREAMBLES:
            return words
        if " ".join(words[:cut]) in _OPENING_KINDS and all(  # "Let me show you something, love.": it opens
                is_tail(p) or aside_tail(p, lexicon) and not _prefix(p, _OPENINGS) for p in comma_parts(words[cut + 1:])):
            return words[:cut]
        words = words[cut + 1:]


def _step_then_end(words: list[str], lexicon: Lexicon, ctx: Context) -> Utterance | None:
    """The last steps and the ending in one line: a TeachEnd with those steps; None when no ending closes it."""
    steps, ended, name = line_steps(words)
    # what carries nothing, said as if a step: "thanks", or "bang!" after hitting
    steps = tuple(s for k, s in enumerate(steps) if s not in W.STEP_TAILS
                  and not (k and echoes_the_tool_verb(steps[k - 1].split(), s, lexicon)))
    if not ended or not steps:
        return None
    said = _ending(name, lexicon, ctx)
    return replace(said, steps=steps) if isinstance(said, TeachEnd) else said




def _ending(rest: list[str], lexicon: Lexicon, ctx: Context) -> Utterance:
    parts = comma_parts(rest)
    if len(parts) > 1 and all(is_tail(p) or is_done(p) for p in parts[1:]):
        rest = parts[0]  # "that's how we fix the car, got it?": what follows the name is no part of it
    name = base_name([w for w in rest if w != ","])
    if not name or " ".join(name) in W.LESSON_NOT_NAMES:
        return TeachEnd(None)
    got = phrase_reading(name, lexicon, ctx, "TEACH_END")
    own = set(ctx.lesson_words)
    if ctx.teaching and not isinstance(got, Instruction) and own and all(w in own for w in name):
        return TeachEnd(None)  # the lesson's own words, said loosely: "that's how we do the paper round"
    thing = noun_name(rest, lexicon) if not isinstance(got, Instruction) else None  # "that's called red shuffle"
    return TeachEnd(thing) if thing else got if isinstance(got, Cannot) else TeachEnd(got)


def _opening(kind: str, rest: list[str], lexicon: Lexicon, ctx: Context) -> Utterance | None:
    if kind == "show" and (not [w for w in rest if w != ","] or rest[0] == ","):
        kind = "watch"  # "Watch me." / "Let me show you." alone (or with a remark): the steps come, the ending names them
    rest = before_how(rest)
    if kind == "how":  # "See how I'd stow a block.": a lesson only when who does it follows
        n = how_frame(["how", *rest])
        if not n:
            return None
        kind, rest = "show", rest[n - 1:]
    elif how_frame(rest):  # "Watch how we tidy away a block:", "I'll show you how we'd ...": named as it opens
        kind, rest = "show" if kind == "watch" else kind, rest[how_frame(rest):]
    if kind in ("show", "teach") and rest[:1] == ["to"]:  # "I want to teach you to tidy up"
        rest = rest[1:]
    if kind == "watch":
        steps, ended, name = line_steps(rest)
        steps = tuple(s for s in steps if s not in F.OPENING_ASIDES)  # "Watch, please: ..."
        ins = phrase_reading(base_name(name), lexicon, ctx, "TEACH_END") if name else None  # "called chilling"
        pointed = _pointed_name(steps[:1], lexicon, ctx) if ins is None else None
        if pointed is not None:  # "watch!! this is a bunny hop": the lesson to come, named
            return Teach(pointed, while_doing=len(steps) == 1, steps=steps[1:], ends=ended and len(steps) > 1)
        steps = tuple(s for s in steps if not remark(s.split()))  # "Watch me, this is super easy."
        # "Watch: this is how you tidy up." names the lesson to come: an ending with no steps before it ends none
        return Teach(ins if isinstance(ins, Instruction) else None, while_doing=not steps, steps=steps,
                     ends=ended and bool(steps))
    cut = steps_start(rest)
    name, people = without_people(base_name(without_pointer(rest[:cut])), lexicon)  # "for Sam", "Maria's desk"
    # "..., if you would", "..., sweetheart, it's ever so easy": a part after the name that is no step
    steps_words = [w for p in comma_parts(in_order(rest[cut:], lexicon)) if not aside_tail(p, lexicon) for w in (*p, ",")]
    steps, ended, _ = line_steps(steps_words)
    pointed = steps_to_come(steps)  # "To tidy up, do this:": the steps come next
    steps = () if pointed else steps
    if kind == "define" and not steps and not pointed and (rest[:1] == ["to"] or not name):
        return None
    if not name:
        return None
    ins = phrase_reading(name, lexicon, ctx, "SHOW" if kind == "show" else "TEACH")
    if not isinstance(ins, Instruction) and kind in ("show", "teach") and name[0] in NAME_ARTICLES:  # "my morning walk"
        ins = thing_named(name, lexicon) or ins
    if ins is None:
        return None
    if isinstance(ins, Cannot):
        return ins
    return Teach(ins, while_doing=kind == "show" and not steps, steps=steps, ends=ended,
                 whole=kind == "define" and bool(steps) and not ended, skipped=tuple(people))


def _pointed_name(steps: tuple[str, ...], lexicon: Lexicon, ctx: Context) -> Instruction | None:
    """'this is a bunny hop', 'here's the switcheroo': a step that only points at a name never heard, which is
    the name of the lesson to come; None when the step is no such pointing."""
    words = [F.ENDING_SPELLINGS.get(w, w) for w in steps[0].split()] if steps else []
    n = _prefix(words, POINTING)
    name = words[n:]
    said = name
    if not n and len(words) > 1 and words[0].endswith("ing") and lexicon.tag(words[0])[0].kind == "UNKNOWN":
        n, said, name = 1, words, base_name(words)  # "Watch: seating the bolt.": the name, as its -ing form
    if not n or not name or not any(t.kind == "UNKNOWN" for t in lexicon.tag(" ".join(said))) or \
            name[-1] in EVALUATIONS:  # "this is super easy": how the lesson is, not its name
        return None
    ins = phrase_reading(name, lexicon, ctx, "TEACH")
    return ins if isinstance(ins, Instruction) else thing_named(name, lexicon)  # "a trick called red shift"


def _said_means(rest: list[str], lexicon: Lexicon, ctx: Context) -> Utterance | None:
    """'when I say tidy, I mean ...'"""
    cut = next((i for i in range(1, len(rest)) if rest[i] == "," or _prefix(rest[i:], W.LESSON_MEAN)), None)
    if cut is None:
        return None
    after = rest[cut:]
    after = after[1:] if after[0] == "," else after
    after = after[_prefix(after, W.LESSON_MEAN):]
    return _whole(rest[:cut], after, lexicon, ctx)


def _means(words: list[str], lexicon: Lexicon, ctx: Context) -> Utterance | None:
    """'tidy means ...', 'to tidy the desk means ...'"""
    for i in range(1, len(words)):
        n = _prefix(words[i:], W.LESSON_MEANS)
        if n and words[i - 1] != ",":
            name = words[1:i] if words[0] == "to" else words[:i]
            return _whole(base_name(name), words[i + n:], lexicon, ctx)
    return None


def _whole(name: list[str], after: list[str], lexicon: Lexicon, ctx: Context) -> Utterance | None:
    """A lesson in one utterance: its name, then its steps."""
    steps, ended, _ = line_steps(in_order(after, lexicon))  # "the soda, grab it": one step, its thing first
    if not name or not steps:
        return None
    ins = phrase_reading([w for w in name if w != ","], lexicon, ctx, "TEACH")
    if ins is None or isinstance(ins, Cannot):
        return ins
    if steps_to_come(steps):  # "When I say bring home a block, I mean this:": a lesson opened, its steps to come
        return Teach(ins)
    return Teach(ins, steps=steps, ends=ended, whole=not ended)


def _content(name: list[str], lexicon: Lexicon) -> list[Token]:
    return [t for t in as_typed(lexicon.tag(" ".join(name))) if t.kind not in SKIPPED_KINDS + ("COMMA", "SEQ")]


def _name_words(name: list[str], lexicon: Lexicon) -> list[Token]:
    """A new name's words as typed, a skipped word inside it kept ("fix the robot car"), none at its ends."""
    tokens = [t for t in as_typed(lexicon.tag(" ".join(name))) if t.kind not in ("COMMA", "SEQ")]
    kept = [i for i, t in enumerate(tokens) if t.kind not in SKIPPED_KINDS]
    return tokens[kept[0]: kept[-1] + 1] if kept else []


def phrase_reading(name: list[str], lexicon: Lexicon, ctx: Context, frame: str) -> Instruction | Cannot | None:
    """What a lesson is called: an instruction the robot has words for ("retrieve something from the Alpha
    desk"), or a verb it has never heard, its things after it ("tidy the Beta desk"); None: neither."""
    tokens = _content(name, lexicon)
    if not tokens or " ".join(t.text for t in tokens) in W.LESSON_NOT_NAMES:
        return None
    if not any(t.kind == "UNKNOWN" for t in tokens):
        said = parse(" ".join(name), [Token(frame, frame.lower()), *tokens], lexicon)
        if isinstance(said, Cannot):
            # a built-in word with more after it is a phrase of its own: "stop by the shop", not "stop"
            return (new_verb(_name_words(name, lexicon), lexicon, ctx) if len(tokens) > 1 else None) or said
        ins = getattr(said, "instruction", None)
        if isinstance(ins, Instruction) and len(ins.args) >= _NEEDS.get(ins.action, 0):
            # "pass me the screwdriver", "make the meal four" (no such meal here): a phrase of its own
            own = more_than_built_in(tokens, ins, lexicon) and new_verb(_name_words(name, lexicon), lexicon, ctx)
            return own or ins
    return new_verb(_name_words(name, lexicon), lexicon, ctx)


def new_verb(tokens: list[Token], lexicon: Lexicon, ctx: Context) -> Instruction | None:
    """A verb never heard: the words up to the first of its things that this world has are its name; with
    none, the whole phrase is ("swap the blocks", "set the table"). A built-in verb alone is no new name."""
    # a noun said as a verb takes a particle or its things after it: "dish up the grapes", "plate the fries"
    noun_verb = bool(tokens) and tokens[0].kind == "NOUN" and len(tokens) > 1 and tokens[1].kind in ("UP", "DOWN", "DET", "FROM")
    # a word of the robot's own that English has as a verb opens a phrase too: "go on an adventure"
    verb_word = bool(tokens) and "VERB" in getAllLemmas(tokens[0].text.split()[0])
    bare = without_article(tokens)  # "a sweet treat", "the bunny hop": a thing's name, said without its article
    if bare is not None and not verb_word:
        return new_verb(bare, lexicon, ctx)
    if not tokens or tokens[0].kind not in _VERB_LIKE and not tokens[0].kind.startswith("V_") and not noun_verb \
            and not verb_word:
        return None
    # a thing's phrase starts after the name, not inside another phrase ("set the | table" is no split)
    starts = [i for i in range(1, len(tokens)) if tokens[i].kind in _ARG_START and (tokens[i - 1].kind not in _ARG_START
                                                                                    or i == 1 and noun_verb)]
    if len(tokens) > 2 and tokens[1].kind == "FROM" and tokens[2].kind in _ARG_START:
        starts = sorted({*starts, 2})  # a particle that is no place's: "drop off the red block at the desk"
    for k in (*starts, len(tokens)):
        name = tokens[:k]
        inside = split_name(tokens, starts, lambda t: _things([x for x in t if x.kind not in SKIPPED_KINDS], lexicon, ctx),
                            lambda arg: movable(arg, lexicon), _said_word, action_name) if k == len(tokens) else None
        if inside is not None:  # "put a block to sleep": the thing said inside the name (nlu/split_names.py)
            return inside
        if all(t.kind.startswith("V_") or t.kind in ("UP", "DOWN") for t in name) and _built_in(name, lexicon) and not (
                len(name) == 1 and name[0].kind in _ON_MEALS and k < len(tokens) and tokens[k].kind != "NOUN"):
            continue  # "set" alone is putting down; "pick up" picking up
        args = _things([t for t in tokens[k:] if t.kind not in SKIPPED_KINDS], lexicon, ctx)
        if args is None:
            continue
        words = [w for t in name for w in _said_word(t)]
        return Instruction(action_name(words), args, verb=" ".join(words))
    return None


def _said_word(t: Token) -> list[str]:
    return ((t.said or t.text).lower() if t.kind == "UNKNOWN" else t.text).split()


def _built_in(name: list[Token], lexicon: Lexicon) -> bool:
    """Whether a verb and its particle are one the robot has, taught or built in ("pick up", "set down"): a
    taught or built-in verb with a particle its grammar does not take is a new name's start ("tidy up" when
    "tidy" is taught, "set up the desk")."""
    if len(name) == 1:
        return True
    return isinstance(parse("", [*name, Token("SOMETHING", "something")], lexicon), Instruct)


def _things(rest: list[Token], lexicon: Lexicon, ctx: Context) -> tuple | None:  # type: ignore[type-arg]
    """The things after a new verb's name, as its slots; None when they are not things of this world (the
    words of its things are the world's own: the parse takes no unknown word). Where the things are now does
    not matter: the lesson is about the world as it was when it began."""
    if not rest:
        return ()
    # "deliver one block": a count of one before a thing's words is its article
    rest = [Token("DET", "a") if t.kind == "ONE" and rest[k + 1:k + 2] and rest[k + 1].kind in ("NOUN", "ADJ", "NAME")
            else t for k, t in enumerate(rest)]
    said = parse("", [Token(W.TAUGHT_KIND, "?"), *rest], lexicon)
    return said.instruction.args if isinstance(said, Instruct) else None


__all__ = ["read_lesson", "phrase_reading", "new_verb", "Again"]
