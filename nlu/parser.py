"""Parse trees of tagged words into typed semantics: one Utterance per grammar alternative (lark's
create_ast example), or a Problem with a specific reply."""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Any

from lark import Token as LarkToken, Transformer
from lark.exceptions import UnexpectedInput

from nlu import topics as T, words as W
from nlu.arm_words import ARM_MOVES
from nlu.earley import EDIT_KINDS, build_in_background, forget_parses, grammar, hint, parse_tree
from nlu.lexicon import Lexicon, Token
from nlu.taught import built_in_words, with_articles
from nlu.motion_frames import MotionFrames, action_of, as_arg, refs_in, verb_of
from nlu.semantics import (
    Arg, AskLessons, Cancel, Cannot, DefineMeal, EditScript, Forget, Fragment, Halt, Instruct, Instruction, Negate,
    Problem, Question, Ref, Resume, Sequence, Social, Stop, SwapFoods, Teach, TeachEnd, Utterance,
)
from sim2d.catalog import GRID_WORDS, small_number

__all__ = ["EDIT_KINDS", "build_in_background", "forget_parses", "grammar", "parse"]


# What a frame in an instruction's place makes: an action, a placeholder ("use the Beta desk"), or a frame that
# is no action ("stop", "wait for me").
Frame = Instruction | Arg | Stop | Social


@dataclass(frozen=True)
class _Rejected:
    """"not the Beta desk" said after the body of an utterance."""

    part: Arg


