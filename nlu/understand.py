"""One utterance through nlu: tag, repair, parse, resolve and apply to what it corrects — or a Problem."""
from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Callable

from nlu.correction import inherit_heads, is_correction, slots_to_try
from nlu.inference import (
    fit_for,
    place_follows_object,
    refuse_unfit_tool,
    switch_to_the_tools_use,
)
from nlu.lexicon import Entity, Lexicon
from nlu.parser import EDIT_KINDS, parse
from nlu.reference import Discourse, resolve
from nlu.repair import repair
from nlu.semantics import Arg, Instruction, Problem, Reading

_SKIP = EDIT_KINDS + ("FILLER", "COMMA", "PLEASE")


@dataclass
class Context:
    """What an utterance is understood against: the world's state and the conversation so far."""

    discourse: Discourse = field(default_factory=Discourse)
    last: Instruction | None = None  # the most recent instruction: what a correction would correct
    where: Callable[[str], str | None] = lambda symbol: None  # the place an object is on now
    question: Problem | None = None  # a "Which block do you mean" just asked, waiting for its answer
    salient: tuple[str, ...] = ()  # things that win a tie: while teaching, what the taught phrase names


def understand(text: str, lexicon: Lexicon, ctx: Context | None = None) -> Reading:
    """Read one utterance; the Reading keeps every stage for `:why`."""
    ctx = ctx or Context()
    reading = Reading(said=text)
    tokens = lexicon.tag(text)
    unknown = [t for t in tokens if t.kind == "UNKNOWN"]
    if unknown:
        # An imperative starts with its verb, so an unknown first content word is an unknown action.
        content = [t for t in tokens if t.kind not in _SKIP]
        if content and content[0] is unknown[0]:
            reading.problem = Problem(f"I don't know how to {unknown[0].text}.")
        else:
            reading.problem = Problem(f"I don't know the word '{unknown[0].text}'.")
        return reading
    repaired, note = repair(tokens)
    parsed = parse(text, repaired, lexicon, note)
    if isinstance(parsed, Problem):
        reading.problem = parsed
        return reading
    reading.utterance = parsed
    if note:
        reading.notes.append(note)
    if parsed.kind == "instruction" and parsed.instruction is not None:
        ins = parsed.instruction
        heads: dict[int, str] = {}
        if is_correction(parsed, ctx.last):
            assert ctx.last is not None
            reading.corrects = ctx.last
            heads = inherit_heads(ctx.last, ins)
        _settle(reading, resolve_instruction(ins, lexicon, ctx, heads))
        _refuse_unfit_tool(reading, lexicon)
        if reading.problem is not None and reading.corrects is not None:
            reading.problem = replace(reading.problem, corrects=reading.corrects)
    elif parsed.kind == "fragment" and parsed.fragment is not None and ctx.question and ctx.question.pending:
        _settle(reading, answer(ctx.question, parsed.fragment, lexicon, ctx))
        _refuse_unfit_tool(reading, lexicon)  # the question's instruction said its verb
        if reading.problem is not None and not reading.problem.candidates:  # the question stays open
            reading.problem = replace(reading.problem, pending=ctx.question.pending,
                                      candidates=ctx.question.candidates, corrects=ctx.question.corrects)
        reading.corrects = ctx.question.corrects
        reading.notes.append("answers the question asked")
    elif parsed.kind == "fragment" and parsed.fragment is not None:
        if ctx.last is None:
            reading.problem = Problem(f"What should I do with {parsed.fragment.ref.words}?")
        else:
            _settle(reading, substitute(ctx.last, parsed.fragment, lexicon, ctx))
            if reading.resolved is not None:
                reading.corrects = ctx.last
                # the verb was not said again: a tool not for it does what it is for instead
                reading.resolved = switch_to_the_tools_use(reading.resolved, lexicon, reading)
    return reading


def answer(question: Problem, part: Arg, lexicon: Lexicon, ctx: Context) -> Instruction | Problem:
    """The answer to "Which block do you mean: ...?" picks among the things the question named."""
    assert question.pending is not None
    ins, i = question.pending
    slot = ins.args[i]
    found = resolve(part.ref, slot.sem_type, lexicon.entities, ctx.discourse, head=slot.ref.head,
                    among=question.candidates)
    if isinstance(found, Problem):
        # Not one of those named: the person may have changed their mind ("Actually, the arch one").
        found = resolve(part.ref, slot.sem_type, lexicon.entities, ctx.discourse, head=slot.ref.head)
    if isinstance(found, Problem):
        return replace(found, pending=question.pending, corrects=question.corrects,
                       candidates=found.candidates or question.candidates)
    return resolve_instruction(ins, lexicon, ctx, {}, keep={i: found.symbol})


