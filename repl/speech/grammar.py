"""What the recogniser listens for, made from the same lexicon and lark grammar as the parser.

The JSGF grammar for pocketsphinx follows nlu/grammar.lark rule by rule (repl/speech/jsgf_rules.py, weighed
by the tables here): each lark rule becomes a JSGF rule, and each terminal (NAME, NOUN, V_GO, ...) becomes
the alternatives of the lexicon's phrases of that kind, so "peanut butter" and "i mean" are heard as the
phrases they are. Beside the sentences sits a
word loop over the whole vocabulary, weighted low, for what the frames do not cover (a false start in
the middle: "pass me the green, ah, no, ah, red box"). Vosk gets the word list.

Numbers the parser knows as digits ("25") are listened for as spoken words ("twenty five") and written
back as digits afterwards.
"""
from __future__ import annotations

import hashlib
from functools import lru_cache
import re
from dataclasses import dataclass, field
from importlib import resources
from typing import Callable

from lark import Tree
from lark.exceptions import GrammarError
from lark.load_grammar import GrammarBuilder

from nlu.confirm import NO, YES
from nlu.lexicon import Lexicon
from nlu.words import GENERAL_NOUNS, STOP_WORDS
from sim2d.catalog import TENS as _TENS, TOOL_USES, number_in_words as number_words  # 25 -> "twenty five"
from repl.speech.jsgf_rules import CannotFollow, Tuning, jsgf_rules

# The most times a repeated part (`mod*`, `edit+`) is listened for: "the big red block", "no, sorry".
MAX_REPEAT = 2
REPEAT_WEIGHT = 0.3

# Relative weights of phrases among the others of their kind: "the" is far commoner than "that", "this",
# "a" or "an", and espeak's "the" is often heard as one of them without it. Others weigh 1.
PHRASE_WEIGHTS = {("the",): 30.0}

# The everyday variants of the robot's words (nlu/words.py) are understood when typed, but only the commoner
# ones are listened for: with all of them, "go" was heard as "roll", "go to" as "nope to", "i mean try" as
# "i mean it drive" and "thank you" as "set a cube". A kind listed here is heard only as these phrases
# (those the lexicon has); other kinds as all of theirs.
COMMON_PHRASES = {
    "EDIT": {"sorry", "i'm sorry", "excuse me", "oops", "i mean", "that is", "actually", "i guess", "i meant",
             "rather", "no wait", "hang on", "hold on", "make that", "my mistake", "sorry i meant"},
    "V_GO": {"go", "drive", "head", "navigate", "travel", "walk"},
    "V_GRASP": {"grab", "grasp", "take"},
    "V_GIVE": {"pass", "get", "hand", "give", "bring"},
    "V_TOOL": {v for use in TOOL_USES for v in (use.verb, *use.heard_verbs)},
    "V_USE": {"use", "try"},
    "V_DELIVER": {"deliver", "make", "serve"},
    "V_PUT": {"put", "place", "drop"},
    "V_STOP": set(STOP_WORDS),
    "V_SWAP": {"swap", "switch", "change"},
    "CANCEL": {"never mind", "cancel that", "scratch that", "forget it", "forget that", "forget about it"},
    "RESUME": {"go on", "continue", "carry on", "keep going"},
    "THEN": {"then", "and then"},
    "ONE": {"one"},
    "DET": {"the", "a", "an"},
    "FROM": {"from", "out of"},
    "ON": {"on", "onto"},
    "SKIP": {"could you", "can you", "would you", "could you please", "can you please", "would you please",
             "please", "robot", "i'd like you to", "i want you to", "i need you to", "let's", "just", "now"},
}

# What a world must have for a lark rule to be listened for in it (any one of these): moves by grid steps
# only on a grid, turns by direction where the robot is steered, meals only in a kitchen, tool frames only
# among tools. Elsewhere "turn it with the socket" was heard as "thirty two not socket" and "i mean try
# the pliers" as "i mean eight to right not pliers": a bare number or direction the world cannot use took
# the words. Typed, they are still read (and answered).
NEEDS: dict[str, frozenset[str]] = {
    "move": frozenset({"grid"}), "amount": frozenset({"grid"}), "amount_part": frozenset({"grid"}),
    "dir": frozenset({"grid", "motion"}),
    "meal": frozenset({"meal"}), "deliver": frozenset({"meal"}), "define_meal": frozenset({"meal"}),
    "tool": frozenset({"tool"}), "with_pp": frozenset({"tool"}),
}

