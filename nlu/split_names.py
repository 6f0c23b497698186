"""A taught verb whose thing is said inside its name (issue 23): "put a block to sleep", "turn the bolt around",
"send a block home", "inspect the calendar and report back". The name is the verb and the words after the thing ("put to sleep"), the thing its
parameter; at use the thing may be said in the same place ("put the green crate to sleep"), which is read as the
name said whole, then its thing ("put to sleep the green crate").

Only words that cannot be one of the thing's own close the name this way: a particle ("around", "away") or "to"
with words after it that are no thing of this world ("to sleep", not "to the Alpha desk")."""
from __future__ import annotations

from typing import Callable, Sequence

from nlu import words as W
from nlu.lexicon import Lexicon, Token
from nlu.semantics import Arg, Instruction

Things = Callable[[list[Token]], "tuple[Arg, ...] | None"]
# What may open the words of a name said after its thing.
_CLOSERS = ("TO", "UP", "DOWN", "AWAY", "BACK", "OFF", "OUT", "AROUND", "OVER")


# What opens a thing said inside a name at use: "put the green crate to sleep", "tuck it away".
_THING_OPENS = ("the", "a", "an", "this", "that", "my", "your", "our", "it", "him", "her", "them", "one", "each",
                "at", "to", "on", "with", "from")


def _closes(tail: Sequence[Token], things: Things) -> bool:
    """Whether `tail` ends a name after its thing: a particle alone, or a particle or "to" opening words that are
    no thing (said after the thing, they would be the thing's place)."""
    if not tail:
        return False
    first = tail[0]
    rest = [t for t in tail[1:]]
    if first.kind == "AND":  # "inspect the calendar and report back": what follows "and" is no thing, but a doing
        return bool(rest) and things(rest) is None and not any(t.kind == "AND" for t in rest)
    if first.kind not in _CLOSERS and first.text.lower() not in W.PARTICLES:
        return False
    return not rest or any(t.kind == "UNKNOWN" for t in rest) and things(rest) is None


def split_name(tokens: Sequence[Token], starts: Sequence[int], things: Things, is_thing: Callable[[Arg], bool],
               words_of: Callable[[Token], list[str]], action_name: Callable[[list[str]], str]) -> Instruction | None:
    """The name with its thing inside it ("put a block to sleep" -> "put to sleep" of "a block"), or None. `starts`:
    where a thing's words may begin; `things`: a thing's words as slots, or None."""
    for k in starts:
        for j in range(k + 1, len(tokens)):
            tail = list(tokens[j:])
            args = things(list(tokens[k:j])) if _closes(tail, things) else None
            # a place too before "and ...": "peek at the fire extinguisher and come back"
            if args and len(args) == 1 and (is_thing(args[0]) or tail[0].kind == "AND"):
                words = [w for t in (*tokens[:k], *tail) for w in words_of(t)]
                return Instruction(action_name(words), args, verb=" ".join(words))
    return None


def said_around(words: list[str], lexicon: Lexicon) -> list[str] | None:
    """A taught name said around its thing ("put the green crate to sleep" for "put to sleep"): the name whole
    first, then the thing; None when the words say no such name."""
    for said, verb in lexicon.taught.items():
        phrase = said.split()
        if len(phrase) < 2 or words[:1] != phrase[:1] or verb.arity != 1 or words[1:2] and words[1] not in _THING_OPENS:
            continue
        tail = phrase[1:]
        for j in range(2, len(words) - len(tail) + 1):
            if words[j: j + len(tail)] == tail:
                return [*phrase, *words[1:j], *words[j + len(tail):]]
    return None


def movable(arg: Arg, lexicon: Lexicon) -> bool:
    """Whether a thing's words name things that can be carried (a block, a tool, a food), no place: "stop by the
    kitchen on the way home" keeps the kitchen after its name."""
    head = arg.ref.head
    kinds = [e for e in lexicon.entities if head and (head == e.kind or head in e.synonyms)]
    return bool(kinds) and all(e.sem_type != "location" for e in kinds)
