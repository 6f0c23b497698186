"""What the recogniser listens for, made from the same lexicon and lark grammar as the parser.

The JSGF grammar for pocketsphinx follows nlu/grammar.lark rule by rule: each lark rule becomes a JSGF
rule, and each terminal (NAME, NOUN, V_GO, ...) becomes the alternatives of the lexicon's phrases of that
kind, so "peanut butter" and "i mean" are heard as the phrases they are. Beside the sentences sits a
word loop over the whole vocabulary, weighted low, for what the frames do not cover (a false start in
the middle: "pass me the green, ah, no, ah, red box"). Vosk gets the word list.

Numbers the parser knows as digits ("25") are listened for as spoken words ("twenty five") and written
back as digits afterwards.
"""
from __future__ import annotations

import hashlib
import re
from dataclasses import dataclass, field
from importlib import resources
from typing import Callable, Iterable

from lark import Token as LarkToken, Tree
from lark.grammar import NonTerminal, Terminal
from lark.load_grammar import GrammarBuilder

from nlu.lexicon import Lexicon

_ONES = "zero one two three four five six seven eight nine ten eleven twelve thirteen fourteen fifteen sixteen seventeen eighteen nineteen".split()
_TENS = "_ _ twenty thirty forty fifty sixty seventy eighty ninety".split()

# How much more likely a whole sentence of the robot's grammar is than the free word loop beside it.
SENTENCE_WEIGHT = 0.97


def number_words(n: int) -> str:
    """25 -> 'twenty five' (0..99)."""
    if n < 20:
        return _ONES[n]
    tens, ones = divmod(n, 10)
    return _TENS[tens] + ("" if ones == 0 else " " + _ONES[ones])


_SPOKEN_NUMBERS = {number_words(n): str(n) for n in range(100)}


def spoken(phrase: tuple[str, ...]) -> tuple[str, ...]:
    """How a phrase of the lexicon is said: digits as number words."""
    out: list[str] = []
    for w in phrase:
        out.extend(number_words(int(w)).split() if w.isdigit() and int(w) < 100 else [w])
    return tuple(out)


def written(words: list[str], lexicon_phrases: Iterable[tuple[str, ...]]) -> str:
    """The heard words as the parser reads them: a spoken number the lexicon has only as digits becomes digits."""
    known = {p[0] for p in lexicon_phrases if len(p) == 1}
    out: list[str] = []
    i = 0
    while i < len(words):
        two = " ".join(words[i : i + 2])
        if i + 1 < len(words) and two in _SPOKEN_NUMBERS and two not in known:
            out.append(_SPOKEN_NUMBERS[two])
            i += 2
            continue
        w = words[i]
        out.append(_SPOKEN_NUMBERS[w] if w in _SPOKEN_NUMBERS and w not in known else w)
        i += 1
    return " ".join(out)


@dataclass
class SpeechGrammar:
    """The language one lexicon allows, in the forms the engines take."""

    jsgf: str  # a JSGF grammar for pocketsphinx
    words: list[str]  # every word it can hear, for Vosk and the dictionary check
    missing: list[str] = field(default_factory=list)  # words left out: the engine cannot say them
    key: str = ""  # changes when the vocabulary changes
    structured: bool = True  # False when the lark grammar could not be followed (word loop only)


def vocabulary_key(lexicon: Lexicon) -> str:
    """Changes whenever the lexicon's phrases or their kinds do (a new world, a taught word)."""
    text = "\n".join(f"{' '.join(p)}\t{k}" for p, k in sorted(lexicon.phrases.items()))
    return hashlib.sha1(text.encode()).hexdigest()


def phrases_by_kind(lexicon: Lexicon, known: Callable[[str], bool] | None = None) -> tuple[dict[str, list[tuple[str, ...]]], list[str]]:
    """The spoken phrases of each terminal kind, without those the engine's dictionary lacks; and those words."""
    by_kind: dict[str, list[tuple[str, ...]]] = {}
    missing: set[str] = set()
    for phrase, kind in lexicon.phrases.items():
        said = spoken(phrase)
        lost = [w for w in said if known is not None and not known(w)]
        if lost:
            missing.update(lost)
            continue
        if said not in by_kind.setdefault(kind, []):
            by_kind[kind].append(said)
    return by_kind, sorted(missing)