class _ToSemantics(MotionFrames, Transformer):  # type: ignore[type-arg]
    """Tree -> typed semantics: each frame gives its slots their semantic types; the whole is an Utterance."""

    def __init__(self, taught_actions: dict[str, str] | None = None) -> None:
        super().__init__()
        self.taught_actions = taught_actions or {}  # a taught verb's words -> the action it names

    # -- noun phrases ------------------------------------------------------------------------------
    def mod(self, c: list[LarkToken]) -> LarkToken:
        return c[0]

    def _ref(self, c: list[Any], head: str | None, pronoun: str | None = None) -> Ref:
        # A food before the head names what the place holds ("the cereal bin"): a word of its name.
        mods = tuple(str(t) for t in c if isinstance(t, LarkToken) and t.type in ("NAME", "ADJ")
                     or isinstance(t, LarkToken) and t.type == "FOOD" and head is not None and t is not c[-1])
        det = next((str(t) for t in c if isinstance(t, LarkToken) and t.type == "DET"), None)
        other = [str(t) for t in c if isinstance(t, LarkToken) and t.type == "OTHER"]
        # "a box", "another box" and a bare "one" ("pick one up") are indefinite: any that fits will do.
        definite = det not in ("a", "an") and "another" not in other and not (det is None and pronoun == "one")
        return Ref(" ".join(map(str, c)), head, mods, pronoun, definite=definite, other=bool(other))

    def described(self, c: list[Any]) -> Ref:
        return self._ref(c, head=str(c[-1]))

    def described_of(self, c: list[Any]) -> Ref:
        # "the end of the hallway": the end the hallway has
        head = next(str(t) for t in c if isinstance(t, LarkToken) and t.type == "NOUN")
        return self._ref(c, head=head)

    def one(self, c: list[Any]) -> Ref:
        return self._ref(c, head=None, pronoun="one")

    def named(self, c: list[Any]) -> Ref:
        return self._ref(c, head=None)

    def something(self, c: list[LarkToken]) -> Ref:
        return Ref("something", pronoun="something")

    def pronoun(self, c: list[LarkToken]) -> Ref:
        return Ref(str(c[0]), pronoun=str(c[0]))

    # Prepositional phrases carry their role; the frame that takes them decides the type.
    def from_pp(self, c: list[Any]) -> Arg:
        return Arg("location", c[1], role="from")

    def with_pp(self, c: list[Any]) -> Arg:
        return Arg("tool", c[1], role="with")

    def to_pp(self, c: list[Any]) -> Arg:
        return Arg("location", c[1], role="to")

    def on_pp(self, c: list[Any]) -> Arg:
        return Arg("location", c[1], role="on")

    def joined(self, c: list[Any]) -> Arg:
        return Arg("any", c[1], role=str(c[0]).lower())  # a taught verb's other thing: "and the green box"

    def dir(self, c: list[LarkToken]) -> Arg:
        word = next(str(t) for t in c if t.type in ("DIRECTION", "UP", "DOWN"))
        return Arg("direction", Ref(word), symbol=GRID_WORDS.get(word, word))  # "north" is a step up

    # -- frames ------------------------------------------------------------------------------------
    def go(self, c: list[Any]) -> Instruction:
        (np,) = refs_in(c)
        return Instruction("goTo", (Arg("location", np, role="to"),), verb=verb_of(c))

    def move(self, c: list[Any]) -> Instruction:
        direction = next(x for x in c if isinstance(x, Arg))
        steps = next((x for x in c if isinstance(x, int)), 1)
        return Instruction("move", (direction, Arg("distance", Ref(str(steps)), symbol=str(steps))), verb=verb_of(c))

    def move_said_without_verb(self, c: list[Any]) -> Instruction:
        # "One step up instead": a whole move without its verb, a correction of a move (verb "").
        direction = next(x for x in c if isinstance(x, Arg))
        steps = next(x for x in c if isinstance(x, int))
        return Instruction("move", (direction, Arg("distance", Ref(str(steps)), symbol=str(steps))), verb="")

    def stop(self, c: list[Any]) -> Stop:
        return Stop()

    def approach(self, c: list[Any]) -> Instruction:
        (np,) = refs_in(c)
        return Instruction("approach", (as_arg(np, "location"),), verb=verb_of(c))

    def retrieve(self, c: list[Any]) -> Instruction:
        # "Retrieve the block." alone leaves the place to ask for; "forget how to retrieve something" needs none.
        obj, *place = refs_in(c)
        return Instruction("retrieveFrom", (as_arg(obj, "object"), *place), verb=verb_of(c))

    def _take(self, c: list[Any]) -> Instruction:
        refs = refs_in(c)
        obj = as_arg(refs[0], "object")
        if len(refs) > 1:  # "pick up a box from the white table": retrieving from a place
            return Instruction("retrieveFrom", (obj, refs[1]), verb=verb_of(c))
        return Instruction(action_of(c), (obj,), verb=verb_of(c))

    pick = grasp = give = _take

    def put(self, c: list[Any]) -> Instruction:
        """'Put the block on the Beta desk'; 'put it down' leaves the place to where the robot is."""
        obj, *place = refs_in(c)
        return Instruction("placeObject", (as_arg(obj, "object"), *place), verb=verb_of(c))

    def tool(self, c: list[Any]) -> Instruction:
        # "Hit it." without its tool leaves the tool to ask for (or to a negation: "don't hit it").
        obj, *tool = refs_in(c)
        return Instruction(action_of(c), (as_arg(obj, "workpiece"), *tool), verb=verb_of(c))

    def tool_used_to(self, c: list[Any]) -> Instruction:
        tool, obj = refs_in(c)  # "use the socket to turn it"
        verb = next(str(t) for t in c if isinstance(t, LarkToken) and t.type == "V_TOOL")
        return Instruction(W.VERBS[verb][1], (as_arg(obj, "workpiece"), Arg("tool", tool, role="with")), verb=verb)

    def tool_given(self, c: list[Any]) -> Instruction:
        # "give it a whack with the hammer", "give the bolt a turn with the wrench"
        obj, *tool = refs_in(c)
        verb = next(str(t) for t in c if isinstance(t, LarkToken) and t.type == "V_TOOL")
        return Instruction(W.VERBS[verb][1], (as_arg(obj, "workpiece"), *tool), verb=verb)

    def taught(self, c: list[Any]) -> Instruction:
        """A taught verb: its things are typed when they are grounded, by what each one is (or by its
        preposition: "from", "to" and "on" name places)."""
        verb = str(c[0])
        # "on" names a thing as often as a place ("double up on milk", "stack it on the blue block")
        args = tuple(Arg("any", x) if isinstance(x, Ref) else replace(x, sem_type="any") if x.role in ("with", "on")
                     else x for x in refs_in(c))
        return Instruction(self.taught_actions.get(verb, verb), args, verb=verb)

    def arm(self, c: list[Any]) -> Instruction:
        return Instruction(ARM_MOVES[str(c[0])], (), verb=str(c[0]))  # "raise arm": nlu/arm_words.py

    def use(self, c: list[Any]) -> Arg:
        (np,) = refs_in(c)
        return Arg("any", np)  # a placeholder verb: the type comes from what the phrase denotes

    def deliver(self, c: list[Any]) -> Instruction:
        meal = next(x for x in c if isinstance(x, Ref))
        swaps = next((x for x in c if isinstance(x, tuple)), ())
        return Instruction("deliver", (Arg("meal", meal),), verb=verb_of(c), swaps=swaps)

    def _meal_arg(self, x: Any) -> Any:
        return Arg("meal", x) if isinstance(x, Ref) and x.head == "meal" else x

    def meal(self, c: list[LarkToken]) -> Ref:
        number = str(c[-1])
        return Ref(" ".join(map(str, c)), head="meal", mods=(small_number(number),))

    def swap(self, c: list[Any]) -> tuple[tuple[str, str], ...]:
        new, old = [x for x in c if isinstance(x, list)]
        return tuple(zip(new, old))

    def swap_old_first(self, c: list[Any]) -> tuple[tuple[str, str], ...]:
        old, new = [x for x in c if isinstance(x, list)]  # "swap the grapes for fries"
        return tuple(zip(new, old))

    def swaps(self, c: list[Any]) -> tuple[tuple[str, str], ...]:
        return tuple(pair for x in c if isinstance(x, tuple) for pair in x)

    def foods(self, c: list[LarkToken]) -> list[str]:
        return [str(t) for t in c if t.type == "FOOD"]

    def define_meal(self, c: list[Any]) -> DefineMeal:
        meal, foods = c[0], c[-1]
        return DefineMeal(meal.mods[0], tuple(foods))

    # Teaching: the instructions inside stay unresolved here; the session decides what they mean. Only an
    # action on things can be taught, forgotten or edited: "stop", "wait for me" and the placeholder verbs
    # ("use the Beta desk", which takes its verb from what it corrects) get a reply saying so.
    def teach(self, c: list[Any]) -> Teach | Cannot:
        x = c[1]
        return Teach(x) if isinstance(x, Instruction) else Cannot(
            f"I can't be taught how to {_what(x)}; teach me an action on things, "
            "like \"I will teach you how to retrieve the block.\"")

    def teach_while_doing(self, c: list[Any]) -> Teach | Cannot:
        x = c[1]
        return Teach(x, while_doing=True) if isinstance(x, Instruction) else Cannot(
            f"I can't be shown how to {_what(x)}; show me an action on things, "
            "like \"I will show you how to retrieve the block.\"")

    def teach_end(self, c: list[Any]) -> TeachEnd | Cannot:
        x = c[1]
        return TeachEnd(x) if isinstance(x, Instruction) else Cannot(f"I can't learn how to {_what(x)}.")

    def forget(self, c: list[Any]) -> Forget | Cannot:
        x = c[1]
        return Forget(x) if isinstance(x, Instruction) else Cannot(
            f"I have no steps for how to {_what(x)}, so there is nothing to forget.")

    def lessons(self, c: list[Any]) -> AskLessons:
        return AskLessons()

    def edit_script(self, c: list[Any]) -> EditScript | Cannot:
        parts = [x for x in c if not isinstance(x, LarkToken)]
        odd = next((x for x in parts if not isinstance(x, Instruction)), None)
        if odd is not None or len(parts) != 3:
            return Cannot(f"Each part of \"when you …, replace … with …\" must be an action on things, and "
                              f"\"{_what(odd)}\" is not one; say, for instance, \"When you retrieve the block, "
                              "replace approach the Alpha desk with approach the Beta desk.\"")
        script, old, new = parts
        return EditScript(script, old, new)

    def wait(self, c: list[Any]) -> Social:
        return Social("OK, I'll wait.")

    def fragment(self, c: list[Any]) -> Fragment | SwapFoods:
        swaps = next((x for x in c if isinstance(x, tuple)), None)
        if swaps is not None:  # "chicken instead of peaches", "make it with soda instead of milk"
            return SwapFoods(None, swaps)
        return Fragment(_as_part(self._meal_arg(c[0])))

    def meal_swaps(self, c: list[Any]) -> SwapFoods:
        swaps = next(x for x in c if isinstance(x, tuple))
        return SwapFoods(Arg("meal", c[0]), swaps)

    def ack(self, c: list[Any]) -> None:
        return None  # "Great, now ...": nothing of the instruction

    def sequence(self, c: list[Any]) -> Utterance:
        steps = [x for x in c if not isinstance(x, LarkToken)]
        while len(steps) > 1 and isinstance(steps[-1], Stop):
            steps.pop()  # "go to the door and stop": the stop is part of going there, not a cancel
        # "go to the lake and then the city": a part without its verb takes the verb of the part before
        steps = [_as_part(x) if isinstance(x, Ref) else x for x in steps]
        if len(steps) == 1:  # "... and stop" left one part: it is that part
            only = steps[0]
            if isinstance(only, Instruction):
                return Instruct(only)
            if isinstance(only, (Stop, Social)):
                return only  # "stop", or a frame that is not an action ("wait for me ... and then freeze")
            return Cannot(f"What should I do with {_what(only).removeprefix('use ')}?")
        odd = next((x for x in steps if not isinstance(x, (Instruction, Arg))), None)
        if odd is not None:
            return Cannot(f"I can do actions on things one after another, but not \"{_what(odd)}\" among them.")
        return Sequence(tuple(steps))

    def negation(self, c: list[Any]) -> Negate:
        ins = c[-1]
        return Negate(ins if isinstance(ins, Instruction) else None)

    def contrast(self, c: list[Any]) -> Fragment:
        rejected, new = [self._meal_arg(x) for x in c if not isinstance(x, LarkToken)]
        return Fragment(_as_part(new), rejected=_as_part(rejected))

    def rejected(self, c: list[Any]) -> _Rejected:
        return _Rejected(_as_part(self._meal_arg(c[-1])))

    def resume(self, c: list[Any]) -> Resume:
        edits = next((x for x in c if isinstance(x, list)), [])
        return Resume(edit_terms=tuple(map(str, edits)))

    def praise(self, c: list[Any]) -> Social:
        return Social("Thank you.")

    def thanks(self, c: list[Any]) -> Social:
        return Social("You're welcome.")

    def where(self, c: list[Any]) -> Question:
        return Question(T.WhereAmI())

    def what(self, c: list[Any]) -> Question:
        return Question(T.Doing())

    # -- the whole utterance -----------------------------------------------------------------------
    def edits(self, c: list[LarkToken]) -> list[Any]:
        return list(c)

    def start(self, c: list[Any]) -> Utterance:
        edits = tuple(str(t) for x in c if isinstance(x, list) for t in x)
        rejected = next((x.part for x in c if isinstance(x, _Rejected)), None)
        body = next(x for x in c if x is not None and not isinstance(x, (list, _Rejected)))
        said: Utterance = Instruct(body) if isinstance(body, Instruction) else \
            Fragment(body) if isinstance(body, Arg) else body
        if rejected is not None and isinstance(said, (Instruct, Sequence, Fragment)):
            said = replace(said, rejected=rejected)
        return replace(said, edit_terms=edits)

    def only_edits(self, c: list[Any]) -> Cancel | Halt:
        # "Never mind." / "Scratch that." alone drop the goal; "No!" / "Wait." alone halt and ask.
        edits = tuple(str(t) for t in c[0])
        cancels = any(t.type == "CANCEL" for t in c[0] if isinstance(t, LarkToken))
        return Cancel(edit_terms=edits) if cancels else Halt(edit_terms=edits)