def _refuse_unfit_tool(reading: Reading, lexicon: Lexicon) -> None:
    """An instruction that said its verb, with a tool not for it ("hit ... with the screwdriver"): refused."""
    if reading.resolved is not None:
        _settle(reading, refuse_unfit_tool(reading.resolved, lexicon))
        if reading.problem is not None:
            reading.resolved = None


def _settle(reading: Reading, result: Instruction | Problem) -> None:
    if isinstance(result, Problem):
        reading.problem = result
    else:
        reading.resolved = result


def substitute(old: Instruction, part: Arg, lexicon: Lexicon, ctx: Context) -> Instruction | Problem:
    """Put a partial correction into the slot of the old instruction that its type (and head noun) fits."""
    first_problem: Problem | None = None
    for i in slots_to_try(old, part):
        slot = old.args[i]
        ref = part.ref
        found = resolve(ref, slot.sem_type, lexicon.entities, ctx.discourse, head=slot.ref.head,
                        exclude=(slot.symbol,) if slot.symbol else (), prefer=fit_for(old.action, lexicon))
        if isinstance(found, Problem):
            if first_problem is None and found.candidates:
                first_problem = found
            continue
        new = old.with_arg(i, Arg(slot.sem_type, ref, slot.role))
        # The other slots are read again from their own words: "the block" from the Beta desk is the block there.
        unresolved = replace(new, args=tuple(a if j == i else replace(a, symbol=None) for j, a in enumerate(new.args)))
        result = resolve_instruction(unresolved, lexicon, ctx, {}, keep={i: found.symbol})
        return place_follows_object(result, i, lexicon, ctx.where, ctx.discourse)
    if first_problem is not None:
        return first_problem
    return Problem(f"I don't see how {part.ref.words} fits what you asked.")


def resolve_instruction(
    ins: Instruction,
    lexicon: Lexicon,
    ctx: Context,
    heads: dict[int, str],
    keep: dict[int, str] | None = None,
) -> Instruction | Problem:
    """Ground every slot; places first, so "the block from the Alpha desk" means the block on it."""
    keep = keep or {}
    args = list(ins.args)
    found: dict[int, Entity] = {}
    place = None
    order = sorted(range(len(args)), key=lambda i: args[i].sem_type != "location")
    for i in order:
        arg = args[i]
        if (arg.symbol is not None or arg.ref.pronoun == "something") and i not in keep:
            continue  # directions and distances come resolved; "something" is an open slot (a parameter)
        if i in keep:
            e = next(x for x in lexicon.entities if x.symbol == keep[i])
        else:
            on = place if arg.sem_type == "object" and place else None
            got = resolve(arg.ref, arg.sem_type, lexicon.entities, ctx.discourse, heads.get(i), ctx.where, on,
                          prefer=ctx.salient)
            if isinstance(got, Problem) and on is not None and ins.action == "retrieveFrom":
                # Beyond the paper (§6): the description no longer fits at the corrected place; if one
                # thing is there, the person surely means it.
                there = [x for x in lexicon.entities if x.sem_type == "object" and ctx.where(x.symbol) == on]
                if len(there) == 1:
                    got = there[0]
            if isinstance(got, Problem):
                partial = replace(ins, args=tuple(args))
                return replace(got, pending=(partial, i)) if got.candidates else got
            e = got
        found[i] = e
        args[i] = replace(arg, symbol=e.symbol)
        if arg.role == "from" and arg.sem_type == "location":
            place = e.symbol
    for i in sorted(found):
        ctx.discourse.mention(found[i])
    result = replace(ins, args=tuple(args))
    return _check_swaps(result, found, lexicon)


def _check_swaps(ins: Instruction, found: dict[int, Entity], lexicon: Lexicon) -> Instruction | Problem:
    """'with fries instead of grapes': both must be foods, and the meal must have the one replaced."""
    if not ins.swaps:
        return ins
    meal = next((e for e in found.values() if e.sem_type == "meal"), None)
    foods = {e.kind: e for e in lexicon.entities if e.sem_type == "food"}
    swaps = []
    for new, old in ins.swaps:
        if new not in foods or old not in foods:
            return Problem(f"I don't know the food '{new if new not in foods else old}'.")
        if meal is not None and foods[old].symbol not in meal.parts:
            return Problem(f"{meal.label[:1].upper()}{meal.label[1:]} has no {old}.")
        swaps.append((foods[new].symbol, foods[old].symbol))
    return replace(ins, swaps=tuple(swaps))


__all__ = ["understand", "Context", "Reading"]
