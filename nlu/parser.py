"""Parsing tagged words with lark into typed semantics, and turning failed parses into specific replies."""
from __future__ import annotations

from importlib import resources
from typing import Any, Iterator

from lark import Lark, Token as LarkToken, Transformer
from lark.exceptions import UnexpectedInput
from lark.lexer import Lexer

from nlu import words as W
from nlu.lexicon import Lexicon, Token
from nlu.semantics import Arg, Instruction, Problem, Ref, Utterance

EDIT_KINDS = ("EDIT", "WAIT", "WELL", "NO", "INSTEAD")


class _TaggedLexer(Lexer):
    """Feeds lark the tokens the lexicon already tagged (lark's custom-lexer hook)."""

    def __init__(self, lexer_conf: Any) -> None:
        pass

    def lex(self, data: Any, *_: Any) -> Iterator[LarkToken]:  # type: ignore[override]
        for tok in data:
            yield LarkToken(tok.kind, tok.text)


_GRAMMAR = resources.files("nlu").joinpath("grammar.lark").read_text()
_LARK = Lark(_GRAMMAR, parser="lalr", lexer=_TaggedLexer)


def _verb(c: list[Any]) -> str:
    return next(str(t) for t in c if isinstance(t, LarkToken) and t.type.startswith("V_"))


def _action(c: list[Any]) -> str:
    return W.VERBS[_verb(c)][1]


def _refs(c: list[Any]) -> list[Any]:
    return [x for x in c if isinstance(x, (Ref, Arg))]


def _as_arg(x: Ref | Arg, sem_type: str) -> Arg:
    """A bare noun phrase becomes a direct-object slot; a prepositional phrase keeps its role and gets a type."""
    if isinstance(x, Arg):
        return Arg(sem_type, x.ref, x.role)
    return Arg(sem_type, x)


class _ToSemantics(Transformer):  # type: ignore[type-arg]
    """Tree -> Utterance pieces: each frame gives its slots their semantic types."""

    # -- noun phrases ------------------------------------------------------------------------------
    def mod(self, c: list[LarkToken]) -> LarkToken:
        return c[0]

    def _ref(self, c: list[Any], head: str | None, pronoun: str | None = None) -> Ref:
        mods = tuple(str(t) for t in c if isinstance(t, LarkToken) and t.type in ("NAME", "ADJ"))
        det = next((str(t) for t in c if isinstance(t, LarkToken) and t.type == "DET"), None)
        other = [str(t) for t in c if isinstance(t, LarkToken) and t.type == "OTHER"]
        # "a box", "another box" and a bare "one" ("pick one up") are indefinite: any that fits will do.
        definite = det not in ("a", "an") and "another" not in other and not (det is None and pronoun == "one")
        return Ref(" ".join(map(str, c)), head, mods, pronoun, definite=definite, other=bool(other))

    def described(self, c: list[Any]) -> Ref:
        return self._ref(c, head=str(c[-1]))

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

    # -- frames ------------------------------------------------------------------------------------
    def go(self, c: list[Any]) -> Instruction:
        (np,) = _refs(c)
        return Instruction("goTo", (Arg("location", np, role="to"),), verb=_verb(c))

    def move(self, c: list[Any]) -> Instruction:
        direction = next(str(t) for t in c if isinstance(t, LarkToken) and t.type in ("DIRECTION", "UP"))
        steps = next((x for x in c if isinstance(x, int)), 1)
        args = (
            Arg("direction", Ref(direction), symbol=direction),
            Arg("distance", Ref(str(steps)), symbol=str(steps)),
        )
        return Instruction("move", args, verb=_verb(c))

    def amount(self, c: list[LarkToken]) -> int:
        word = str(c[0])
        return int(word) if word.isdigit() else W.NUMBERS[word]

    def stop(self, c: list[Any]) -> str:
        return "stop"

    def approach(self, c: list[Any]) -> Instruction:
        (np,) = _refs(c)
        return Instruction("approach", (_as_arg(np, "location"),), verb=_verb(c))

    def retrieve(self, c: list[Any]) -> Instruction:
        # "Retrieve the block." alone leaves the place to ask for; "forget how to retrieve something" needs none.
        obj, *place = _refs(c)
        return Instruction("retrieveFrom", (_as_arg(obj, "object"), *place), verb=_verb(c))

    def _take(self, c: list[Any]) -> Instruction:
        refs = _refs(c)
        obj = _as_arg(refs[0], "object")
        if len(refs) > 1:  # "pick up a box from the white table": retrieving from a place
            return Instruction("retrieveFrom", (obj, refs[1]), verb=_verb(c))
        return Instruction(_action(c), (obj,), verb=_verb(c))

    pick = grasp = give = _take

    def tool(self, c: list[Any]) -> Instruction:
        obj, tool = _refs(c)
        return Instruction(_action(c), (_as_arg(obj, "workpiece"), tool), verb=_verb(c))

    def use(self, c: list[Any]) -> Arg:
        (np,) = _refs(c)
        return Arg("any", np)  # a placeholder verb: the type comes from what the phrase denotes

    def deliver(self, c: list[Any]) -> Instruction:
        meal = next(x for x in c if isinstance(x, Ref))
        swaps = next((x for x in c if isinstance(x, tuple)), ())
        return Instruction("deliver", (Arg("meal", meal),), verb=_verb(c), swaps=swaps)

    def meal(self, c: list[LarkToken]) -> Ref:
        number = str(c[-1])
        word = number if not number.isdigit() else next((w for w, n in W.NUMBERS.items() if n == int(number)), number)
        return Ref(" ".join(map(str, c)), head="meal", mods=(word,))

    def swap(self, c: list[Any]) -> tuple[tuple[str, str], ...]:
        new, old = [x for x in c if isinstance(x, list)]
        return tuple(zip(new, old))

    def foods(self, c: list[LarkToken]) -> list[str]:
        return [str(t) for t in c if t.type == "FOOD"]

    def define_meal(self, c: list[Any]) -> tuple[str, Any]:
        meal, foods = c[0], c[-1]
        return ("define_meal", (meal.mods[0], tuple(foods)))

    # Teaching: the instructions inside stay unresolved here; the session decides what they mean. Only an
    # action on things can be taught, forgotten or edited: "stop", "wait for me" and the placeholder verbs
    # ("use the Beta desk", which takes its verb from what it corrects) get a reply saying so.
    def teach(self, c: list[Any]) -> tuple[str, Any]:
        return _teachable("teach", c[1], "I can't be taught how to {}; teach me an action on things, "
                                         "like \"I will teach you how to retrieve the block.\"")

    def teach_while_doing(self, c: list[Any]) -> tuple[str, Any]:
        return _teachable("teach_while_doing", c[1], "I can't be shown how to {}; show me an action on things, "
                                                     "like \"I will show you how to retrieve the block.\"")

    def teach_end(self, c: list[Any]) -> tuple[str, Any]:
        return _teachable("teach_end", c[1], "I can't learn how to {}.")

    def forget(self, c: list[Any]) -> tuple[str, Any]:
        return _teachable("forget", c[1], "I have no steps for how to {}, so there is nothing to forget.")

    def edit_script(self, c: list[Any]) -> tuple[str, Any]:
        parts = [x for x in c if not isinstance(x, LarkToken)]
        odd = next((x for x in parts if not isinstance(x, Instruction)), None)
        if odd is not None or len(parts) != 3:
            return ("cannot", f"Each part of \"when you …, replace … with …\" must be an action on things, and "
                              f"\"{_what(odd)}\" is not one; say, for instance, \"When you retrieve the block, "
                              "replace approach the Alpha desk with approach the Beta desk.\"")
        return ("edit_script", tuple(parts))

    def wait(self, c: list[Any]) -> tuple[str, str]:
        return ("social", "OK, I'll wait.")

    def fragment(self, c: list[Any]) -> Arg:
        x = c[0]
        return x if isinstance(x, Arg) else Arg("any", x)

    def praise(self, c: list[Any]) -> tuple[str, str]:
        return ("social", "Thank you.")

    def thanks(self, c: list[Any]) -> tuple[str, str]:
        return ("social", "You're welcome.")

    def where(self, c: list[Any]) -> tuple[str, str]:
        return ("question", "where")

    def what(self, c: list[Any]) -> tuple[str, str]:
        return ("question", "what")

    # -- the whole utterance -----------------------------------------------------------------------
    def edits(self, c: list[LarkToken]) -> list[str]:
        return [str(t) for t in c]

    def start(self, c: list[Any]) -> dict[str, Any]:
        out: dict[str, Any] = {"edits": [], "kind": "edits"}
        for x in c:
            if isinstance(x, list):
                out["edits"] += x
            elif isinstance(x, Instruction):
                out.update(kind="instruction", instruction=x)
            elif isinstance(x, Arg):
                out.update(kind="fragment", fragment=x)
            elif x == "stop":
                out["kind"] = "stop"
            elif isinstance(x, tuple):
                out.update(kind=x[0], reply=x[1])
        return out

    def only_edits(self, c: list[Any]) -> dict[str, Any]:
        return {"edits": c[0], "kind": "edits"}


