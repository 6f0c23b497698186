"""What a taught verb is used with, said beside its use (paper §4.1.3): "Seat the bolt. Pliers instead of wrench,
hammer instead of mallet.", "Now serve a drink, but use the milk this time.", and said next, of a taught task not
started or under way ("Use the pliers instead of the screwdriver."). Each change is a swap (new, old) on the
taught instruction: the thing the steps used ("old") is replaced by the new one; old "" when it was not said, and
the new thing stands for the steps' first thing of its kind (planner/script_binding.py)."""
from __future__ import annotations

from dataclasses import fields, replace
from typing import Callable

from nlu import words as W
from nlu.context import Context
from nlu.lexicon import Entity, Lexicon, Token
from nlu.parser import parse
from nlu.reference import resolve
from nlu.grounding import resolve_instruction
from nlu.taught import with_articles
from nlu.semantics import Again, Arg, Fragment, Instruct, Instruction, Reading

Read = Callable[[Reading, list[Token]], None]
Swap = tuple[str, str]

# Where the changes said with a use may begin: "but ...", "use ...", "with ...", or a thing "instead of" another.
_OPENERS = ("BUT", "V_USE", "WITH")
# What joins one change to the next ("pliers instead of wrench, hammer instead of mallet").
_JOINS = ("COMMA", "AND", "SEQ", "BUT", "THEN")


# What asks for the last task again, before its changes ("do it again, but with the blue block").
_AGAIN = tuple(sorted({*W.AGAIN_PHRASES, "same as before", "the same as before", "like before", "same as last time",
                       "do the same as before", "do it like before", "do the same thing", "the same", "same",
                       "the same thing", "do likewise", "likewise"}, key=lambda p: -len(p.split())))
# Said before a request to do the last task again with other things: "Now do that with the blue block.", "Great.
# Now do the same for the yellow one.", "OK so do it again with the mallet."
_LEADS = ("now", "ok", "okay", "so", "and", "great", "good", "nice", "alright", "right", "please", "cool", "then",
          "next", "perfect", "thanks", "thank", "you", "can", "could", "would", "will")
# What opens the thing the task is done with this time, when it is no change said with "with" or "instead":
# "the same for the blue one", "likewise to the Alpha desk" is a change of place, read as said.
_FOR = ("for", "on", "about")
_POLITE = ("please", "thanks", "too", "as", "well", "now", "pls", "plz")  # "..., the green box too please"


def again_changed(text: str, lexicon: Lexicon, ctx: Context) -> Again | None:
    """'Do it again, but with the blue block.', 'same as before but to the Alpha desk': the last task again, with
    these things in place of its own; None when the line is no such thing."""
    if ctx.teaching:
        return None
    tokens = lexicon.tag(text)
    while tokens and (tokens[0].text in _LEADS or tokens[0].kind in ("COMMA", "SEQ")):
        tokens = tokens[1:]
    words = [t.text for t in tokens]
    n = next((len(p.split()) for p in _AGAIN if words[:len(p.split())] == p.split()), 0)
    rest = [t for t in tokens[n:] if t.kind not in ("AGAIN",)]
    while rest and (rest[0].kind in _JOINS or rest[0].text in _FOR):
        rest = rest[1:]
    while rest and (rest[-1].text in _POLITE or rest[-1].kind in ("COMMA", "SEQ", "SKIP", "THANKS")):
        rest = rest[:-1]
    if not n or not rest:
        return None
    swaps = _changes(rest, lexicon, ctx)
    return Again(swaps=swaps) if swaps else None


def taught_actions(lexicon: Lexicon) -> frozenset[str]:
    """The actions of the verbs taught at run time (a built-in word taught for things too: "serve")."""
    return frozenset(v.action for v in (*lexicon.taught.values(), *lexicon.shadowed.values()))


def with_use_changes(read: Read, lexicon: Lexicon, ctx: Context) -> Read:
    """`read`, and when the line cannot be read so, read as a taught verb's use followed by its changes."""
    def read_changed(reading: Reading, tokens: list[Token]) -> None:
        read(reading, tokens)
        if reading.problem is None or reading.problem.pending or reading.talk or not lexicon.taught \
                or _as_things(reading, lexicon, ctx):
            return
        arity = {v.action: v.arity for v in (*lexicon.taught.values(), *lexicon.shadowed.values())}
        for k in range(1, len(tokens)):
            tail = tokens[k:]
            if tail[0].kind not in _OPENERS and tokens[k - 1].kind not in ("COMMA", "SEQ") \
                    and not any(t.kind == "INSTEAD" for t in tail):
                continue
            head = Reading(said=reading.said, skipped=list(reading.skipped), remarks=list(reading.remarks))
            read(head, tokens[:k])
            ins = head.resolved
            # the use whole, with all its things: "seat" alone is not "seat the bolt"
            if head.problem is not None or ins is None or ins.action not in arity or head.steps \
                    or head.corrects is not None or len(ins.args) < arity[ins.action]:
                continue
            swaps = _changes(tail, lexicon, ctx)
            if swaps is None:
                continue
            head.resolved = replace(ins, swaps=(*ins.swaps, *swaps))
            head.notes.append(f"used with {_shown(swaps)}")
            for f in fields(Reading):
                setattr(reading, f.name, getattr(head, f.name))
            return
    return read_changed


