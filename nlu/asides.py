"""Words said to or around the robot that no instruction needs: what it is called ("sweetie", "Harold"), an
interjection ("yay", "oops-a-daisy"), how to do it ("nice and gentle", "firmly"). They are skipped and shown
by `:why`, never asked about; an unknown word where a thing must be named still is ("the sprocket")."""
from __future__ import annotations

from dataclasses import replace

from nlu.aside_words import ASIDE, QUANTIFIERS
from nlu.lexicon import SKIPPED_KINDS, Token, getAllLemmas

_GONE = (*SKIPPED_KINDS, ASIDE, "COMMA")
_VERB_START = "V_"  # the grammar's verb terminals


def mark_asides(tokens: list[Token]) -> list[Token]:
    """The tokens with the unknown words that stand where no slot of an instruction is marked ASIDE (so
    skipped): a part between commas of unknown words only ("Harold, ..."), a word that can only be an adverb
    ("firmly"), a manner said as two words joined by "and" after the instruction ("nice and easy"), and a "you"
    before the verb ("you take the box"). Only in a line with a verb: elsewhere the word may answer a question."""
    if not any(t.kind.startswith(_VERB_START) for t in tokens):
        return tokens
    out = list(tokens)
    for span in _comma_parts(out):
        kinds = {out[i].kind for i in span}
        if "UNKNOWN" in kinds and kinds <= {"UNKNOWN", *SKIPPED_KINDS, ASIDE}:
            out[span[0] : span[-1] + 1] = [_aside(out[i]) for i in span]
    out = [_aside(t) if t.kind == "UNKNOWN" and _only_adverb(t.text) else t for t in out]
    _mark_manner(out)
    _mark_leading_you(out)
    for i in [i for i, t in enumerate(out) if t.kind == "UNKNOWN" and _quantifies(out, i)]:
        out[i] = _aside(out[i])
        if out[i + 1].text == "of":  # "both of the boxes"
            out[i + 1] = replace(out[i + 1], kind=ASIDE)
    return out


_NP_START = frozenset({"DET", "ADJ", "NAME", "NOUN", "FOOD", "OTHER", "GENERIC", "NUM"})


def _quantifies(tokens: list[Token], i: int) -> bool:
    """'all the blocks', 'both of the boxes', 'every block': a quantifier before the things named."""
    words = [tokens[i].text] + (["of"] if i + 1 < len(tokens) and tokens[i + 1].text == "of" else [])
    after = tokens[i + len(words)] if i + len(words) < len(tokens) else None
    return tokens[i].text in QUANTIFIERS and after is not None and after.kind in _NP_START


def _aside(t: Token) -> Token:
    """The token as an aside, as it was typed (a guess at a misspelling is dropped: "slow" was no "show")."""
    return replace(t, kind=ASIDE, text=(t.said or t.text).lower(), said="") if t.kind in ("UNKNOWN", "YOU") else t


def _comma_parts(tokens: list[Token]) -> list[list[int]]:
    """The indexes of each part of the line between commas (commas left out)."""
    parts: list[list[int]] = [[]]
    for i, t in enumerate(tokens):
        if t.kind == "COMMA":
            parts.append([])
        else:
            parts[-1].append(i)
    return [p for p in parts if p]


def _only_adverb(word: str) -> bool:
    """English knows the word as an adverb and as nothing else ("firmly", "gingerly"): it names no thing."""
    return set(getAllLemmas(word)) == {"ADV"}


def _manner(t: Token) -> bool:
    """A word that says how: an adjective or adverb English knows, or one of the robot's skipped adverbs."""
    if t.kind in ("SKIP", ASIDE, "GOOD"):
        return True
    return t.kind == "UNKNOWN" and bool({"ADJ", "ADV"} & set(getAllLemmas(t.said or t.text)))


def _mark_manner(tokens: list[Token]) -> None:
    """'... nice and gentle', '... good and hard': two words of manner joined by "and" that end the line (or
    a part of it between commas), after a word that is not a determiner; in place."""
    near = [i for i, t in enumerate(tokens) if t.kind != "FILLER"]
    for a, b, c in zip(near, near[1:], near[2:]):
        end = c + 1 == len(tokens) or tokens[c + 1].kind in ("COMMA", *SKIPPED_KINDS, ASIDE)
        before = tokens[a - 1].kind if a > 0 else None
        if end and tokens[b].kind == "AND" and _manner(tokens[a]) and _manner(tokens[c]) \
                and before not in ("DET", None):
            for i in (a, b, c):
                tokens[i] = _aside(replace(tokens[i], kind="UNKNOWN"))


def _mark_leading_you(tokens: list[Token]) -> None:
    """'Please, you take the blue box': a "you" that opens the instruction, just before its verb; in place."""
    content = [i for i, t in enumerate(tokens) if t.kind not in _GONE]
    if len(content) > 1 and tokens[content[0]].kind == "YOU" and tokens[content[1]].kind.startswith(_VERB_START):
        tokens[content[0]] = _aside(tokens[content[0]])
