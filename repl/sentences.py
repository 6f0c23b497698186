"""Random sentences the robot's grammar allows: sampled from the speech grammar (repl/speech/grammar.py),
which is the lark grammar with each terminal spelled out as the world's own words and descriptions."""
from __future__ import annotations

import random
import re

from nlu.lexicon import Lexicon
from repl.speech import grammar as G

_RULE = re.compile(r"(?:public )?<(\w+)> = (.*);$")
_TOKEN = re.compile(r'/[\d.e-]+/|<\w+>|\(|\)|\[|\]|\||"[^"]*"|[^\s()\[\]|]+')
MAX_DEPTH = 12  # rule references deep; the grammar's only recursion is teaching inside teaching


class Sentences:
    def __init__(self, lexicon: Lexicon) -> None:
        self.rules: dict[str, list[str]] = {}
        for line in G.build(lexicon).jsgf.splitlines():
            m = _RULE.match(line)
            if m:
                self.rules[m.group(1)] = _TOKEN.findall(m.group(2))

    def sample(self, rnd: random.Random, rule: str = "start") -> str:
        """A sentence of the rule: "start" for any utterance, "instruction" for an instruction alone."""
        words: list[str] = []
        self._rule(rule, rnd, words, 0)
        return " ".join(words)

    def _rule(self, name: str, rnd: random.Random, out: list[str], depth: int) -> None:
        if depth > MAX_DEPTH:
            return
        tokens = self.rules[name]
        self._choose(tokens, 0, rnd, out, depth)

    def _choose(self, tokens: list[str], at: int, rnd: random.Random, out: list[str], depth: int) -> int:
        """Pick one alternative of the group starting at `at`, say it into out; returns where the group ends."""
        alternatives: list[list[tuple[str, object]]] = [[]]
        while at < len(tokens) and tokens[at] not in (")", "]"):
            t = tokens[at]
            at += 1
            if t == "|":
                alternatives.append([])
            elif t in ("(", "["):
                inner_start = at
                at = self._skip(tokens, at)
                alternatives[-1].append((t, inner_start))
                at += 1  # the closing bracket
            elif not t.startswith("/"):  # weights are the recogniser's business
                alternatives[-1].append(("word", t))
        for kind, value in rnd.choice(alternatives):
            if kind == "[" and rnd.random() < 0.5:
                continue
            if kind in ("(", "["):
                self._choose(tokens, value, rnd, out, depth)  # type: ignore[arg-type]
            elif value == "<NULL>":
                pass
            elif str(value).startswith("<"):
                self._rule(str(value)[1:-1], rnd, out, depth + 1)
            else:
                out.append(str(value).strip('"'))
        return at

    @staticmethod
    def _skip(tokens: list[str], at: int) -> int:
        """The index of the bracket closing the group that starts at `at`."""
        level = 0
        while True:
            t = tokens[at]
            if t in ("(", "["):
                level += 1
            elif t in (")", "]"):
                if level == 0:
                    return at
                level -= 1
            at += 1