def _what(x: Any) -> str:
    """What a phrase that is not an action on things asks for, in a few words."""
    if x == "stop":
        return "stop"
    if isinstance(x, Arg):
        return f"use {x.ref.words}"  # the placeholder verbs "use" and "try"
    if isinstance(x, tuple) and x and x[0] == "social":
        return "wait for me"  # the only other frame that can follow "how to"
    return "do that"


def _teachable(kind: str, x: Any, refusal: str) -> tuple[str, Any]:
    return (kind, x) if isinstance(x, Instruction) else ("cannot", refusal.format(_what(x)))


# Failed parses matched to the nearest example give a reply that says what was missing.
_HINTS = {
    "Where should I go?": ["go", "go to", "go to the", "drive to"],
    "Which one do you mean?": ["go to the red", "go to the beta desk desk"],
    "What should I pick up?": ["grab", "pick up", "grab the", "retrieve"],
    "Where should I take it from?": ["retrieve the block", "retrieve the block from", "retrieve the block from the"],
    "What should I use?": ["turn it", "turn it with", "turn it with the"],
    "Which meal?": ["deliver", "deliver meal", "deliver meal number"],
}


def _hint(tokens: list[Token], lexicon: Lexicon, err: UnexpectedInput) -> str:
    def parse_text(text: str) -> Any:
        return _LARK.parse(lexicon.tag(text))

    try:
        found = err.match_examples(parse_text, _HINTS, use_accepts=True)
    except UnexpectedInput:
        found = None
    if found:
        return str(found)
    said = " ".join(t.text for t in tokens)
    return f"I don't understand \"{said}\"."


def parse(text: str, tokens: list[Token], lexicon: Lexicon, repaired: str = "") -> Utterance | Problem:
    """Parse already-repaired tokens; a failure becomes a Problem with a specific reply."""
    try:
        result = _ToSemantics().transform(_LARK.parse(tokens))
    except UnexpectedInput as err:
        return Problem(_hint(tokens, lexicon, err), detail=str(err).strip().splitlines()[0])
    return Utterance(
        text=text,
        words=tuple(t.text for t in tokens),
        kind=result["kind"],
        edit_terms=tuple(result["edits"]),
        instruction=result.get("instruction"),
        fragment=result.get("fragment"),
        reply=result.get("reply", ""),
        repaired=repaired,
    )
