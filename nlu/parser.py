"""Parsing tagged words with lark into typed semantics, and turning failed parses into specific replies."""
from __future__ import annotations

import threading
from importlib import resources
from typing import Any, Iterator

from lark import Lark, Token as LarkToken, Transformer, Tree
from lark.exceptions import UnexpectedInput
from lark.lexer import Lexer

from nlu import words as W
from nlu.lexicon import Lexicon, Token
from nlu.semantics import Arg, Instruction, Problem, Ref, Utterance

EDIT_KINDS = W.EDIT_KINDS  # nlu/words.py holds the editing kinds


class _TaggedLexer(Lexer):
    """Feeds lark the tokens the lexicon already tagged (lark's custom-lexer hook)."""

    def __init__(self, lexer_conf: Any) -> None:
        pass

    def lex(self, data: Any, *_: Any) -> Iterator[LarkToken]:  # type: ignore[override]
        for tok in data:
            yield LarkToken(tok.kind, tok.text)


_GRAMMAR = resources.files("nlu").joinpath("grammar.lark").read_text()
_built: list[Lark] = []
_building = threading.Lock()


def grammar() -> Lark:
    """The parser, built on first use. Earley: optional words and slots in either order ("move two steps left",
    "move left two steps") need no lookahead tricks; utterances are a few words, so a parse costs a
    millisecond or two. Building it analyses the grammar (about a tenth of a second), so the REPL has it
    built in the background while the prompt first shows (`build_in_background`)."""
    with _building:
        if not _built:
            _built.append(Lark(_GRAMMAR, parser="earley", lexer=_TaggedLexer, ambiguity="resolve"))
    return _built[0]


def build_in_background() -> None:
    """Build the parser in a thread now, so the first utterance does not wait for it."""
    threading.Thread(target=grammar, name="grammar", daemon=True).start()


def _verb(c: list[Any]) -> str:
    return next(str(t) for t in c if isinstance(t, LarkToken) and t.type.startswith("V_"))


