"""One utterance through nlu: tag, repair, parse, resolve and apply to what it corrects — or a Problem."""
from __future__ import annotations

from dataclasses import replace
from typing import assert_never

from nlu import talk
from nlu.answering import answer
from nlu.aside_reading import read_around_asides
from nlu.asides import mark_asides
from nlu.whole_lines import whole_line
from nlu.motion_forms import MORE
from nlu.line_readers import read_whole_line
from nlu.second_reading import read_second
from nlu import words as W
from nlu.context import Context
from nlu.continuation import orders_next
from nlu.taught import said_in_part
from nlu.correction import inherit_heads, is_correction, tool_kept
from nlu.grounding import resolve_instruction, substitute
from nlu.inference import ask_for_tool, refuse_unfit_tool, switch_to_the_tools_use
from nlu.skipping import may_read_without, read_without
from nlu.unknown_words import drop_unknown, note_guesses
from nlu.use_changes import changed_part, with_use_changes
from nlu.step_words import step_tokens, them_as_it
from nlu.plural import THEM, spread_them
from nlu.quantified import count_out
from nlu.lexicon import SKIPPED_KINDS, Entity, Lexicon, Token
from nlu.parser import parse
from nlu.reference import resolve
from nlu.repair import MAX_WORDS, repair
from nlu.too_long import MAX_CHARS, too_long
from nlu.open_slots import wait_for_answer
from nlu.semantics import (
    Again, Arg, AskLessons, Cancel, Cannot, DefineMeal, EditLesson, EditScript, Forget, Fragment, Halt, Instruct,
    Instruction, Negate, Problem, Question, Reading, Resume, Sequence, Social, Stop, SwapFoods, TaskUtterance, Teach, TeachEnd,
)
from sim2d import catalog

ASK_INSTEAD = "What should I do instead?"
TOOL_USES = tuple(u.action for u in catalog.TOOL_USES)  # the actions that need a tool


def understand(text: str, lexicon: Lexicon, ctx: Context | None = None) -> Reading:
    """Read one utterance; the Reading keeps every stage for `:why`. A clause that adds no step ("..., because
    the patient is waiting") is left out when the line reads whole without it."""
    ctx = ctx or Context()
    if (reply := too_long(text)) is not None:  # counted, not read: a megabyte pasted is answered at once
        return Reading(said=text[:MAX_CHARS], problem=Problem(reply))
    whole = read_whole_line(text, lexicon, ctx, lambda line: _understand(line, lexicon, ctx))  # nlu/line_readers.py
    if whole is not None:
        return whole
    reading = read_around_asides(text, lexicon, ctx, lambda plain: _understand(plain, lexicon, ctx)) \
        or _understand(text, lexicon, ctx)
    return read_second(reading, text, lexicon, ctx, lambda line: _understand(line, lexicon, ctx))


