"""Clearing and re-plating, in a world with a plate the belt brings (issue 26): each read whole, as people say it.

- "clear the plate", "take everything off the plate": every food on the plate at the arm goes back to its bin
  (`clearPlate`); said while a meal is under way it replaces that meal, whose undo puts back what it put on.
- "start over", "let's begin again": the same, and always in place of what is under way.
- "take the soda off the plate", "put the grapes back", "return the fries to their bin": those foods back in their
  bins (`putBack`), after what is under way.
- "make room for meal three", "serve meal three, clear the plate first", "clear the plate and then make meal
  three": the meal on the plate at the arm, what else is on it put back first (a `deliver` with the plate said).
- "send the plate on", "next plate please": the belt carries the plate at the arm on and brings an empty one.
("undo that", in every world: nlu/undo_reading.py.)
Each is a goal the planner plans like any other, and a correction undoes it like any other."""
from __future__ import annotations

import re
from typing import Callable

from nlu.context import Context
from nlu.lexicon import Entity, Lexicon
from nlu.semantics import Arg, Instruct, Instruction, Problem, Reading, Ref

Read = Callable[[str], Reading]

_LEAD = (r"(?:(?:please|pls|plz|could you|can you|would you|will you|could u|can u|kindly|now|ok|okay|so|and|then|robot"
         r"|hey|yo|um|uh|oh|dear|just|go ahead and|i need you to|i want you to|i'd like you to|id like you to|you should"
         r"|you need to|let's|lets|let us|we'll|we will|we should|time to|alright|right|actually|no|wait|sorry|hmm|well"
         r"|first|first of all|can we|could we|shall we|gotta|you gotta|you|bruh|bro|nah|nope|dude|mate|lol|ugh|oops"
         r"|i(?:'ve| have)? changed my mind|i changed my mind|on second thought|you know what|would you be so kind as to"
         r"|would you mind|be a dear and|do me a favour and|do me a favor and|if you could|if you would|kindly|gently"
         r"|could you please|can you please|would you please|i'd like to|id like to|i want to|we need to|i think) )*")
_TAIL = r"(?: (?:please|pls|plz|now|for me|dear|thanks|thank you|thx|ta|cheers|right now|first|then|quickly|ok|okay" \
        r"|if you can|if you could|for now|lol|love|hun|mate|buddy|sweetie|sir|robot|again|already|real quick|asap))*"
_THE = r"(?:the |that |this |your |my |our )?"
_PLATE = rf"{_THE}(?:plate|dish)"
_ALL = r"(?:everything|it all|all of it|all|all the food|all food|all the stuff|the food|the lot|the whole lot|all the things" \
       r"|all of the food|everything on it|all that|all of that|all items|all the items|the stuff|stuff)"
_CLEAR = (rf"(?:clear|empty|wipe|clean|tidy|unload|strip|clear off|clear up|clean off|clean up|empty out|wipe off) "
          rf"(?:off |out |up )?{_PLATE}(?: off| out| clean| up| again| back)?",
          rf"(?:take|get|remove|put|move|clear|lift|pull) {_ALL} (?:off|from|off of|away from|back|away)(?: of)?"
          rf"(?: {_PLATE})?(?: back| away)?",
          rf"(?:take|get|remove|clear|lift|pull) {_PLATE} (?:off|clear|empty)",
          rf"(?:put|send|take|bring) {_ALL} back(?: (?:in|into|to) (?:the |their |its )?(?:bins?|places?))?",
          rf"(?:empty|clear) it(?: off| out)?", rf"(?:make|leave) {_PLATE} (?:empty|clear|bare)",
          r"make room(?: on the plate)?")
_FROM_SCRATCH = r"(?:over|again|afresh|anew|from scratch|from the (?:beginning|top|start)|all over again)"
_START_OVER = (rf"(?:start|begin|do it|do this|do that|try|let's go|go|do the plate) {_FROM_SCRATCH}(?: {_FROM_SCRATCH})?", r"(?:redo|restart|reset)(?: it| everything| the plate| the dish| all)?(?: from scratch)?",
               r"scratch everything", r"back to square one", r"from the top", r"start from scratch")
_SEND_ON = (rf"(?:send|move|pass|carry|push|roll) {_PLATE} (?:on|along|down|away|off|out|through)(?: the belt)?"
            rf"|(?:bring |give |get )?(?:me |us )?(?:a |the )?(?:next|new|fresh|clean|empty|another) (?:plate|dish)"
            rf"|(?:run|move|start) the (?:belt|conveyor)(?: belt)?|(?:this|the) (?:plate|dish) is (?:done|finished|ready)")