def _as_part(x: Arg | Ref) -> Arg:
    return x if isinstance(x, Arg) else Arg("any", x)


def _what(x: Frame | None) -> str:
    """What a phrase that is not an action on things asks for, in a few words."""
    if isinstance(x, Stop):
        return "stop"
    if isinstance(x, Arg):
        return f"use {x.ref.words}"  # the placeholder verbs "use" and "try"
    if isinstance(x, Social):
        return "wait for me"  # the only other frame that can follow "how to"
    return "do that"


def parse(text: str, tokens: list[Token], lexicon: Lexicon, repaired: str = "", meal: bool = False
          ) -> Utterance | Problem:
    """Parse already-repaired tokens; a failure becomes a Problem with a specific reply. A verb taught under a
    built-in's word ("swap the soda for the milk") is read as taught first, unless a meal is said or served."""
    tokens = with_articles(tokens, Token)  # "pair the chicken with soda": a bare food after a taught verb
    alone = built_in_words(tokens, lexicon.tag)
    if alone is not None:  # "tighten the bolt with the socket" when "tighten the bolt" was taught: the built-in
        said = _parse(text, alone, lexicon, repaired)
        if isinstance(said, Instruct) and said.instruction.action not in {v.action for v in lexicon.taught.values()}:
            return said
    taught = _as_taught(tokens, lexicon) if not meal and not any(t.kind == "MEAL" for t in tokens) else None
    if taught is not None:
        said = _parse(text, with_articles(taught, Token), lexicon, repaired)
        if isinstance(said, Instruct) and said.instruction.action in {v.action for v in lexicon.shadowed.values()}:
            return said
    return _parse(text, tokens, lexicon, repaired)