def _understand(text: str, lexicon: Lexicon, ctx: Context) -> Reading:
    reading = Reading(said=text)
    if not any(ch.isalnum() for ch in text):  # ",,,", "'", "...": marks, no words (any script's letters count)
        reading.problem = Problem("I did not catch any words there.")
        return reading
    said = whole_line(text, lexicon, ctx, reading)
    if said is None:  # a lesson's frame or edit, a question, an order picking from nothing: read whole
        return reading
    text = said
    counted = count_out(text, lexicon, ctx)  # "put both blocks on the Beta desk": each block named
    if counted.reply is not None:
        reading.problem = Problem(counted.reply)
        return reading
    text = counted.text or text
    # "you pick up the block", "step 2, ...", "..., thanks"; then "Harold, ...", "... nice and gentle": no slot needs them
    tokens = them_as_it(spread_them(mark_asides(step_tokens(text, lexicon, ctx))), ctx)
    if any(t.text == THEM and t.kind == "UNKNOWN" for t in tokens):  # no things named before it in the line
        reading.problem = Problem("Which things do you mean by 'them'? Name them in the same line.")
        return reading
    if len(tokens) > MAX_WORDS:
        reading.problem = Problem(f"That is more than {MAX_WORDS} words; please say it in shorter parts.")
        return reading
    flagged = talk.flags_correction(tokens) or ctx.halted
    reading.question = talk.is_question(tokens)
    reading.skipped = [t.text for t in tokens if t.kind in SKIPPED_KINDS]
    note_guesses(reading, tokens, ctx)
    kept = drop_unknown(reading, tokens)
    read = with_use_changes(lambda trial, words: _read(trial, words, lexicon, ctx), lexicon, ctx)  # "..., but use X"
    if reading.problem is None:
        read(reading, kept)
    else:  # "Where should I put it?" about a place the world has not: the answer fills it
        wait_for_answer(reading, tokens, lexicon, ctx, read)
    if may_read_without(reading, tokens):  # "use the milk this time": read without what fills no slot
        read_without(reading, tokens, read)
    # in a lesson, a taught phrase's word may say the lesson's own name ("hide by the cabinet instead")
    taught_in_part = None if ctx.lesson_steps else said_in_part(reading.unknown, lexicon.taught)
    if taught_in_part is not None and (reading.resolved is not None or reading.steps):  # "go wave hello to the desk": not done as "go to the desk"
        reading.problem, reading.resolved, reading.steps, reading.remarks = Problem(taught_in_part), None, [], []
    if ctx.lesson_steps and reading.corrects is not None and not flagged and orders_next(text):
        reading.corrects, reading.part = None, None  # "Then the milk.": the step before again, with the milk
    if reading.problem is None and reading.resolved is not None and reading.part is not None \
            and reading.part < len(ctx.parts) - 1 and not reading.steps:
        later = reread_after(ctx.parts, reading.part, reading.resolved, lexicon, ctx)
        reading.steps = later if isinstance(later, list) else [reading.resolved, *ctx.parts[reading.part + 1:]]
    if reading.problem is not None and reading.question and not reading.problem.pending:
        # "Wait, are you going to the Alpha desk?": a question not understood is no correction
        reading.problem, reading.talk = None, True
        return reading
    if reading.problem is not None and flagged and talk.names_task(tokens, True) and ctx.parts \
            and not reading.problem.pending:
        # Beyond the paper: a correction that is not understood must not leave the robot doing what the
        # person just rejected. It halts and asks (safety).
        reading.halt = True
        if not reading.problem.reply.endswith("?"):
            reading.problem = replace(reading.problem, reply=f"{reading.problem.reply} {ASK_INSTEAD}")
    elif reading.problem is not None and reading.problem.pending and flagged and ctx.parts:
        reading.halt = True  # "No, the block." -> "Which block do you mean ...?": halted while it asks
    return reading


def _read(reading: Reading, tokens: list[Token], lexicon: Lexicon, ctx: Context) -> None:
    repaired, note = repair(tokens)
    if reading.talk or not repaired:
        reading.talk = True
        return
    serving = ctx.last is not None and ctx.last.action == "deliver" and ctx.under_way is not None
    parsed = parse(reading.said, repaired, lexicon, note, meal=serving)  # "swap ...": the meal's, while served
    if isinstance(parsed, Problem):
        if not talk.names_task(tokens) and not talk.flags_correction(tokens):
            reading.talk = True  # "Hello there." is not a failed instruction
            return
        # A word skipped as filling no slot did fill one after all: it is named, not "I don't understand".
        named = [w for w in reading.unknown if w.lower() not in W.TALK_WORDS]
        reading.problem = Problem(f"I don't know the word '{named[0]}'.") if named else parsed
        return
    if ctx.halted and not parsed.edit_terms and isinstance(parsed, TaskUtterance):
        parsed = replace(parsed, edit_terms=("(after the halt)",))  # the person was asked what to do instead
    reading.utterance = parsed
    if note:
        reading.notes.append(note)
    match parsed:
        case Instruct():
            _instruction(reading, parsed, lexicon, ctx)
        case Sequence():
            _sequence(reading, parsed, lexicon, ctx)
        case Negate():
            _negation(reading, parsed, lexicon, ctx)
        case SwapFoods(meal=None):
            _settle(reading, _swap_meal(ctx, None, parsed.swaps, lexicon, reading))
        case Fragment(part=part) | SwapFoods(meal=Arg() as part) if ctx.question and ctx.question.pending:
            _answer_question(reading, ctx.question, part, lexicon, ctx)
        case Fragment():
            _fragment(reading, parsed, lexicon, ctx)
        case SwapFoods(meal=Arg() as meal):
            _settle(reading, _meal_swapped(meal, parsed.swaps, lexicon, ctx, reading))
        case Stop() | Cancel() | Halt() | Resume() | Social() | Question() | DefineMeal() | Teach() | TeachEnd() \
                | Forget() | EditScript() | EditLesson() | Cannot() | Again() | AskLessons():
            pass  # nothing to resolve against the world here: the conversation policy acts on them
        case _:
            assert_never(parsed)