def _as_things(reading: Reading, lexicon: Lexicon, ctx: Context) -> bool:
    """A taught verb's thing that its preposition made a place, read as the thing it names ("show off the blue
    block": "off" is the verb's, no place's). Whether it could be."""
    said = reading.utterance
    if not isinstance(said, Instruct) or said.instruction.action not in taught_actions(lexicon) \
            or reading.corrects is not None or not any(a.sem_type == "location" for a in said.instruction.args):
        return False
    ins = said.instruction
    loose = replace(ins, args=tuple(replace(a, sem_type="any") if a.sem_type == "location" else a for a in ins.args))
    got = resolve_instruction(loose, lexicon, ctx, {})
    if not isinstance(got, Instruction):
        return False
    reading.problem, reading.resolved = None, got
    reading.notes.append("a taught verb's thing, read as what it names")
    return True


def changed_part(reading: Reading, parsed: Fragment, lexicon: Lexicon, ctx: Context, before: bool) -> bool:
    """A part said next ("Pliers instead of the wrench.", "use the milk") that changes a taught task not
    started or under way: the latest such part, with the swap. `before`: only when what it rejects is no
    thing the part names (then it is no slot's), else when no slot took it. Whether it was."""
    taught = taught_actions(lexicon)
    new = _thing(parsed.part, lexicon, ctx)
    old = _thing(parsed.rejected, lexicon, ctx) if parsed.rejected is not None else None
    if new is None or (parsed.rejected is not None and old is None) or (before and old is None):
        return False
    for i in ctx.search_order():
        part = ctx.parts[i]
        if part.action not in taught or (before and old in {a.symbol for a in part.args}):
            continue
        reading.corrects, reading.part = part, i
        swaps = tuple(s for s in part.swaps if s[1] != (old or "") or not old) + ((new, old or ""),)
        reading.resolved = replace(part, swaps=swaps)
        reading.notes.append(f"changes {part.action}: {_shown(((new, old or ''),))}")
        return True
    return False


def _changes(tail: list[Token], lexicon: Lexicon, ctx: Context) -> tuple[Swap, ...] | None:
    """The swaps the words after a use say, each part parsed as a fragment; None when a part is none."""
    parts: list[list[Token]] = [[]]
    for t in tail:
        if t.kind in _JOINS:
            parts.append([])
        else:
            parts[-1].append(t)
    swaps: list[Swap] = []
    for words in (_without_when(p) for p in parts if p):
        parsed = parse(" ".join(t.text for t in words), with_articles(_without_its_step(words), Token, always=True), lexicon)
        if not isinstance(parsed, Fragment):
            return None
        new = _thing(parsed.part, lexicon, ctx)
        old = _thing(parsed.rejected, lexicon, ctx) if parsed.rejected is not None else ""
        if new is None or old is None:
            return None
        swaps.append((new, old))
    return tuple(swaps) or None


# When a change holds, said after it: "use the hammer for the whack this time", "the milk for once".
_WHEN = (("this", "time"), ("this", "once"), ("for", "once"), ("just", "this", "time"), ("for", "now"), ("today",),
         ("instead",), ("now",), ("please",), ("this", "one", "time"))


def _without_when(words: list[Token]) -> list[Token]:
    """A change's words without when it holds at their end (it holds for this use, as every change said so does)."""
    said = [t.text.lower() for t in words]
    for when in sorted(_WHEN, key=len, reverse=True):
        if len(said) > len(when) and tuple(said[-len(when):]) == when:
            return _without_when(words[:-len(when)])
    return words


def _without_its_step(words: list[Token]) -> list[Token]:
    """'use the hammer for the whack': the step it is for is not said to the planner (the thing's kind finds it)."""
    for i, t in enumerate(words):
        if t.kind == "FOR" and i and all(w.kind in ("DET", "V_TOOL", "NOUN") for w in words[i + 1:]):
            return words[:i]
    return words


def _thing(arg: Arg | None, lexicon: Lexicon, ctx: Context) -> str | None:
    """The one thing of the world an argument names, or None."""
    if arg is None or arg.sem_type not in ("any", "tool", "object", "location"):
        return None
    got = resolve(arg.ref, "any", lexicon.entities, ctx.discourse)
    return got.symbol if isinstance(got, Entity) else None


def _shown(swaps: tuple[Swap, ...]) -> str:
    return ", ".join(f"{new} instead of {old}" if old else new for new, old in swaps)


__all__ = ["again_changed", "changed_part", "taught_actions", "with_use_changes"]
