"""The second reader: when the grammar cannot read a whole line, the verb and the typed phrases it can find
(things, places, directions, amounts, tools, meals), in any order, are put back in the order the grammar
reads and offered: "Do you want me to put the coke on the counter?". The grammar stays first and exact: a
proposal is only what the grammar itself reads, whole, from those phrases; the person's yes does it.

A word that names a thing the robot does not know ("put the banana on the plate") stops the proposal: the
robot would be guessing the thing. So does more than one verb (that is a sequence, read by the grammar or
not at all) and a line with no phrase at all."""
from __future__ import annotations

from dataclasses import dataclass
from itertools import permutations
from typing import Callable

from nlu.lexicon import Lexicon, Token
from nlu.semantics import Instruction, Reading

_NP = ("DET", "ADJ", "NAME", "NOUN", "FOOD", "OTHER", "ONE", "GENERIC", "PRONOUN", "ME")
_PREPS = ("ON", "TO", "AT", "FROM", "WITH", "IN", "INTO", "ONTO")
_ALONE = ("DIRECTION", "MEAL", "NUM", "STEP", "UNIT", "DEGREES", "DEG", "TIMES", "SENSE", "HEADING", "SIDE", "COMPASS")  # said as they are
# The kinds a verb is tagged with that are no action of their own, so a line of them has no verb to offer.
_NOT_VERBS = ("V_STOP",)
_GO = Token("V_GO", "go")
_TRIES = 40  # lines read by the grammar at most, for one proposal
_PLACE_PREPS = ("on", "to", "at", "from")


@dataclass(frozen=True)
class Phrase:
    words: str  # as the grammar reads it: "the coke", "5 metres", "north"
    prep: str  # the preposition said before it, or ""
    role: str  # "thing", "place", "tool", "other"


@dataclass(frozen=True)
class Proposal:
    said: str  # the line the grammar read: what a yes says again
    instruction: Instruction
    left: tuple[str, ...]  # the words of the line that fill no slot


_HEADS = ("NOUN", "FOOD", "PRONOUN", "ME", "OTHER", "ONE", "GENERIC")


def _ends_here(tokens: list[Token], j: int, split_heads: bool) -> bool:
    """Whether a noun phrase ends before tokens[j]: a determiner after its words starts another ("the plate
    the milk"), a word after "it" or "me" too; with `split_heads`, a noun after a noun ("milk plate")."""
    before, t = tokens[j - 1].kind, tokens[j].kind
    return (t == "DET" and before != "DET") or before in ("PRONOUN", "ME") \
        or (split_heads and before in _HEADS and t in (*_HEADS, "NAME", "ADJ"))


def phrases_of(tokens: list[Token], lexicon: Lexicon, split_heads: bool = False) \
        -> tuple[Token, list[Phrase], list[str]] | None:
    """The one verb, the phrases and the words left over; None when there is no single verb or a thing the
    robot does not know is named."""
    tokens = _one_verb(tokens)
    verbs = [t for t in tokens if t.kind.startswith("V_") and t.kind not in _NOT_VERBS]
    if len(verbs) != 1:
        return None
    found: list[Phrase] = []
    left: list[str] = []
    prep, i = "", 0
    while i < len(tokens):
        t = tokens[i]
        if t is verbs[0]:
            i += 1
            continue
        if t.kind in _PREPS:
            prep, i = t.text, i + 1
            continue
        j = i
        kinds = _NP if t.kind in _NP else _ALONE if t.kind in _ALONE else ()
        while j < len(tokens) and tokens[j].kind in kinds and (j == i or kinds is not _NP
                                                               or not _ends_here(tokens, j, split_heads)):
            j += 1
        if j == i:
            if t.kind == "UNKNOWN" and i > 0 and tokens[i - 1].kind in ("DET", "ADJ"):
                return None  # "the banana": a thing not known
            left.append(t.text)
            i += 1
            continue
        words = " ".join(x.text for x in tokens[i:j])
        if tokens[i].kind in ("ADJ", "NAME", "NOUN"):  # "red block beta desk put": each with its article
            words = f"the {words}"
        found.append(Phrase(words, prep, _role(tokens[i:j], prep, lexicon)))
        prep, i = "", j
    return (verbs[0], found, left) if found else None


def _one_verb(tokens: list[Token]) -> list[Token]:
    """'turn to face north': a verb said to lead into another ("turn to", "go and") gives way to it; 'proceed
    forward': an unknown word first, before only directions and amounts, is a move."""
    out = list(tokens)
    for i in range(len(out) - 2):
        if out[i].kind.startswith("V_") and out[i + 1].kind in ("TO", "AND") and out[i + 2].kind.startswith("V_"):
            return [*out[:i], *out[i + 2:]]
    if out and out[0].kind in ("UNKNOWN", "RESUME") and len(out) > 1 and all(t.kind in _ALONE or t.kind == "SENSE" for t in out[1:]):
        return [_GO, *out[1:]]
    return out


def _role(np: list[Token], prep: str, lexicon: Lexicon) -> str:
    if prep == "with":
        return "tool"
    if np[0].kind in _ALONE:
        return "other"
    if np[-1].kind == "ME":
        return "place"
    head = next((t.text for t in reversed(np) if t.kind in ("NOUN", "FOOD", "OTHER")),
                next((t.text for t in np if t.kind == "NAME"), ""))
    kinds = {e.sem_type for e in lexicon.entities if head in {e.kind, *e.names, *e.synonyms}}
    if "location" in kinds and not kinds & {"object", "food"}:
        return "place"
    return "tool" if kinds == {"tool"} and prep else "thing"


def _lines(verb: Token, found: list[Phrase]) -> list[str]:
    """Lines the grammar may read: the order said, then things before amounts before places before tools,
    each place with the preposition said or the usual ones."""
    said = " ".join([verb.text, *(f"{p.prep} {p.words}".strip() for p in found)])
    rank = {"thing": 0, "other": 1, "place": 2, "tool": 3}
    orders = [sorted(found, key=lambda p: rank[p.role])]
    orders += [list(o) for o in permutations(found) if list(o) not in orders][:5]
    out = [said]
    for order in orders:
        for fill in _PLACE_PREPS:
            parts = [verb.text]
            places = 0
            for p in order:
                prep = p.prep or ({"tool": "with"}.get(p.role, "") if p.role != "place" else
                                  ("from" if places == 0 and sum(q.role == "place" and not q.prep for q in order) > 1
                                   else "to" if places else fill))
                places += p.role == "place"
                parts.append(f"{prep} {p.words}".strip())
            line = " ".join(parts)
            if line not in out:
                out.append(line)
    return out[:_TRIES]


def propose(reading: Reading, tokens: list[Token], lexicon: Lexicon,
            read: Callable[[str], Reading]) -> Proposal | None:
    """What the grammar reads from the line's phrases, when it could not read the line (`reading`)."""
    tried: set[str] = {reading.said.lower()}
    for split_heads in (False, True):
        got = phrases_of(tokens, lexicon, split_heads)
        if got is None:
            return None
        verb, found, left = got
        for line in _lines(verb, found):
            if line.lower() in tried:
                continue
            tried.add(line.lower())
            trial = read(line)
            if trial.problem is None and trial.resolved is not None and not trial.steps and not trial.unknown:
                return Proposal(line, trial.resolved, tuple(left))
    return None
