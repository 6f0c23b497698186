"""The lark grammar's rules as JSGF rule bodies, pruned to what the world's words can say."""
from __future__ import annotations

import re
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Callable

from lark import Token as LarkToken, Tree
from lark.grammar import NonTerminal, Terminal


@dataclass(frozen=True)
class Tuning:
    """How the rules are weighed and bounded; repl/speech/grammar.py holds the values and says why."""

    max_repeat: int  # the most times a repeated part (`mod*`, `edit+`) is listened for
    repeat_weight: float  # each repetition more, against none
    alternative_weights: Mapping[str, float]  # by the rule (or alias) an alternative is; others weigh 1
    optional_after: Mapping[tuple[str, str], float]  # (rule, the part it follows) -> an optional part's weight
    not_a_later_step: tuple[str, ...]  # instructions a sequence's later steps are not listened for as


class CannotFollow(Exception):
    """The lark grammar cannot be made into a speech grammar (its str says why): the word loop is used."""


def jsgf_rules(defs: dict[str, Tree], terminal_body: Callable[[str], str | None], things: dict[str, str],
               unheard: set[str] | frozenset[str], tuning: Tuning) -> dict[str, str]:
    """Each lark rule (by name, as lark loaded it) as a JSGF rule body; a terminal becomes <T_KIND>, whose
    body `terminal_body(KIND)` gives (None: nothing of that kind can be said). Parts that cannot be said
    are pruned, and rules left with nothing are dropped. `things` maps a noun-phrase rule to the world's
    descriptions, which replace its alternatives built from modifiers and nouns (those naming NOUN, ONE or
    another rule); the rest (pronouns) stay. Rules in `unheard` are pruned like parts that cannot be said."""
    if "start" not in defs:
        raise CannotFollow("no start rule")
    conversion = _Conversion(defs, terminal_body, things, unheard, tuning)
    if conversion.rule("start") is None:
        raise CannotFollow("nothing can be said")
    bodies = conversion.bodies
    _later_steps(bodies, tuning.not_a_later_step)
    reached = _reached_from_start(bodies)
    # an empty body ("" from an optional that cannot be said) is <NULL> in JSGF
    return {name: (body or "<NULL>") for name, body in bodies.items() if body is not None and name in reached}


class _Conversion:
    """One walk over the lark rules from the start, each rule's JSGF body made once (None: unsayable)."""

    def __init__(self, defs: dict[str, Tree], terminal_body: Callable[[str], str | None], things: dict[str, str],
                 unheard: set[str] | frozenset[str], tuning: Tuning) -> None:
        self.defs = defs
        self.tuning = tuning
        self.terminal_body = terminal_body
        self.things = things
        self.unheard = unheard
        self.bodies: dict[str, str | None] = {}
        self.visiting: set[str] = set()
        self.current: list[str] = []  # the rules being converted, innermost last

    def rule(self, name: str) -> str | None:
        """A reference to the rule, converted when first met; None when it cannot be said."""
        if name in self.bodies:
            return None if self.bodies[name] is None else f"<{name}>"
        if name in self.visiting:
            return f"<{name}>"  # recursion: JSGF allows it (right-recursive only in pocketsphinx)
        if name not in self.defs:
            raise CannotFollow(f"rule {name} not defined")
        if name in self.unheard:
            self.bodies[name] = None
            return None
        self.visiting.add(name)
        self.current.append(name)
        if name in self.things:
            for kind in re.findall(r"<T_(\w+)>", self.things[name]):
                self.terminal(kind)  # the descriptions name terminals ("the", "other") the rules may not reach
            self.bodies[name] = self._noun_phrase(self.defs[name], self.things[name])
        else:
            self.bodies[name] = self.node(self.defs[name])
        self.visiting.discard(name)
        self.current.pop()
        return None if self.bodies[name] is None else f"<{name}>"

    def terminal(self, name: str) -> str | None:
        key = f"T_{name}"
        if key not in self.bodies:
            self.bodies[key] = self.terminal_body(name)
        return None if self.bodies[key] is None else f"<{key}>"

    def node(self, node: object) -> str | None:
        """A part of a rule as JSGF: "" when it may be left out and cannot be said, None when it must be
        said and cannot."""
        if isinstance(node, NonTerminal):
            return self.rule(node.name)
        if isinstance(node, Terminal):
            return self.terminal(node.name)
        if not isinstance(node, Tree):
            raise CannotFollow(f"unexpected {node!r}")
        match node.data:
            case "value" | "alias":
                return self.node(node.children[0])
            case "expansions":
                return self._alternatives(node)
            case "expansion":
                return self._sequence(node)
            case "maybe":
                inner = self.node(node.children[0])
                return "" if inner is None else f"[ {inner} ]"
            case "expr":
                return self._operator(node)
        raise CannotFollow(f"lark construct {node.data!r}")

    def _alternatives(self, node: Tree) -> str | None:
        weighed = [(_weight(c, self.tuning.alternative_weights), a or "<NULL>") for c, a in ((c, self.node(c)) for c in node.children) if a is not None]
        if not weighed:
            return None
        if len(weighed) == 1:
            return weighed[0][1]
        if any(w != 1.0 for w, _ in weighed):
            return "( " + " | ".join(f"/{w:g}/ {a}" for w, a in weighed) + " )"
        return "( " + " | ".join(a for _, a in weighed) + " )"

    def _sequence(self, node: Tree) -> str | None:
        parts, passed = [], []
        for c in node.children:
            part = self.node(c)
            rule = self.current[-1]
            after = self.tuning.optional_after
            weight = next((after[(rule, p)] for p in passed if (rule, p) in after), None)
            if weight is not None and part and part.startswith("[ ") and _optional(c):
                part = f"( /1/ <NULL> | /{weight:g}/ {part[2:-2]} )"
            parts.append(part)
            named = c.children[0] if isinstance(c, Tree) and c.data == "value" else c
            if isinstance(named, NonTerminal):
                passed.append(named.name)
        if any(p is None for p in parts):
            return None
        return " ".join(p for p in parts if p)  # "" when every part is optional and unsayable

    def _operator(self, node: Tree) -> str | None:
        inner = self.node(node.children[0])
        op = node.children[1]
        op = str(op) if isinstance(op, LarkToken) else op
        if op == "?":
            return "" if inner is None else f"[ {inner} ]"
        # Repetition is bounded: pocketsphinx's search slows and strays on open Kleene loops.
        if op == "*":
            return "" if inner is None else _repeat(inner, 0, self.tuning)
        if op == "+":
            return None if inner is None else _repeat(inner, 1, self.tuning)
        raise CannotFollow(f"operator {op!r}")

    def _noun_phrase(self, tree: Tree, described: str) -> str:
        kept = [described]
        for alt in tree.children if tree.data == "expansions" else [tree]:
            if alt.data == "alias":  # `-> described`: the name after the arrow is no part of what is said
                alt = alt.children[0]
            refs = list(alt.scan_values(lambda v: isinstance(v, (Terminal, NonTerminal))))
            if any(isinstance(v, NonTerminal) or v.name in ("NOUN", "ONE") for v in refs):
                continue
            body = self.node(alt)
            if body:
                kept.append(body)
        return kept[0] if len(kept) == 1 else "( " + " | ".join(kept) + " )"