def _action(c: list[Any]) -> str:
    verb = _verb(c)
    if verb in W.VERBS:
        return W.VERBS[verb][1]
    # a word of turning heard only in a compass world ("swing", "pivot": MOTION_WORDS) used on a thing
    return W.VERBS["turn"][1]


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

    def dir(self, c: list[LarkToken]) -> Arg:
        word = next(str(t) for t in c if t.type in ("DIRECTION", "UP", "DOWN"))
        return Arg("direction", Ref(word), symbol=word)

    # -- motion by distance, angle and compass -----------------------------------------------------
    def angle(self, c: list[LarkToken]) -> Arg:
        n = self.amount(c[:1])
        return Arg("angle", Ref(f"{n} degrees"), symbol=str(n))

    def distance(self, c: list[LarkToken]) -> Arg:
        unit = str(c[-1])
        n = 1 if c[0].type == "DET" else self.amount(c[:1])  # "a foot"
        metres = n * W.UNITS[unit]
        return Arg("distance", Ref(f"{n} {unit}", head=unit, mods=(str(n),)), symbol=f"{metres:g}")

    def compass(self, c: list[LarkToken]) -> Arg:
        word = next(str(t) for t in c if t.type == "COMPASS")
        return Arg("heading", Ref(word), symbol=str(W.COMPASS[word]))

    def sense(self, c: list[Any]) -> Arg:
        word = str(c[0])
        return Arg("sense", Ref("backwards" if W.SENSES[word] < 0 else "forward"), symbol=str(W.SENSES[word]))

    def turn(self, c: list[Any]) -> Instruction:
        side = next((x for x in c if isinstance(x, Arg) and x.sem_type == "direction"), None)
        angle = next((x for x in c if isinstance(x, Arg) and x.sem_type == "angle"), None)
        bare = next((t for t in c if isinstance(t, LarkToken) and t.type == "NUM"), None)
        if bare is not None:  # "turn right ninety": degrees, said or not
            angle = self.angle([bare])
        if any(isinstance(t, LarkToken) and t.type == "AROUND" for t in c):
            angle = Arg("angle", Ref("180 degrees"), symbol="180")
        # "turn left" is a quarter turn; "turn 90 degrees" without a side turns right, as people mostly mean
        side = side or Arg("direction", Ref(""), symbol="right")
        angle = angle or Arg("angle", Ref(""), symbol="90")
        return Instruction("turn", (side, angle), verb=_verb(c))

    def drive(self, c: list[Any]) -> Instruction:
        sense = next((x for x in c if isinstance(x, Arg) and x.sem_type == "sense"), None)
        if sense is None:
            word = next(str(t) for t in c if isinstance(t, LarkToken) and t.type in ("SENSE", "V_BACKUP"))
            sign = -1 if W.SENSES.get(word, -1) < 0 else 1
            sense = Arg("sense", Ref("backwards" if sign < 0 else "forward"), symbol=str(sign))
        distance = next((x for x in c if isinstance(x, Arg) and x.sem_type == "distance"), None)
        return Instruction("drive", (sense, distance or _METRE), verb=_verb(c))

    def face(self, c: list[Any]) -> Instruction:
        return Instruction("face", (self.compass([t for t in c if isinstance(t, LarkToken)]),), verb=_verb(c))

    def heading(self, c: list[Any]) -> Instruction:
        distance = next((x for x in c if isinstance(x, Arg) and x.sem_type == "distance"), None)
        return Instruction("driveHeading", (self.compass([t for t in c if isinstance(t, LarkToken)]),
                                            distance or _METRE), verb=_verb(c))

    def through(self, c: list[Any]) -> Instruction:
        (np,) = _refs(c)
        return Instruction("goThrough", (Arg("location", np, role="through"),), verb=_verb(c))

    def picture(self, c: list[Any]) -> Instruction:
        return Instruction("takePicture", (), verb="take")

    def amount_part(self, c: list[LarkToken]) -> Arg:
        n = self.amount(c)
        return Arg("distance", Ref(str(n)), symbol=str(n))

    # -- frames ------------------------------------------------------------------------------------
    def go(self, c: list[Any]) -> Instruction:
        (np,) = _refs(c)
        return Instruction("goTo", (Arg("location", np, role="to"),), verb=_verb(c))

    def move(self, c: list[Any]) -> Instruction:
        direction = next(x for x in c if isinstance(x, Arg))
        steps = next((x for x in c if isinstance(x, int)), 1)
        return Instruction("move", (direction, Arg("distance", Ref(str(steps)), symbol=str(steps))), verb=_verb(c))

    def move_said_without_verb(self, c: list[Any]) -> Instruction:
        # "One step up instead": a whole move without its verb, a correction of a move (verb "").
        direction = next(x for x in c if isinstance(x, Arg))
        steps = next(x for x in c if isinstance(x, int))
        return Instruction("move", (direction, Arg("distance", Ref(str(steps)), symbol=str(steps))), verb="")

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

    def put(self, c: list[Any]) -> Instruction:
        """'Put the block on the Beta desk'; 'put it down' leaves the place to where the robot is."""
        obj, *place = _refs(c)
        return Instruction("placeObject", (_as_arg(obj, "object"), *place), verb=_verb(c))

    def tool(self, c: list[Any]) -> Instruction:
        # "Hit it." without its tool leaves the tool to ask for (or to a negation: "don't hit it").
        obj, *tool = _refs(c)
        return Instruction(_action(c), (_as_arg(obj, "workpiece"), *tool), verb=_verb(c))

    def tool_used_to(self, c: list[Any]) -> Instruction:
        tool, obj = _refs(c)  # "use the socket to turn it"
        verb = next(str(t) for t in c if isinstance(t, LarkToken) and t.type == "V_TOOL")
        return Instruction(W.VERBS[verb][1], (_as_arg(obj, "workpiece"), Arg("tool", tool, role="with")), verb=verb)

    def tool_given(self, c: list[Any]) -> Instruction:
        # "give it a whack with the hammer", "give the bolt a turn with the wrench"
        obj, *tool = _refs(c)
        verb = next(str(t) for t in c if isinstance(t, LarkToken) and t.type == "V_TOOL")
        return Instruction(W.VERBS[verb][1], (_as_arg(obj, "workpiece"), *tool), verb=verb)

    def use(self, c: list[Any]) -> Arg:
        (np,) = _refs(c)
        return Arg("any", np)  # a placeholder verb: the type comes from what the phrase denotes

    def deliver(self, c: list[Any]) -> Instruction:
        meal = next(x for x in c if isinstance(x, Ref))
        swaps = next((x for x in c if isinstance(x, tuple)), ())
        return Instruction("deliver", (Arg("meal", meal),), verb=_verb(c), swaps=swaps)

    def _meal_arg(self, x: Any) -> Any:
        return Arg("meal", x) if isinstance(x, Ref) and x.head == "meal" else x

    def meal(self, c: list[LarkToken]) -> Ref:
        number = str(c[-1])
        word = number if not number.isdigit() else next((w for w, n in W.NUMBERS.items() if n == int(number)), number)
        return Ref(" ".join(map(str, c)), head="meal", mods=(word,))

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

    def fragment(self, c: list[Any]) -> Arg | tuple[str, Any]:
        swaps = next((x for x in c if isinstance(x, tuple)), None)
        if swaps is not None:  # "chicken instead of peaches", "make it with soda instead of milk"
            return ("swaps", (None, swaps))
        x = self._meal_arg(c[0])
        return x if isinstance(x, Arg) else Arg("any", x)

    def meal_swaps(self, c: list[Any]) -> tuple[str, Any]:
        swaps = next(x for x in c if isinstance(x, tuple))
        return ("swaps", (Arg("meal", c[0]), swaps))

    def ack(self, c: list[Any]) -> None:
        return None  # "Great, now ...": nothing of the instruction

    def sequence(self, c: list[Any]) -> tuple[str, Any]:
        steps = [x for x in c if not isinstance(x, LarkToken)]
        while len(steps) > 1 and steps[-1] == "stop":
            steps.pop()  # "go to the door and stop": the stop is part of going there, not a cancel
        # "go to the lake and then the city": a part without its verb takes the verb of the part before
        steps = [_as_part(x) if isinstance(x, Ref) else x for x in steps]
        if len(steps) == 1:  # "... and stop" left one part: it is that part
            only = steps[0]
            if isinstance(only, Instruction):
                return ("instruction", only)
            if isinstance(only, (str, tuple)):
                return only  # "stop", or a frame that is not an action ("wait for me ... and then freeze")
            return ("cannot", f"What should I do with {_what(only).removeprefix('use ')}?")
        odd = next((x for x in steps if not isinstance(x, (Instruction, Arg))), None)
        if odd is not None:
            return ("cannot", f"I can do actions on things one after another, but not \"{_what(odd)}\" among them.")
        return ("sequence", tuple(steps))

    def negation(self, c: list[Any]) -> tuple[str, Any]:
        return ("negation", c[-1])

    def contrast(self, c: list[Any]) -> tuple[str, Any]:
        rejected, new = [self._meal_arg(x) for x in c if not isinstance(x, LarkToken)]
        return ("contrast", (_as_part(new), _as_part(rejected)))

    def rejected(self, c: list[Any]) -> tuple[str, Any]:
        return ("rejected", _as_part(self._meal_arg(c[-1])))

    def resume(self, c: list[Any]) -> dict[str, Any]:
        edits = next((x for x in c if isinstance(x, list)), [])
        return {"edits": edits, "kind": "resume"}

    def praise(self, c: list[Any]) -> tuple[str, str]:
        return ("social", "Thank you.")

    def thanks(self, c: list[Any]) -> tuple[str, str]:
        return ("social", "You're welcome.")

    def where(self, c: list[Any]) -> tuple[str, str]:
        return ("question", "where")

    def what(self, c: list[Any]) -> tuple[str, str]:
        return ("question", "what")

    # -- the whole utterance -----------------------------------------------------------------------
    def edits(self, c: list[LarkToken]) -> list[Any]:
        return list(c)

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
            elif isinstance(x, tuple) and x[0] == "rejected":
                out["rejected"] = x[1]
            elif isinstance(x, tuple) and x[0] == "contrast":
                out.update(kind="fragment", fragment=x[1][0], rejected=x[1][1])
            elif isinstance(x, tuple) and x[0] == "swaps":
                out.update(kind="fragment", fragment=x[1][0], swaps=x[1][1])
            elif isinstance(x, tuple) and x[0] == "sequence":
                out.update(kind="sequence", steps=x[1])
            elif isinstance(x, tuple) and x[0] == "instruction":
                out.update(kind="instruction", instruction=x[1])
            elif isinstance(x, tuple):
                out.update(kind=x[0], reply=x[1])
        return out

    def only_edits(self, c: list[Any]) -> dict[str, Any]:
        # "Never mind." / "Scratch that." alone drop the goal; "No!" / "Wait." alone halt and ask.
        cancels = any(t.type == "CANCEL" for t in c[0] if isinstance(t, LarkToken))
        return {"edits": [str(t) for t in c[0]], "kind": "cancel" if cancels else "edits"}