def build(lexicon: Lexicon, known: Callable[[str], bool] | None = None, grammar_text: str | None = None) -> SpeechGrammar:
    """The speech grammar for this lexicon. `known(word)` says whether the engine can pronounce a word."""
    by_kind, missing = phrases_by_kind(lexicon, known)
    words = sorted({w for ps in by_kind.values() for p in ps for w in p})
    key = vocabulary_key(lexicon)
    if not words:
        return SpeechGrammar("", [], missing, key, structured=False)
    loop = "( " + " | ".join(_token(w) for w in words) + " )+"
    try:
        rules = _from_lark(grammar_text or resources.files("nlu").joinpath("grammar.lark").read_text(), by_kind)
    except _CannotFollow:
        rules = None
    lines = ["#JSGF V1.0;", "", "grammar doinstead;", ""]
    if rules is None:
        lines.append(f"public <utterance> = {loop};")
    else:
        used = _used_kinds(rules)
        # Kinds the lark grammar never names (fillers, sequence words) are dropped before parsing: let them
        # come before a sentence.
        free = sorted(k for k in by_kind if k not in used and k != "UNKNOWN")
        pre = ""
        if free:
            lines.append("<free> = " + " | ".join(_alts(by_kind[k]) for k in free) + ";")
            pre = "<free>* "
        lines.append(f"public <utterance> = /{SENTENCE_WEIGHT}/ ({pre}<start>) | /{1 - SENTENCE_WEIGHT:.2f}/ <loop>;")
        lines.append(f"<loop> = {loop};")
        lines += [f"<{name}> = {body};" for name, body in rules.items()]
    return SpeechGrammar("\n".join(lines) + "\n", words, missing, key, structured=rules is not None)


class _CannotFollow(Exception):
    pass


def _token(word: str) -> str:
    return word if re.fullmatch(r"[a-z0-9']+", word) else f'"{word}"'


def _alts(phrases: list[tuple[str, ...]]) -> str:
    return " | ".join(" ".join(_token(w) for w in p) for p in phrases)


def _used_kinds(rules: dict[str, str]) -> set[str]:
    return {m for body in rules.values() for m in re.findall(r"<T_([A-Z0-9_]+)>", body)}


def _from_lark(text: str, by_kind: dict[str, list[tuple[str, ...]]]) -> dict[str, str]:
    """Each lark rule as a JSGF rule body; a terminal becomes <T_KIND>, the phrases of that kind. Parts that
    cannot be said (a terminal with no phrases) are pruned, and rules left with nothing are dropped."""
    builder = GrammarBuilder()
    builder.load_grammar(text, "<nlu>")
    grammar = builder.build()
    defs = {str(name): tree for name, _params, tree, _opts in grammar.rule_defs}
    if "start" not in defs:
        raise _CannotFollow("no start rule")
    bodies: dict[str, str | None] = {}
    visiting: set[str] = set()

    def rule(name: str) -> str | None:
        if name in bodies:
            return None if bodies[name] is None else f"<{name}>"
        if name in visiting:
            return f"<{name}>"  # recursion: JSGF allows it (right-recursive only in pocketsphinx)
        if name not in defs:
            raise _CannotFollow(f"rule {name} not defined")
        visiting.add(name)
        bodies[name] = conv(defs[name])
        visiting.discard(name)
        return None if bodies[name] is None else f"<{name}>"

    def terminal(name: str) -> str | None:
        key = f"T_{name}"
        if key not in bodies:
            phrases = by_kind.get(name, [])
            bodies[key] = _alts(phrases) if phrases else None
        return None if bodies[key] is None else f"<{key}>"

    def conv(node: object) -> str | None:
        if isinstance(node, NonTerminal):
            return rule(node.name)
        if isinstance(node, Terminal):
            return terminal(node.name)
        if not isinstance(node, Tree):
            raise _CannotFollow(f"unexpected {node!r}")
        if node.data == "value":
            return conv(node.children[0])
        if node.data == "alias":
            return conv(node.children[0])
        if node.data == "expansions":
            alts = [a or "<NULL>" for a in (conv(c) for c in node.children) if a is not None]
            if not alts:
                return None
            return alts[0] if len(alts) == 1 else "( " + " | ".join(alts) + " )"
        if node.data == "expansion":
            parts = [conv(c) for c in node.children]
            if any(p is None for p in parts):
                return None
            return " ".join(p for p in parts if p)  # "" when every part is optional and unsayable
        if node.data == "maybe":
            inner = conv(node.children[0])
            return "" if inner is None else f"[ {inner} ]"
        if node.data == "expr":
            inner = conv(node.children[0])
            op = node.children[1]
            op = str(op) if isinstance(op, LarkToken) else op
            if op == "?":
                return "" if inner is None else f"[ {inner} ]"
            if op == "*":
                return "" if inner is None else f"( {inner} )*"
            if op == "+":
                return None if inner is None else f"( {inner} )+"
            raise _CannotFollow(f"operator {op!r}")
        raise _CannotFollow(f"lark construct {node.data!r}")

    if rule("start") is None:
        raise _CannotFollow("nothing can be said")
    # An empty body ("" from an optional that cannot be said) is <NULL> in JSGF.
    return {name: (body or "<NULL>") for name, body in bodies.items() if body is not None}