def _answer_question(reading: Reading, question: Problem, part: Arg, lexicon: Lexicon, ctx: Context) -> None:
    """A part said while a "Which block do you mean ...?" waits: it answers the question."""
    _settle(reading, answer(question, part, lexicon, ctx))
    _refuse_unfit_tool(reading, lexicon)  # the question's instruction said its verb
    if reading.problem is not None and not reading.problem.candidates:  # the question stays open
        reading.problem = replace(reading.problem, pending=question.pending,
                                  candidates=question.candidates, corrects=question.corrects)
    reading.corrects = question.corrects
    reading.notes.append("answers the question asked")


def _instruction(reading: Reading, parsed: Instruct, lexicon: Lexicon, ctx: Context) -> None:
    ins = parsed.instruction
    heads: dict[int, str] = {}
    more = MORE in reading.notes and not parsed.flagged_correction  # "a bit more": one motion more, no refinement
    part = None if more else _corrected_part(parsed, ins, ctx)
    if part is not None:
        reading.corrects, reading.part = ctx.parts[part], part
        heads = inherit_heads(ctx.parts[part], ins)
    exclude = _rejected_symbols(parsed, lexicon, ctx)
    if _needs_tool(ins) and parsed.flagged_correction:  # "no, loosen it": with the tool the step was said with
        ins = tool_kept(ctx.parts[part] if part is not None else ctx.last, ins) or ins
    if _needs_tool(ins):  # "Tighten the bolt." ... "the spanner": the answer fills the tool's slot
        reading.problem = ask_for_tool(ins, lexicon)
        return
    _settle(reading, resolve_instruction(ins, lexicon, ctx, heads, exclude=exclude))
    _refuse_unfit_tool(reading, lexicon)
    if reading.problem is not None and reading.corrects is not None:
        reading.problem = replace(reading.problem, corrects=reading.corrects)


def _refines(old: Instruction, new: Instruction) -> bool:
    """The new instruction says all the old one said, and something it did not (a value left to a default)."""
    if old.action != new.action or len(old.args) != len(new.args):
        return False
    said = [(a, b) for a, b in zip(old.args, new.args) if a.ref.words]
    added = [(a, b) for a, b in zip(old.args, new.args) if not a.ref.words and b.ref.words]
    return bool(added) and all(a.symbol == b.symbol for a, b in said)


def _needs_tool(ins: Instruction) -> bool:
    return ins.action in TOOL_USES and len(ins.args) < 2


def _corrected_part(parsed: Instruct, ins: Instruction, ctx: Context) -> int | None:
    """Which part of the last task an instruction corrects, in the order corrections search the parts: one
    flagged that shares its structure, a move said without its verb, or a refinement of it."""
    for i in ctx.search_order():
        if is_correction(parsed, ctx.parts[i]):
            return i
        if ins.verb == "" and ctx.parts[i].action == ins.action and (parsed.flagged_correction or not ctx.lesson_steps):
            return i  # "two steps left" after a move: a move said without its verb corrects the move
        if _refines(ctx.parts[i], ins):
            return i  # "go east" ... "go east five feet": the same, with a value it left out
    return None