# A drive without its distance goes a metre; the empty words say it was not said, so a refinement can add it.
_METRE = Arg("distance", Ref("", head="metre"), symbol="1")


def _as_part(x: Any) -> Arg:
    return x if isinstance(x, Arg) else Arg("any", x)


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


# A failed parse that has a frame's verb but not what the frame needs: the question for the missing part.
_HINTS = {
    "V_GO": "Where should I go?", "V_MOVE": "Where should I go?", "V_APPROACH": "Where should I go?",
    "V_PICK": "What should I pick up?", "V_GRASP": "What should I pick up?", "V_GIVE": "What should I pick up?",
    "V_RETRIEVE": "Where should I take it from?", "V_TOOL": "What should I use?", "V_DELIVER": "Which meal?",
    "V_PUT": "What should I put down, and where?", "V_USE": "What should I use?",
}
# Kinds that can stand after a verb in some frame: a failure at one of these is an incomplete frame, not
# words out of place.
_CONTINUES = ("DET", "TO", "FROM", "WITH", "UP", "DOWN", "ON", "AT", "ME", "MEAL", "NUMBER", "PRONOUN", "NAME",
              "ADJ", "OTHER", "NOUN", "ONE", "NUM", "STEP", "DIRECTION")


def _hint(tokens: list[Token]) -> str:
    kinds = [t.kind for t in tokens if t.kind not in EDIT_KINDS]
    if kinds and kinds[0] in _HINTS and all(k in _CONTINUES for k in kinds[1:]):
        return _HINTS[kinds[0]]
    said = " ".join(t.text for t in tokens)
    return f"I don't understand \"{said}\"."