_BACK = r"(?: (?:in|into|to|on) (?:the |its |their |it's |his |her )?(?:own )?(?:bins?|places?|boxes|box|containers?)" \
        r"| where (?:it|they) (?:came|come|was|were|belongs?|goes|go|lives?)(?: from)?)?"


def _foods(lexicon: Lexicon) -> list[Entity]:
    return [e for e in lexicon.entities if e.sem_type == "food"]


def _plate(lexicon: Lexicon) -> Entity | None:
    return next((e for e in lexicon.entities if e.kind == "plate"), None)


def _whole(pattern: str, said: str) -> bool:
    return re.fullmatch(rf"{_LEAD}(?:{pattern}){_TAIL}", said) is not None


def _words(text: str) -> str:
    return " ".join(re.findall(r"[a-z0-9']+", text.lower().replace("’", "'")))


def read_clearing(text: str, lexicon: Lexicon, ctx: Context, read: Read) -> Reading | None:
    """The clearing, putting back or undoing `text` asks for, or None when it asks none (or there is no plate
    with meals here, or a lesson is being taught: its steps are the robot's own verbs)."""
    plate = _plate(lexicon)
    if plate is None or ctx.teaching or not any(e.sem_type == "meal" for e in lexicon.entities):
        return None
    said = _words(text)
    if _whole(_SEND_ON, said):  # "send the plate on", "next plate please": the belt brings the next one
        if not _on_plate(lexicon, ctx, plate):
            return Reading(said=text, problem=Problem(f"Nothing is on {plate.label} yet: it stays at the arm."))
        return _reading(text, Instruction("sendPlate", (_plate_arg(plate),), verb="send"), ctx, None)
    if any(_whole(p, said) for p in _START_OVER):
        return _clear(text, lexicon, ctx, plate, replace_current=True)
    if any(_whole(p, said) for p in _CLEAR):
        return _clear(text, lexicon, ctx, plate, replace_current=ctx.under_way is not None)
    back = _put_back(said, lexicon)
    if back is not None:
        return _back(text, back, lexicon, ctx, plate)
    only = _only(said, lexicon, ctx)
    if only is not None:  # "clear the plate." ... "No, just the grapes.": those back, the rest left (or put back) on it
        found = _back(text, only, lexicon, ctx, plate, also_undone=True)
        if found.resolved is not None and ctx.parts:
            found.corrects, found.part = ctx.parts[-1], len(ctx.parts) - 1
        return found
    return _with_a_meal(text, said, lexicon, ctx, plate, read)


def _food_list(lexicon: Lexicon) -> str:
    kinds = "|".join(sorted((re.escape(e.kind) for e in _foods(lexicon)), key=len, reverse=True))
    one = rf"(?:the |that |those |these |this |some )?(?:{kinds})"
    return rf"(?P<foods>{one}(?:(?:,| and|, and|,and) {one})*)"


def _put_back(said: str, lexicon: Lexicon) -> list[str] | None:
    """The foods "take the soda off the plate", "put the grapes back", "return the fries" name, or None."""
    foods = _food_list(lexicon)
    forms = (rf"(?:put|take|bring|move|return|send|set|place) {foods} back{_BACK}",
             rf"(?:take|get|remove|lift|pull|grab) {foods} (?:off|from|away from|off of)(?: of)? {_PLATE}{_BACK}",
             rf"(?:take|get|remove) {foods} (?:off|away|out)(?: again)?",
             rf"(?:take|get|lift|pull) off {foods}(?: from {_PLATE})?", rf"(?:put|bring|send|take) back {foods}{_BACK}",
             rf"(?:return|remove) {foods}(?: (?:from|off) {_PLATE})?{_BACK}",
             rf"{foods} (?:off|back)(?: {_PLATE})?{_BACK}")
    for form in forms:
        m = re.fullmatch(rf"{_LEAD}(?:{form}){_TAIL}", said)
        if m is not None:
            named = m["foods"]
            return [e.symbol for e in sorted(_foods(lexicon), key=lambda e: named.find(e.kind))
                    if re.search(rf"\b{re.escape(e.kind)}\b", named)]
    return None


def _only(said: str, lexicon: Lexicon, ctx: Context) -> list[str] | None:
    """The foods a correction of a clearing names ("no, just the grapes", "only the soda", "I meant the fries"),
    or None when the last task was no clearing or the line says more."""
    if ctx.last is None or ctx.last.action not in ("clearPlate", "putBack"):
        return None
    m = re.fullmatch(rf"{_LEAD}(?:(?:i mean|i meant|i said|not all|not everything|just|only|instead) )*{_food_list(lexicon)}"
                     rf"(?: (?:only|back|off|instead|please|then))*", said)
    if m is None:
        return None
    return [e.symbol for e in _foods(lexicon) if re.search(rf"\b{re.escape(e.kind)}\b", m["foods"])]