def _sequence(reading: Reading, parsed: Sequence, lexicon: Lexicon, ctx: Context) -> None:
    """'Go to the Alpha desk and pick up the red block': each part resolved in order, so "it" in a later
    part is what an earlier one named."""
    steps: list[Instruction] = []
    for ins in parsed.steps:
        if isinstance(ins, Arg):  # "... and then the city": the part before, with this in its slot
            if not steps:
                reading.problem = Problem(f"What should I do with {ins.ref.words}?")
                return
            got_part = substitute(steps[-1], ins, lexicon, ctx)
            if isinstance(got_part, Problem):
                reading.problem = got_part
                return
            steps.append(got_part)
            continue
        if _needs_tool(ins):
            # "Grab the hammer and hit the bolt": with the tool an earlier part took in hand
            held = next((a for s in reversed(steps) for a in s.args
                         if a.sem_type == "object" and any(e.symbol == a.symbol and e.sem_type == "tool"
                                                           for e in lexicon.entities)), None)
            if held is None:
                reading.problem = Problem("What should I use?")
                return
            ins = replace(ins, args=(*ins.args, Arg("tool", held.ref, "with", held.symbol)))
        got = resolve_instruction(ins, lexicon, ctx, {}, near=_place_of(steps, lexicon))
        if isinstance(got, Problem):
            reading.problem = got if not got.pending else replace(got, pending=None, candidates=())
            return
        checked = refuse_unfit_tool(got, lexicon)
        if isinstance(checked, Problem):
            reading.problem = checked
            return
        steps.append(checked)
    reading.steps = steps
    if parsed.flagged_correction and ctx.parts:
        reading.corrects, reading.part = ctx.parts[-1], len(ctx.parts) - 1
    reading.resolved = steps[0]


def _place_of(steps: list[Instruction], lexicon: Lexicon) -> str | None:
    """Where the parts before leave the robot: "go to the Alpha desk and pick up the block" means the block there."""
    places = {e.symbol for e in lexicon.entities if e.sem_type == "location"}
    return next((a.symbol for s in reversed(steps) for a in reversed(s.args) if a.symbol in places), None)


def reread_after(parts: tuple[Instruction, ...], k: int, new: Instruction, lexicon: Lexicon,
                 ctx: Context) -> list[Instruction] | Problem:
    """A correction of part k of a sequence: the parts after it are read again from their words, so "the
    block" after "actually, the Beta desk" is the block there."""
    steps = [new]
    for ins in parts[k + 1:]:
        words = replace(ins, args=tuple(a if a.sem_type in ("direction", "distance") else replace(a, symbol=None)
                                        for a in ins.args))
        got = resolve_instruction(words, lexicon, ctx, {}, near=_place_of(steps, lexicon))
        if isinstance(got, Problem):
            return got
        steps.append(got)
    return steps


def _negation(reading: Reading, parsed: Negate, lexicon: Lexicon, ctx: Context) -> None:
    """'Don't hit it': resolved as far as it can be; the session cancels what it names."""
    ins = parsed.instruction
    if ins is None:
        reading.problem = Problem("What should I not do?")
        return
    got = resolve_instruction(ins, lexicon, ctx, {})
    reading.negated = got if isinstance(got, Instruction) else ins


def _rejected_symbols(parsed: Instruct | Fragment, lexicon: Lexicon, ctx: Context) -> tuple[str, ...]:
    """What "not the Beta desk" rules out."""
    if parsed.rejected is None:
        return ()
    if parsed.rejected.symbol is not None:  # a direction or a number comes resolved
        return (parsed.rejected.symbol,)
    got = resolve(parsed.rejected.ref, "any", lexicon.entities, ctx.discourse)
    return (got.symbol,) if isinstance(got, Entity) else ()


