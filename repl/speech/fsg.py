"""The speech grammar compiled for pocketsphinx: the JSGF made into a small finite-state grammar.

pocketsphinx compiles a JSGF grammar by copying every rule where it is used and then linking every state to
every state it reaches by empty moves. The robot's grammar uses the instruction a dozen times (alone, in
sequences, negations, teaching) and ends in optional parts (editing terms, what is rejected, a request), so
its own compile made 1.5 million links: most of a second per world to build and a real-time factor of 2.
Compiled here instead, copies with the same future are one (each state is merged with any state that goes
on the same way), chains of empty moves are cut short, and only links to states that can go on by a word
are kept: some ten thousand links, the same sentences with the same weights (pocketsphinx's own rules:
the alternatives of a rule share its probability by their weights, an optional part is there or not at
even odds), decoded some ten times faster.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field

_RULE = re.compile(r"^(?:public\s+)?<([^>]+)>\s*=\s*(.*);\s*$")
_TOKEN = re.compile(r'/[^/]+/|<[^>]+>|\(|\)|\[|\]|\||"[^"]*"|[^\s()\[\]|"]+')


class CannotCompile(Exception):
    """A JSGF construct this compiler does not take (pocketsphinx's own compile is used instead)."""


# A parsed expansion: a list of alternatives, each (weight, sequence); an item of a sequence is a word
# (str), a rule reference ("<name>"), or a nested list of alternatives with a flag for "optional".
Alternatives = list[tuple[float, list[object]]]


@dataclass
class _Group:
    alternatives: Alternatives
    optional: bool = False


def parse(jsgf: str) -> tuple[str, dict[str, Alternatives]]:
    """The public rule's name and every rule's expansion."""
    rules: dict[str, Alternatives] = {}
    public = ""
    for line in jsgf.splitlines():
        line = line.strip()
        if not line or line.startswith(("#", "grammar ")):
            continue
        m = _RULE.match(line)
        if not m:
            raise CannotCompile(f"line {line!r}")
        name, body = m.groups()
        if line.startswith("public"):
            if public:
                raise CannotCompile("more than one public rule")
            public = name
        tokens = _TOKEN.findall(body)
        alts, at = _alternatives(tokens, 0)
        if at != len(tokens):
            raise CannotCompile(f"rule {name}: unbalanced brackets")
        rules[name] = alts
    if not public:
        raise CannotCompile("no public rule")
    return public, rules


def _alternatives(tokens: list[str], at: int) -> tuple[Alternatives, int]:
    alts: Alternatives = []
    weight, seq = 1.0, []  # type: tuple[float, list[object]]
    while at < len(tokens) and tokens[at] not in (")", "]"):
        t = tokens[at]
        at += 1
        if t == "|":
            alts.append((weight, seq))
            weight, seq = 1.0, []
        elif t.startswith("/"):
            weight = float(t.strip("/"))
        elif t in ("(", "["):
            inner, at = _alternatives(tokens, at)
            if at >= len(tokens) or tokens[at] != (")" if t == "(" else "]"):
                raise CannotCompile("unbalanced brackets")
            at += 1
            seq.append(_Group(inner, optional=t == "["))
        elif t.startswith("<"):
            if t not in ("<NULL>",):
                if t == "<VOID>":
                    raise CannotCompile("<VOID>")
                seq.append(t)
        elif t.endswith(("+", "*")):  # repetition (the word loop): pocketsphinx's own compile takes it
            raise CannotCompile(f"the {t[-1]} operator")
        else:
            seq.append(t.strip('"'))
    alts.append((weight, seq))
    return alts, at


@dataclass
class Fsg:
    """A finite-state grammar: word and empty transitions with natural-log probabilities."""

    start: int = 0
    final: int = 1
    states: int = 2
    words: dict[int, set[tuple[str, float, int]]] = field(default_factory=dict)
    nulls: dict[int, set[tuple[float, int]]] = field(default_factory=dict)

    def new(self) -> int:
        self.states += 1
        return self.states - 1

    def word(self, a: int, w: str, b: int, logp: float = 0.0) -> None:
        self.words.setdefault(a, set()).add((w, logp, b))

    def null(self, a: int, b: int, logp: float = 0.0) -> None:
        if a != b or logp != 0.0:
            self.nulls.setdefault(a, set()).add((logp, b))

    def transitions(self) -> int:
        return sum(map(len, self.words.values())) + sum(map(len, self.nulls.values()))

    def text(self, name: str, lw: float, scale: float = 1.0) -> str:
        """In pocketsphinx's FSG file format: it reads a probability p as log(p) times the language weight,
        so p^(scale/lw) is written for `scale` times the JSGF's own log(p) (pocketsphinx's JSGF: 1)."""
        out = [f"FSG_BEGIN {name}", f"NUM_STATES {self.states}", f"START_STATE {self.start}", f"FINAL_STATE {self.final}"]
        for a in sorted(set(self.words) | set(self.nulls)):
            for w, logp, b in sorted(self.words.get(a, ())):
                out.append(f"TRANSITION {a} {b} {math.exp(scale * logp / lw):.6f} {w}")
            for logp, b in sorted(self.nulls.get(a, ()), key=lambda x: x[1]):
                out.append(f"TRANSITION {a} {b} {math.exp(scale * logp / lw):.6f}")
        out.append("FSG_END")
        return "\n".join(out) + "\n"


def compile_jsgf(jsgf: str) -> Fsg:
    """The JSGF grammar's sentences and weights as a small FSG (see the module's docstring)."""
    public, rules = parse(jsgf)
    fsg = Fsg()
    expanding: list[str] = []

    def alternatives(alts: Alternatives, a: int, optional: bool = False) -> int:
        if optional:
            alts = [(1.0, []), (1.0, [_Group(alts)])]
        if len(alts) == 1:
            return sequence(alts[0][1], a)
        total = sum(w for w, _ in alts)
        if total <= 0:
            raise CannotCompile("weights")
        end = fsg.new()
        for w, seq in alts:
            if w <= 0:
                continue
            first = fsg.new()
            fsg.null(a, first, math.log(w / total))
            fsg.null(sequence(seq, first), end)
        return end

    def sequence(seq: list[object], a: int) -> int:
        for item in seq:
            if isinstance(item, str) and item.startswith("<"):
                name = item[1:-1]
                if name not in rules:
                    raise CannotCompile(f"rule {name} not defined")
                if name in expanding:
                    raise CannotCompile(f"rule {name} is recursive")
                expanding.append(name)
                a = alternatives(rules[name], a)
                expanding.pop()
            elif isinstance(item, str):
                b = fsg.new()
                fsg.word(a, item, b)
                a = b
            else:
                assert isinstance(item, _Group)
                a = alternatives(item.alternatives, a, item.optional)
        return a

    first = fsg.new()
    fsg.null(fsg.start, first)
    fsg.null(sequence([f"<{public}>"], first), fsg.final)
    return _reduce(fsg)


_Words = dict[int, set[tuple[str, float, int]]]
_Nulls = dict[int, set[tuple[float, int]]]


@dataclass(frozen=True)
class _Graph:
    """An FSG's transitions between the steps of its reduction: word moves, empty moves, start and final."""

    words: _Words
    nulls: _Nulls
    start: int
    final: int


def _reduce(fsg: Fsg) -> Fsg:
    """The same weighted sentences in fewer states and transitions."""
    graph = _without_certain_empty_moves(fsg)
    # States that go on the same way are one: merged from the end back (the grammar has no loops), before
    # the empty paths are made single moves and again after.
    graph = _merge(_with_empty_paths_as_moves(_merge(graph)))
    return _renumbered(graph)


def _without_certain_empty_moves(fsg: Fsg) -> _Graph:
    """A state whose only way on is one certain empty move is the state it moves to."""
    alias: dict[int, int] = {}
    for a, ns in fsg.nulls.items():
        if len(ns) == 1 and a not in fsg.words and a not in (fsg.start, fsg.final):
            logp, b = next(iter(ns))
            if logp == 0.0:
                alias[a] = b

    def find(s: int) -> int:
        path = []
        while s in alias:
            path.append(s)
            s = alias[s]
        for p in path:
            alias[p] = s
        return s

    words = {a: {(w, p, find(b)) for w, p, b in ts} for a, ts in fsg.words.items() if a not in alias}
    nulls = {a: {(p, find(b)) for p, b in ts} for a, ts in fsg.nulls.items() if a not in alias}
    return _Graph(words, nulls, find(fsg.start), find(fsg.final))


def _with_empty_paths_as_moves(graph: _Graph) -> _Graph:
    """Every empty path made one move (pocketsphinx follows one empty move at a time, its best path); moves
    to states from which no word and no end can be reached are dropped."""
    nulls = graph.nulls
    closure: dict[int, dict[int, float]] = {}

    def reach(s: int) -> dict[int, float]:
        if s in closure:
            return closure[s]
        closure[s] = {}  # a guard; the grammar has no loops
        best: dict[int, float] = {}
        for p, t in nulls.get(s, ()):
            for u, q in [(t, 0.0), *reach(t).items()]:
                if p + q > best.get(u, -math.inf):
                    best[u] = p + q
        closure[s] = best
        return best

    for s in list(nulls):
        reach(s)
    live = {s for s in graph.words} | {graph.final}
    moves = {s: {(p, t) for t, p in closure[s].items() if t in live and t != s} for s in nulls}
    return _Graph(graph.words, {s: ts for s, ts in moves.items() if ts}, graph.start, graph.final)


def _renumbered(graph: _Graph) -> Fsg:
    """The FSG numbered afresh (start 0, final 1), keeping only what the start reaches."""
    words, nulls, start, final = graph.words, graph.nulls, graph.start, graph.final
    seen, todo = {start}, [start]
    while todo:
        s = todo.pop()
        for t in [b for _, _, b in words.get(s, ())] + [b for _, b in nulls.get(s, ())]:
            if t not in seen:
                seen.add(t)
                todo.append(t)
    seen.add(final)
    order = {s: i for i, s in enumerate(sorted(seen, key=lambda s: (s != start, s != final, s)))}
    out = Fsg(order[start], order[final], len(order))
    for s in seen:
        for w, p, t in words.get(s, ()):
            out.word(order[s], w, order[t], p)
        for p, t in nulls.get(s, ()):
            out.null(order[s], order[t], p)
    return out


def _merge(graph: _Graph) -> _Graph:
    """Each state taken for the first state with the same transitions to the same (merged) states."""
    words, nulls, start, final = graph.words, graph.nulls, graph.start, graph.final
    rep: dict[int, int] = {}
    seen: dict[object, int] = {}
    done: set[int] = set()

    def visit(root: int) -> None:
        stack: list[tuple[int, bool]] = [(root, False)]
        while stack:
            s, ready = stack.pop()
            if s in done:
                continue
            succ = [b for _, _, b in words.get(s, ())] + [b for _, b in nulls.get(s, ())]
            if not ready:
                stack.append((s, True))
                stack.extend((t, False) for t in succ if t not in done)
                continue
            done.add(s)
            key = (s == final, s if s == start else -1,
                   frozenset((w, round(p, 9), rep.get(b, b)) for w, p, b in words.get(s, ())),
                   frozenset((round(p, 9), rep.get(b, b)) for p, b in nulls.get(s, ())))
            rep[s] = seen.setdefault(key, s)

    visit(start)
    words2: _Words = {}
    nulls2: _Nulls = {}
    for s, r in rep.items():
        if r != s:
            continue
        if s in words:
            words2[s] = {(w, p, rep.get(b, b)) for w, p, b in words[s]}
        if s in nulls:
            ns = {(p, rep.get(b, b)) for p, b in nulls[s] if rep.get(b, b) != s}
            if ns:
                nulls2[s] = ns
    return _Graph(words2, nulls2, rep.get(start, start), rep.get(final, final))
