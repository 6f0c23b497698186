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


class _TaggedLexer(Lexer):
    """Feeds lark the tokens the lexicon already tagged (lark's custom-lexer hook)."""

    def __init__(self, lexer_conf: Any) -> None:
        pass

    def lex(self, data: Any, *_: Any) -> Iterator[LarkToken]:  # type: ignore[override]
        for tok in data:
            yield LarkToken(tok.kind, tok.text)


_GRAMMAR = resources.files("nlu").joinpath("grammar.lark").read_text()
_LARK = Lark(_GRAMMAR, parser="lalr", lexer=_TaggedLexer)


class _ToSemantics(Transformer):  # type: ignore[type-arg]
    """Tree -> Utterance pieces; the frame table in words.py gives each argument its type."""

    def mod(self, c: list[LarkToken]) -> LarkToken:
        return c[0]

    def _ref(self, c: list[Any], head: str | None) -> Ref:
        said = " ".join(str(t) for t in c)
        mods = tuple(str(t) for t in c if isinstance(t, LarkToken) and t.type in ("NAME", "ADJ"))
        return Ref(words=said, head=head, mods=mods)

    def described(self, c: list[Any]) -> Ref:
        return self._ref(c, head=str(c[-1]))

    def one(self, c: list[Any]) -> Ref:
        return Ref(words=" ".join(map(str, c)), head=None, mods=self._ref(c, None).mods, pronoun="one")

    def named(self, c: list[Any]) -> Ref:
        return self._ref(c, head=None)

    def pronoun(self, c: list[LarkToken]) -> Ref:
        return Ref(words=str(c[0]), pronoun=str(c[0]))

    def go(self, c: list[Any]) -> Instruction:
        return _frame("V_GO", [x for x in c if isinstance(x, Ref)])

    def stop(self, c: list[Any]) -> str:
        return "stop"

    def edits(self, c: list[LarkToken]) -> list[str]:
        return [str(t) for t in c]

    def start(self, c: list[Any]) -> dict[str, Any]:
        out: dict[str, Any] = {"edits": [], "instruction": None, "stop": False}
        for x in c:
            if isinstance(x, list):
                out["edits"] += x
            elif isinstance(x, Instruction):
                out["instruction"] = x
            elif x == "stop":
                out["stop"] = True
        return out

    def only_edits(self, c: list[Any]) -> dict[str, Any]:
        return {"edits": c[0], "instruction": None, "stop": False}


def _frame(frame: str, refs: list[Ref]) -> Instruction:
    action, types = W.FRAME_ACTIONS[frame]
    return Instruction(action, tuple(Arg(t, r) for t, r in zip(types, refs)))


# Failed parses matched to the nearest example give a reply that says what was missing.
_HINTS = {
    "Where should I go?": ["go", "go to", "go to the", "drive to"],
    "Which one do you mean?": ["go to the red", "go to the beta desk desk"],
}


def _hint(tokens: list[Token], lexicon: Lexicon, err: UnexpectedInput) -> str:
    def parse_text(text: str) -> Any:
        return _LARK.parse(lexicon.tag(text))

    found = err.match_examples(parse_text, _HINTS, use_accepts=True)
    if found:
        return str(found)
    said = " ".join(t.text for t in tokens)
    return f"I don't understand \"{said}\"."


def parse(text: str, tokens: list[Token], lexicon: Lexicon) -> Utterance | Problem:
    """Parse already-repaired tokens; a failure becomes a Problem with a specific reply."""
    try:
        result = _ToSemantics().transform(_LARK.parse(tokens))
    except UnexpectedInput as err:
        return Problem(_hint(tokens, lexicon, err), detail=str(err).strip().splitlines()[0])
    return Utterance(
        text=text,
        words=tuple(t.text for t in tokens),
        edit_terms=tuple(result["edits"]),
        instruction=result["instruction"],
        stop=result["stop"],
    )