def _later_steps(bodies: dict[str, str | None], not_a_later_step: tuple[str, ...]) -> None:
    """A sequence's later steps listened for as whole instructions but those named, not as its first."""
    seq, instr = bodies.get("sequence"), bodies.get("instruction")
    if not seq or not instr or not seq.startswith("<instruction> "):
        return
    alts = [a for a in instr.strip("( )").split(" | ") if a.strip("<>") not in not_a_later_step]
    bodies["later_step"] = "( " + " | ".join(alts) + " )"
    rest = seq[len("<instruction> "):]
    rest = re.sub(r"\( <instruction> \| <part> \)|\( <part> \| <instruction> \)|<instruction>", "<later_step>", rest)
    bodies["sequence"] = "<instruction> " + rest


def _reached_from_start(bodies: dict[str, str | None]) -> set[str]:
    """The rules the start reaches: a terminal met in a part that was then pruned is not."""
    reached, todo = {"start"}, ["start"]
    while todo:
        for ref in re.findall(r"<(\w+)>", bodies.get(todo.pop()) or ""):
            if ref not in reached and ref != "NULL":
                reached.add(ref)
                todo.append(ref)
    return reached


def _optional(node: object) -> bool:
    return isinstance(node, Tree) and (node.data == "maybe" or (
        node.data == "expr" and str(node.children[1]) == "?"))


def _weight(alternative: object, weights: Mapping[str, float]) -> float:
    """An alternative's weight, by its alias or the one rule it is."""
    node = alternative
    if isinstance(node, Tree) and node.data == "alias":
        name = node.children[1]
        if str(name) in weights:
            return weights[str(name)]
        node = node.children[0]
    while isinstance(node, Tree) and node.data in ("expansion", "value") and len(node.children) == 1:
        node = node.children[0]
    return weights.get(node.name, 1.0) if isinstance(node, NonTerminal) else 1.0


def _repeat(inner: str, least: int, tuning: Tuning) -> str:
    """inner at least `least` and at most max_repeat times: `a [ a [ a ] ]`, each time more weighing
    repeat_weight against none."""
    optional = ""
    for _ in range(tuning.max_repeat - least):
        optional = f"( /1/ <NULL> | /{tuning.repeat_weight:g}/ {inner}{' ' + optional if optional else ''} )"
    return " ".join([inner] * least + ([optional] if optional else []))