def _on_plate(lexicon: Lexicon, ctx: Context, plate: Entity) -> list[str]:
    return [e.symbol for e in _foods(lexicon) if ctx.where(e.symbol) == plate.symbol or e.symbol in ctx.held]


def _clear(text: str, lexicon: Lexicon, ctx: Context, plate: Entity, replace_current: bool) -> Reading:
    ins = Instruction("clearPlate", (_plate_arg(plate),), verb="clear")
    at = ctx.under_way if replace_current and ctx.under_way is not None and ctx.under_way < len(ctx.parts) else None
    if at is None and not _on_plate(lexicon, ctx, plate):
        return Reading(said=text, problem=Problem(f"{_cap(plate.label)} is already clear."))
    return _reading(text, ins, ctx, at)


def _back(text: str, foods: list[str], lexicon: Lexicon, ctx: Context, plate: Entity, also_undone: bool = False) -> Reading:
    """`foods` back in their bins; one not on the plate is named (`also_undone`: a correction of a clearing, whose
    undo puts back on the plate what the clearing took off, so a food in its bin is no reason to refuse)."""
    labels = {e.symbol: e.label for e in _foods(lexicon)}
    away = [] if also_undone else [f for f in foods if ctx.where(f) != plate.symbol and f not in ctx.held]
    if away:
        where = ctx.where(away[0])
        home = next((e.label for e in lexicon.entities if e.symbol == where), "its bin")
        verb = "are" if labels[away[0]].endswith("s") else "is"
        return Reading(said=text, problem=Problem(f"{_cap(labels[away[0]])} {verb} not on {plate.label}; "
                                                  f"{'it' if verb == 'is' else 'they'} {verb} on {home}."))
    args = tuple(Arg("object", Ref(labels[f]), symbol=f) for f in foods)
    return _reading(text, Instruction("putBack", args, verb="put back"), ctx, None)


def _with_a_meal(text: str, said: str, lexicon: Lexicon, ctx: Context, plate: Entity, read: Read) -> Reading | None:
    """'make room for meal three', 'serve meal three, clear the plate first', 'clear the plate and make meal
    three': the meal said, on the plate at the arm with what else is on it put back."""
    clear = "|".join(_CLEAR)
    m = re.fullmatch(rf"{_LEAD}make (?:some )?room (?:on {_PLATE} )?for (?P<rest>.+)", said) \
        or re.fullmatch(rf"{_LEAD}(?:{clear})(?: first)?(?:,| and| then|, then| and then|,? after that)+ (?P<rest>.+)", said) \
        or re.fullmatch(rf"(?P<rest>.+?)(?: but| and)? {_LEAD}(?:{clear}) (?:first|before(?: that| you do)?)(?: please)?", said) \
        or re.fullmatch(rf"(?P<rest>.+?),? (?:after|once) (?:you(?:'ve| have)? )?(?:{clear}|clearing {_PLATE})", said)
    if m is None:
        return None
    rest = m["rest"]
    if re.fullmatch(r"(?:the )?meal (?:number )?\w+", rest):
        rest = "serve " + rest
    reading = read(rest)
    ins = reading.resolved
    if reading.problem is not None or ins is None or reading.steps or ins.action != "deliver":
        return None
    meal = Instruction("deliver", (*ins.args[:1], _plate_arg(plate)), verb=ins.verb, swaps=ins.swaps)
    return _reading(text, meal, ctx, None)


def _reading(text: str, ins: Instruction, ctx: Context, at: int | None) -> Reading:
    """A reading of `ins`, in place of the part `at` of the last task when it is given (a correction of it)."""
    reading = Reading(said=text, utterance=Instruct(text=text, instruction=ins, edit_terms=("(replaces)",) if at is not None
                                                    else ()), resolved=ins)
    if at is not None:
        reading.corrects, reading.part = ctx.parts[at], at
    reading.notes.append(f"the plate: {ins}")
    return reading


said_whole = _whole  # the line is one of these forms, with the leads and tails people put around it
reading_of = _reading


def _plate_arg(plate: Entity) -> Arg:
    return Arg("location", Ref(plate.label), role="on", symbol=plate.symbol)


def _cap(text: str) -> str:
    return text[:1].upper() + text[1:]