# Relative weights of a rule's alternatives, by the name of the rule (or alias) an alternative is: the
# rare ones (a contrast, a negation, a sequence, teaching) weigh less than a plain instruction or a
# correction, so they do not take its words. Others weigh 1.
ALTERNATIVE_WEIGHTS: dict[str, float] = {
    "sequence": 0.3, "contrast": 0.2, "negation": 0.2, "teaching": 0.1,
    "to_pp": 0.3, "move_said_without_verb": 0.05,
}

# How likely an optional part is after a given part of a rule, where it is not even odds: (rule, the part it
# follows) -> its weight against 1 for its absence. What follows the body of a sentence (editing terms,
# what is rejected) is rarer than nothing: "put it down" was heard as "put it no wait".
OPTIONAL_AFTER: dict[tuple[str, str], float] = {("start", "body"): 0.1}

# How much likelier a thing's noun (or "one") is after its name or descriptors than nothing: "the Beta desk"
# is said far more often than "the Beta", and at even odds the noun's sounds, in a voice the model hears
# poorly, went to words that may follow a name: "actually go to the other desk" was heard as "actually get
# the beta out of it", "actually use the hammer" as "actually cube not from it", "go to the beta desk" as
# "walk to the beta please". Heard with or without it, a name means the same thing. Sentences right (tuned,
# held-out, unseen voices): 416/480, 105/126, 75/96 at 1; 417, 107, 75 at 4; 418, 109, 76 at 10; 419, 110,
# 77 at 30.
HEAD_AFTER_NAME = 30.0


# The answers to "Did you say ...?" (nlu/confirm.py), listened for alone beside the robot's sentences,
# weighted low so that they do not take a sentence's words.
ANSWER_WEIGHT = 0.1

# Requests and politeness around an instruction ("could you ... please"): listened for before and after
# it, weighted low so they do not take the instruction's own words.
SKIP_WEIGHT = 0.05


def spoken(phrase: tuple[str, ...]) -> tuple[str, ...]:
    """How a phrase of the lexicon is said: digits as number words."""
    out: list[str] = []
    for w in phrase:
        out.extend(number_words(int(w)).split() if w.isdigit() and int(w) <= 100 else [w])
    return tuple(out)


def written(words: list[str]) -> str:
    """The heard words as the parser reads them: as heard. The parser reads number words itself
    (nlu/numbers.py: "twenty five" is 25, "meal number three" meal 3)."""
    return " ".join(words)


