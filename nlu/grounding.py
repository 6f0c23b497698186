"""Grounding an instruction's slots in the world's things, and putting a partial correction into the slot it fits."""
from __future__ import annotations

from dataclasses import replace

from nlu import words as W
from nlu.context import Context
from nlu.correction import slots_to_try
from nlu.fragment_types import thing_kind
from nlu.inference import fit_for, place_follows_object
from nlu.lexicon import Entity, Lexicon
from nlu.reference import resolve
from nlu.semantics import Arg, Instruction, Problem, Ref
from nlu.put_where import with_place
from nlu.words import UNITS


def substitute(old: Instruction, part: Arg, lexicon: Lexicon, ctx: Context,
               rejected: tuple[str, ...] = ()) -> Instruction | Problem:
    """Put a partial correction into the slot of the old instruction that its type (and head noun) fits;
    a contrast ("not the Beta desk, the Alpha desk") first tries the slot holding what it rejects."""
    first_problem: Problem | None = None
    order = slots_to_try(old, part)
    order = sorted(order, key=lambda i: old.args[i].symbol not in rejected) if rejected else order
    if part.sem_type in ("direction", "distance", "meal", "angle", "heading", "sense"):
        return _substitute_value(old, part, lexicon, ctx)
    kind = thing_kind(part.ref, lexicon)
    for i in order:
        slot = old.args[i]
        ref = part.ref if kind is None or kind in part.ref.words else replace(part.ref, head=kind, mods=())
        if kind is not None and slot.sem_type == "location":
            continue  # "actually, the juice" is the orange juice, never its bin: it corrects a thing
        found = _resolve_in_slot(ref, slot, old, lexicon, ctx)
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
    placed = with_place(old, part)
    if placed is not None:  # "Put it down." ... "On the Beta desk.": where it goes (nlu/put_where.py)
        return resolve_instruction(placed, lexicon, ctx, {}, keep={0: old.args[0].symbol} if old.args[0].symbol else {})
    return Problem(f"I don't see how {part.ref.words} fits what you asked.")


def _resolve_in_slot(ref: Ref, slot: Arg, old: Instruction, lexicon: Lexicon, ctx: Context) -> Entity | Problem:
    """A fragment in a slot: "red" after "grab the yellow block" is the red block (the slot's noun), if there
    is one; otherwise whatever red thing fits."""
    def find(r: Ref) -> Entity | Problem:
        return resolve(r, slot.sem_type, lexicon.entities, ctx.discourse, head=slot.ref.head,
                       exclude=(slot.symbol,) if slot.symbol else (), prefer=fit_for(old.action, lexicon))
    if ref.head is None and ref.pronoun is None and ref.mods and slot.ref.head:
        found = find(replace(ref, head=slot.ref.head))
        if isinstance(found, Entity):
            return found
    return find(ref)


def _substitute_value(old: Instruction, part: Arg, lexicon: Lexicon, ctx: Context) -> Instruction | Problem:
    """A direction, a number of steps or a meal in place of the old one ("right, sorry", "no, two steps",
    "meal two"); a bare number after a meal is its number ("Deliver meal three." ... "No, two.")."""
    numeric = [i for i, a in enumerate(old.args) if a.sem_type in ("distance", "angle")]
    for i, slot in enumerate(old.args):
        if part.sem_type == "distance" and part.ref.head is None and slot.ref.head in UNITS and numeric:
            # "three" after "forward two feet": three feet
            n = float(part.symbol or 0)
            ref = Ref(f"{part.symbol} {slot.ref.head}", head=slot.ref.head, mods=(part.symbol or "",))
            return old.with_arg(i, Arg("distance", ref, slot.role, f"{n * UNITS[slot.ref.head]:g}"))
        if part.sem_type == "distance" and slot.sem_type == "angle" and "distance" not in {a.sem_type for a in old.args}:
            if part.ref.head in UNITS:  # "turn right" ... "two inches": a length is no angle; asked, never coerced
                return Problem(f"A turn goes by degrees, not by {part.ref.head}: how many degrees should I turn?")
            return old.with_arg(i, Arg("angle", Ref(f"{part.symbol} degrees"), slot.role, part.symbol))
        if part.sem_type == "angle" and slot.sem_type == "distance" and "angle" not in {a.sem_type for a in old.args}:
            return Problem(f"I go by a length, not by {part.ref.words}: how far should I go?")
        if slot.sem_type == part.sem_type and part.sem_type in ("direction", "distance", "angle", "heading", "sense"):
            return old.with_arg(i, replace(part, role=slot.role))
        if slot.sem_type == "meal" and part.sem_type in ("meal", "distance"):
            ref = part.ref if part.sem_type == "meal" else replace(slot.ref, mods=(_number_word(part.symbol),))
            return resolve_instruction(old.with_arg(i, Arg("meal", ref, slot.role)), lexicon, ctx, {}, keep={})
    return Problem(f"I don't see how {part.ref.words} fits what you asked.")


def _number_word(digits: str | None) -> str:
    return next((w for w, n in W.NUMBERS.items() if str(n) == digits), digits or "")


def resolve_instruction(
    ins: Instruction,
    lexicon: Lexicon,
    ctx: Context,
    heads: dict[int, str],
    keep: dict[int, str] | None = None,
    exclude: tuple[str, ...] = (),
    near: str | None = None,
) -> Instruction | Problem:
    """Ground every slot; places first, so "the block from the Alpha desk" means the block on it.
    exclude: what a contrast rules out ("the block, not the red one");
    near: a place whose things win a tie (where an earlier part of a sequence leaves the robot)."""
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
                          prefer=ctx.salient + _things_at(near, lexicon, ctx) +
                          (ctx.held if ins.action == "placeObject" else ()), reject=exclude)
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
        # a taught verb's thing is typed by what it is, so a correction finds its slot like any other's
        args[i] = replace(arg, symbol=e.symbol, sem_type=e.sem_type if arg.sem_type == "any" else arg.sem_type)
        if arg.role == "from" and arg.sem_type == "location":
            place = e.symbol
    for i in sorted(found):
        ctx.discourse.mention(found[i])
    result = replace(ins, args=tuple(args))
    return _check_swaps(result, found, lexicon)


def _things_at(place: str | None, lexicon: Lexicon, ctx: Context) -> tuple[str, ...]:
    if place is None:
        return ()
    return tuple(e.symbol for e in lexicon.entities if ctx.where(e.symbol) == place)


def _check_swaps(ins: Instruction, found: dict[int, Entity], lexicon: Lexicon) -> Instruction | Problem:
    """'with fries instead of grapes': both must be foods, and the meal must have the one replaced."""
    if not ins.swaps or ins.action != "deliver":  # a taught verb's swaps are things already (nlu/use_changes.py)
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