# What follows a noun said as a taught verb ("plate the milk", "bin up the fries"), and what cannot come before
# it (a noun after these is a thing's: "the plate").
_AFTER_NOUN_VERB = ("DET", "UP", "DOWN", "FROM", "FOOD", "ADJ", "PRONOUN")
_BEFORE_NOUN = ("DET", "ADJ", "NOUN", "OTHER", "ON", "TO", "AT", "FROM", "WITH", "NUM", "ONE")


def _as_taught(tokens: list[Token], lexicon: Lexicon) -> list[Token] | None:
    """`tokens` with a built-in verb that is also a taught one's word as the taught verb; None: none is."""
    k = next((i for i, t in enumerate(tokens) if t.kind.startswith("V_")), None)
    if k is None:  # a noun taught as a verb ("plate the soda"), said before the thing it is done to
        k = next((i for i, t in enumerate(tokens[:-1]) if t.kind == "NOUN" and t.text in lexicon.shadowed
                  and tokens[i + 1].kind in _AFTER_NOUN_VERB and (i == 0 or tokens[i - 1].kind not in _BEFORE_NOUN)), None)
    if k is None or tokens[k].text not in lexicon.shadowed:
        return None
    return [*tokens[:k], Token(W.TAUGHT_KIND, tokens[k].text, tokens[k].said), *tokens[k + 1:]]


def _parse(text: str, tokens: list[Token], lexicon: Lexicon, repaired: str = "") -> Utterance | Problem:
    try:
        taught = {phrase: v.action for phrase, v in (*lexicon.taught.items(), *lexicon.shadowed.items())}
        result = _ToSemantics(taught).transform(parse_tree(tokens))
    except UnexpectedInput as err:
        return Problem(hint(tokens), detail=str(err).strip().splitlines()[0])
    return replace(result, text=text, words=tuple(t.text for t in tokens), repaired=repaired)