def _numbers(values: set[int]) -> str:
    """The number words for these values, the tens factored out ("( twenty | thirty ) [ one | two ... ]")
    rather than a hundred alternatives: the same sentences, in a far smaller search."""
    alts = [number_words(n) for n in sorted(values) if n < 20 or n == 100]
    units = [number_words(u) for u in range(1, 10)]
    full = [t for t in range(2, 10) if all(t * 10 + u in values for u in range(10))]
    if full:
        alts.append(f"( {' | '.join(_TENS[t] for t in full)} ) [ {' | '.join(units)} ]")
    alts += [number_words(n) for n in sorted(values) if 20 <= n < 100 and n // 10 not in full]
    return " | ".join(alts)


@dataclass
class SpeechGrammar:
    """The language one lexicon allows, in the forms the engines take."""

    jsgf: str  # a JSGF grammar for pocketsphinx
    words: list[str]  # every word it can hear, for Vosk and the dictionary check
    missing: list[str] = field(default_factory=list)  # words left out: the engine cannot say them
    key: str = ""  # changes when the vocabulary changes
    structured: bool = True  # False when the lark grammar could not be followed (word loop only)
    fallback: str = ""  # why the lark grammar could not be followed, when it could not

    def fallback_message(self) -> str | None:
        """What the person is told when only the word loop is listened for, because the lark grammar could
        not be followed; None otherwise."""
        if not self.fallback:
            return None
        return (f"speech: the parser's grammar could not be turned into a speech grammar ({self.fallback}), so "
                f"any string of the robot's words is listened for instead, which is heard far less accurately.")


def features(lexicon: Lexicon, grid: bool | None = None) -> frozenset[str]:
    """What the world has that NEEDS asks for: a grid, steering, and the sem types of its things. A world
    not told of (grid None) has everything: every frame of the lark grammar is listened for."""
    if grid is None:
        return frozenset(n for need in NEEDS.values() for n in need)
    return frozenset({e.sem_type for e in lexicon.entities} | ({"grid"} if grid else set())
                     | ({"motion"} if getattr(lexicon, "motion", False) else set()))


def vocabulary_key(lexicon: Lexicon, grid: bool | None = None) -> str:
    """Changes whenever the lexicon's phrases or their kinds do (a new world, a taught word), or what the
    world has."""
    text = "\n".join(f"{' '.join(p)}\t{k}" for p, k in sorted(lexicon.phrases.items()))
    text += "\n" + " ".join(sorted(features(lexicon, grid)))
    return hashlib.sha1(text.encode()).hexdigest()


def phrases_by_kind(lexicon: Lexicon, known: Callable[[str], bool] | None = None) -> tuple[dict[str, list[tuple[str, ...]]], list[str]]:
    """The spoken phrases of each terminal kind, without those the engine's dictionary lacks; and those of
    the lacking words the person can do something about: the world's and taught ones. The robot's own
    everyday variants the dictionary lacks ("belay that", "pls") are left out without a word."""
    by_kind: dict[str, list[tuple[str, ...]]] = {}
    missing: set[str] = set()
    own = _fixed_words()
    for phrase, kind in lexicon.phrases.items():
        said = spoken(phrase)
        lost = [w for w in said if known is not None and not known(w)]
        if lost:
            missing.update(w for w in lost if w not in own)
            continue
        if said not in by_kind.setdefault(kind, []):
            by_kind[kind].append(said)
    return by_kind, sorted(missing)


@lru_cache(maxsize=1)
def _fixed_words() -> frozenset[str]:
    """The words of the robot's own fixed English, whatever the world."""
    return frozenset(w for p in Lexicon([]).phrases for w in spoken(p))


def build(lexicon: Lexicon, known: Callable[[str], bool] | None = None, grammar_text: str | None = None,
          loop: bool = False, grid: bool | None = None) -> SpeechGrammar:
    """The speech grammar for this lexicon. `known(word)` says whether the engine can pronounce a word;
    `grid`, whether the world is moved about in grid steps (its spec has a grid): given, only the frames
    the world can use are listened for (NEEDS); None, all of them.
    The sentences of the lark grammar, or (`loop`, or when the lark grammar cannot be followed) a loop over
    every word: far less accurate, as the recogniser then strings short words together freely."""
    by_kind, missing = phrases_by_kind(lexicon, known)
    answers = [a for a in YES + NO if known is None or all(known(w) for w in a.split())]
    words = sorted({w for ps in by_kind.values() for p in ps for w in p} | {w for a in answers for w in a.split()})
    key = vocabulary_key(lexicon, grid)
    if not words:
        return SpeechGrammar("", [], missing, key, structured=False)
    rules, fallback = _sentence_rules(lexicon, by_kind, grammar_text, grid)
    structured = rules is not None and not loop
    if structured:
        body = _utterance(by_kind, answers, rules)
    else:
        body = [f"public <utterance> = ( {' | '.join(_token(w) for w in words)} )+;"]
    jsgf = "\n".join(["#JSGF V1.0;", "", "grammar doinstead;", "", *body]) + "\n"
    return SpeechGrammar(jsgf, words, missing, key, structured=structured, fallback=fallback)


def _sentence_rules(lexicon: Lexicon, by_kind: dict[str, list[tuple[str, ...]]], grammar_text: str | None,
                    grid: bool | None) -> tuple[dict[str, str] | None, str]:
    """The lark grammar's rules as JSGF rules for this world, or None and why they could not be made."""
    things = _descriptions(lexicon, by_kind)
    text = grammar_text or resources.files("nlu").joinpath("grammar.lark").read_text()
    unheard = {r for r, need in NEEDS.items() if not need & features(lexicon, grid)}
    try:
        rules = jsgf_rules(_lark_rules(text), _terminal_bodies(by_kind), {"np": things} if things else {}, unheard,
                           _tuning())
    except CannotFollow as err:  # a grammar being edited, say: the word loop, and the person is told why
        return None, str(err)
    return rules, ""


def _utterance(by_kind: dict[str, list[tuple[str, ...]]], answers: list[str], rules: dict[str, str]) -> list[str]:
    """The JSGF lines of what is listened for: a sentence of the rules, a request around it, or an answer."""
    lines = []
    skip = _alts(by_kind.get("SKIP", []), "SKIP") if by_kind.get("SKIP") else ""
    sentence = "[ <lead> ] <start> [ <lead> ]" if skip else "<start>"
    if answers:
        lines.append(f"public <utterance> = ( /1/ {sentence} | /{ANSWER_WEIGHT:g}/ <answer> );")
        lines.append(f"<answer> = {' | '.join(' '.join(_token(w) for w in a.split()) for a in answers)};")
    else:
        lines.append(f"public <utterance> = {sentence};")
    if skip:
        # "could you ... please": heard around the sentence, never instead of its words
        lines.append(f"<lead> = /1/ <NULL> | /{SKIP_WEIGHT:g}/ <T_SKIP>;")
        lines.append(f"<T_SKIP> = {skip};")
    return lines + [f"<{name}> = {body};" for name, body in rules.items()]


def _descriptions(lexicon: Lexicon, by_kind: dict[str, list[tuple[str, ...]]]) -> str:
    """How the things of the world are described, one alternative per thing: its names and descriptors in
    order, each optional, then its noun or "one" ("the red square block", "the square one", "the Alpha
    desk", "the workbench"). Tighter than any modifier before any noun, which the recogniser strays in."""
    sayable = {p[0] for ps in by_kind.values() for p in ps if len(p) == 1}
    said = {p for ps in by_kind.values() for p in ps}  # a name of several words ("seven up") is said whole
    alts: list[str] = []
    for e in lexicon.entities:
        if lexicon.phrases.get((e.kind,)) != "NOUN" or e.kind not in sayable:
            continue
        mods = [m for m in dict.fromkeys(e.names + e.descriptors)
                if lexicon.phrases.get(tuple(m.split())) in ("NAME", "ADJ") and tuple(m.split()) in said][:3]
        head = f"( {_token(e.kind)} | one )" if ("one",) in lexicon.phrases and "one" in sayable else _token(e.kind)
        options = [_token(e.kind)]
        if mods:
            # every ordered, non-empty choice of the modifiers, then the head (which may be left out)
            chains = [" ".join(_token(w) for m in mods[i:j] for w in m.split())
                      for i in range(len(mods)) for j in range(i + 1, len(mods) + 1)]
            options.append(f"( {' | '.join(chains)} ) ( /1/ <NULL> | /{HEAD_AFTER_NAME:g}/ {head} )")
        alt = " | ".join(options)
        if alt not in alts:
            alts.append(alt)
    general = [n for t, n in GENERAL_NOUNS.items()
               if any(e.sem_type == t for e in lexicon.entities) and n in sayable]  # "the tool"
    alts += [_token(n) for n in general]
    kinds = list(dict.fromkeys([*(e.kind for e in lexicon.entities
                                  if lexicon.phrases.get((e.kind,)) == "NOUN" and e.kind in sayable), *general]))
    if by_kind.get("OTHER") and kinds:  # "the other one", "a different desk"
        heads = [*map(_token, kinds), *(["one"] if ("one",) in lexicon.phrases and "one" in sayable else [])]
        alts.append(f"<T_OTHER> ( {' | '.join(heads)} )")
    if not alts:
        return ""
    det = "[ <T_DET> ] " if by_kind.get("DET") else ""
    return f"{det}( {' | '.join(alts)} )"


# What a sequence's later steps are listened for as: whole instructions, but not "use" nor a bare part
# ("and the red one"). With them, "retrieve the block from the beta desk" was heard as "... from a beta and
# use it" and "... from a beta and at it", a short step taking the place of "desk". Typed, they are read.
NOT_A_LATER_STEP = ("use",)


def _token(word: str) -> str:
    return word if re.fullmatch(r"[a-z0-9']+", word) else f'"{word}"'


def _alts(phrases: list[tuple[str, ...]], kind: str = "") -> str:
    common = COMMON_PHRASES.get(kind)
    heard = [p for p in phrases if common is None or " ".join(p) in common] or phrases
    said = [" ".join(_token(w) for w in p) for p in heard]
    if len(heard) > 1 and any(p in PHRASE_WEIGHTS for p in heard):
        said = [f"/{PHRASE_WEIGHTS.get(p, 1.0):g}/ {s}" for p, s in zip(heard, said)]
    return " | ".join(said)


def _tuning() -> Tuning:
    """The tables above, as the rules' conversion takes them."""
    return Tuning(MAX_REPEAT, REPEAT_WEIGHT, ALTERNATIVE_WEIGHTS, OPTIONAL_AFTER, NOT_A_LATER_STEP)


def _lark_rules(text: str) -> dict[str, Tree]:
    """The lark grammar's rules by name, as lark itself loads them."""
    try:
        builder = GrammarBuilder()
        builder.load_grammar(text, "<nlu>")
        grammar = builder.build()
    except GrammarError as err:  # what lark says of a grammar it cannot load: one being edited, say
        raise CannotFollow(str(err).strip().splitlines()[0] if str(err).strip() else "lark could not load it") from None
    return {str(name): tree for name, _params, tree, _opts in grammar.rule_defs}


def _terminal_bodies(by_kind: dict[str, list[tuple[str, ...]]]) -> Callable[[str], str | None]:
    """How each terminal kind is said: its phrases (NUM: the digits the lexicon has, as number words)."""

    def body(name: str) -> str | None:
        phrases = by_kind.get(name, [])
        if name != "NUM":
            return _alts(phrases, name) if phrases else None
        values = {n for n in range(101) if spoken((str(n),)) in phrases}
        rest = [p for p in phrases if p not in {spoken((str(n),)) for n in values}]
        return " | ".join(x for x in (_numbers(values) if values else "", _alts(rest)) if x) or None

    return body
