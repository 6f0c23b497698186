"""The Earley parser over tagged tokens: built once, its trees kept by the kinds of their tokens, and a failed
parse put in words."""
from __future__ import annotations

import threading
from importlib import resources
from typing import Any, Iterator

from lark import Lark, Token as LarkToken, Tree
from lark.exceptions import UnexpectedInput
from lark.lexer import Lexer

from nlu import words as W
from nlu.lexicon import Token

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


def hint(tokens: list[Token]) -> str:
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


def parse_tree(tokens: list[Token]) -> Tree:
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