# Parse trees by the kinds of the tokens: the tree of "go to the Alpha desk" is the tree of "go to the Beta desk"
# with other words at its leaves, and Earley's parse is the slow part of understanding (milliseconds).
_TREES: dict[tuple[str, ...], Tree | UnexpectedInput] = {}
_TREES_KEPT = 4096


def forget_parses() -> None:
    """Drop the kept parse trees (to measure a parse of a sentence shape not seen before)."""
    _TREES.clear()


def _parse_tree(tokens: list[Token]) -> Tree:
    kinds = tuple(t.kind for t in tokens)
    found = _TREES.get(kinds)
    if found is None:
        try:
            found = grammar().parse(tokens)
        except UnexpectedInput as err:
            found = err
        if len(_TREES) >= _TREES_KEPT:
            _TREES.pop(next(iter(_TREES)))
        _TREES[kinds] = found
    if isinstance(found, UnexpectedInput):
        raise found
    return _with_words(found, iter(tokens))


def _with_words(tree: Tree, words: Iterator[Token]) -> Tree:
    """A copy of the tree whose leaves, in order, are these tokens (every token is a leaf: none is filtered)."""
    children: list[Any] = []
    for c in tree.children:
        if isinstance(c, Tree):
            children.append(_with_words(c, words))
        else:
            t = next(words)
            children.append(LarkToken(t.kind, t.text))
    return Tree(tree.data, children, tree.meta if tree._meta is not None else None)


def parse(text: str, tokens: list[Token], lexicon: Lexicon, repaired: str = "") -> Utterance | Problem:
    """Parse already-repaired tokens; a failure becomes a Problem with a specific reply."""
    try:
        result = _ToSemantics().transform(_parse_tree(tokens))
    except UnexpectedInput as err:
        return Problem(_hint(tokens), detail=str(err).strip().splitlines()[0])
    return Utterance(
        text=text,
        words=tuple(t.text for t in tokens),
        kind=result["kind"],
        edit_terms=tuple(result["edits"]),
        instruction=result.get("instruction"),
        fragment=result.get("fragment"),
        reply=result.get("reply", ""),
        repaired=repaired,
        steps=tuple(result.get("steps", ())),
        rejected=result.get("rejected"),
        swaps=tuple(result.get("swaps", ())),
    )
