"""The Earley parser over tagged tokens: built once, its trees kept by the kinds of their tokens, and a failed
parse put in words."""
from __future__ import annotations

import hashlib
import os
import pickle
import threading
from importlib import resources
from pathlib import Path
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
    """Drop the kept parse trees (to measure a parse of a sentence shape not seen before); trees kept on disk
    are not read again by this process either."""
    _TREES.clear()
    os.environ.pop(_DISK, None)


def parse_tree(tokens: list[Token]) -> Tree:
    kinds = tuple(t.kind for t in tokens)
    found = _TREES.get(kinds)
    if found is None:
        found = _kept_on_disk(kinds)
    if found is None:
        try:
            found = grammar().parse(tokens)
        except UnexpectedInput as err:
            found = err
        _keep_on_disk(kinds, found)
        if len(_TREES) >= _TREES_KEPT:
            _TREES.pop(next(iter(_TREES)))
        _TREES[kinds] = found
    if isinstance(found, UnexpectedInput):
        raise found
    return _with_words(found, iter(tokens))


# Trees kept on disk for other processes, in the directory DOINSTEAD_PARSE_CACHE names (unset: none). The test
# suite sets it for one run, so its workers and the REPLs it starts parse each shape once between them; a file
# is named for the grammar's text and the kinds, so a tree is never read for another grammar.
_DISK = "DOINSTEAD_PARSE_CACHE"


class KeptFailure(UnexpectedInput):
    """A failed parse read from disk: its message (all that nlu/parser.py keeps of one)."""

    def __init__(self, message: str) -> None:
        super().__init__(message)
        self.message = message

    def __str__(self) -> str:
        return self.message


def _disk_path(kinds: tuple[str, ...]) -> Path | None:
    where = os.environ.get(_DISK)
    if not where:
        return None
    return Path(where) / hashlib.sha256("\n".join((_GRAMMAR, *kinds)).encode()).hexdigest()


def _kept_on_disk(kinds: tuple[str, ...]) -> Tree | UnexpectedInput | None:
    path = _disk_path(kinds)
    if path is None or not path.exists():
        return None
    try:
        kept = pickle.loads(path.read_bytes())
    except Exception:  # a file half written by a process killed mid-write: parse again
        return None
    return KeptFailure(kept) if isinstance(kept, str) else kept if isinstance(kept, Tree) else None


def _keep_on_disk(kinds: tuple[str, ...], found: Tree | UnexpectedInput) -> None:
    path = _disk_path(kinds)
    if path is None:
        return
    kept = str(found) if isinstance(found, UnexpectedInput) else found
    try:  # written whole under another name, then renamed: a reader never sees half a file
        part = path.with_name(f"{path.name}.{os.getpid()}.{threading.get_ident()}")
        part.write_bytes(pickle.dumps(kept))
        os.replace(part, path)
    except OSError:
        pass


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