def _fragment(reading: Reading, parsed: Fragment, lexicon: Lexicon, ctx: Context) -> None:
    """Only the changed part ("the Beta desk", "two steps", "right", "meal two", "with the wrench"): it goes into
    the slot of the last task's parts (the latest first) that its type fits; with no editing term too, as people
    correct themselves (beyond the paper)."""
    frag = parsed.part
    if not ctx.parts:
        if frag.sem_type == "meal":  # "Meal two." with nothing to correct: deliver it
            _settle(reading, _meal_swapped(frag, (), lexicon, ctx, reading))
            return
        reading.problem = Problem(f"What should I do with {frag.ref.words}?")
        return
    foods = {e.kind for e in lexicon.entities if e.sem_type == "food"}
    if parsed.rejected is not None and frag.ref.head in foods and parsed.rejected.ref.head in foods \
            and any(p.action == "deliver" for p in ctx.parts):  # "the fries instead of the grapes"
        swap = ((frag.ref.head, parsed.rejected.ref.head),)
        _settle(reading, _swap_meal(ctx, None, swap, lexicon, reading))
        return
    if changed_part(reading, parsed, lexicon, ctx, before=True):  # "pliers instead of wrench": a taught task's thing
        return
    rejected = _rejected_symbols(parsed, lexicon, ctx)
    first: Problem | None = None
    same: tuple[int, Instruction] | None = None
    order = ctx.search_order()
    # "No, the farm instead of the city": the part that names what is rejected, wherever it is
    order = sorted(order, key=lambda i: not ({a.symbol for a in ctx.parts[i].args} & set(rejected)))
    for i in order:
        got = substitute(ctx.parts[i], frag, lexicon, ctx, rejected)
        if isinstance(got, Instruction) and str(got) == str(ctx.parts[i]) and len(ctx.parts) > 1:
            same = same or (i, got)
            continue  # "the Beta desk" for a part that goes there already: it is meant for another part
        if isinstance(got, Instruction):
            reading.corrects, reading.part = ctx.parts[i], i
            # the verb was not said again: a tool not for it does what it is for instead
            reading.resolved = switch_to_the_tools_use(got, lexicon, reading)
            return
        first = first or got
    if same is not None:  # no other part it could change: it changes nothing, and is a correction all the same
        reading.corrects, reading.part = ctx.parts[same[0]], same[0]
        reading.resolved = same[1]
        return
    if changed_part(reading, parsed, lexicon, ctx, before=False):  # "use the milk": what no slot of it takes
        return
    reading.problem = first or Problem(f"I don't see how {frag.ref.words} fits what you asked.")


def _meal_swapped(meal: Arg, swaps: tuple[tuple[str, str], ...], lexicon: Lexicon, ctx: Context,
                  reading: Reading) -> Instruction | Problem:
    """A meal named with its swaps ("meal two with fries instead of grapes"): with nothing to correct it is
    delivered; otherwise the last meal asked for changes."""
    if not ctx.parts:
        ins = Instruction("deliver", (meal,), verb="deliver", swaps=swaps)
        return resolve_instruction(ins, lexicon, ctx, {})
    return _swap_meal(ctx, meal, swaps, lexicon, reading)


def _swap_meal(ctx: Context, meal: Arg | None, swaps: tuple[tuple[str, str], ...], lexicon: Lexicon,
               reading: Reading) -> Instruction | Problem:
    """'Chicken instead of peaches' / 'make it with soda instead of milk': the last meal, with these swaps."""
    i = next((k for k in range(len(ctx.parts) - 1, -1, -1) if ctx.parts[k].action == "deliver"), None)
    if i is None and meal is None:
        return Problem("Which meal should I change?")
    old = ctx.parts[i] if i is not None else None
    base = old if old is not None else Instruction("deliver", (meal,) if meal else (), verb="deliver")
    if meal is not None:
        base = base.with_arg(0, Arg("meal", meal.ref))
    kept = tuple((n, o) for n, o in (base.swaps if meal is None else ()) if o not in {x for _, x in swaps})
    # The swaps kept are symbols already; the new ones are kinds of food, checked against the meal.
    ins = replace(base, swaps=swaps, args=tuple(replace(a, symbol=None) for a in base.args))
    got = resolve_instruction(ins, lexicon, ctx, {})
    if isinstance(got, Instruction):
        got = replace(got, swaps=kept + got.swaps)
        if old is not None:
            reading.corrects, reading.part = old, i
    return got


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



__all__ = ["understand", "Context", "Reading", "resolve_instruction", "substitute", "ASK_INSTEAD"]
