"""Edits of the lesson being taught, heard only while a lesson goes on: "scratch that last step", "skip that",
"do that twice", "no, before that, approach the Beta desk" (words.py's LESSON_EDITS), said in people's own ways
("ugh, nope, revert that", "forget that one") and followed in the same line by the step meant instead ("undo that!
put the cup on the tray") or by an aside; "the bridge first, then the forest" puts the last steps in order."""
from __future__ import annotations

import re

from nlu import lesson_edit_words as E
from nlu import words as W
from nlu.lexicon import Lexicon, split_words
from nlu.semantics import EditLesson

# Words around an edit that carry nothing of it: editing terms, fillers, requests ("oops, undo that please").
_AROUND = frozenset({*(t for t in W.EDITING_TERMS if " " not in t), *W.FILLERS, "please", "ok", "okay", "robot",
                     "just", "oh", "nope", "hmm", "actually", "now", "then", "and", "sorry", "oops", "whoops",
                     *(w for w in E.VOCATIVES if " " not in w)})
_LEAD_WORDS = _AROUND | {w for w in E.LEAD_INS if " " not in w}  # "nope undo that lol"
_KINDS = {" ".join(split_words(p)): kind for kind, phrases in W.LESSON_EDITS.items() for p in phrases}
_NUMBERS = {**W.TIMES_WORDS, **{f"{w} times": n for w, n in W.NUMBERS.items()}}
_TIMES = re.compile(r"^(?:(?:do|repeat) (?:that|it|that step|the last step) )?(?P<n>.+)$")


def lesson_edit(text: str) -> EditLesson | None:
    """The edit of the lesson `text` says, or None when it says something else (a step, say)."""
    text = re.sub(r"\s+[-\u2013\u2014]+\s+|[\u2013\u2014]", ", ", text)  # "undo that - on the desk": a dash parts clauses
    words = _trimmed([w for w in split_words(text) if w != ","])
    said = " ".join(words)
    if said in _KINDS:
        return EditLesson(text=text, words=tuple(words), kind=_KINDS[said])
    times = _times(said)
    if times is not None:
        return EditLesson(text=text, words=tuple(words), kind="again", times=times)
    rest = _after_before_that(text)
    if rest:
        return EditLesson(text=text, words=tuple(words), kind="before", rest=rest)
    return _in_clauses(text)


def _kind_of(words: list[str]) -> str | None:
    """'revert that', 'forget that one', 'take it back', "don't do that": the edit a clause says, or None."""
    said = " ".join(words)
    if said in _KINDS:
        return _KINDS[said]
    for kind, phrases in E.WHOLE.items():
        if said in phrases:
            return kind
    for kind, verbs in E.TAKE_BACK_VERBS.items():
        for verb in verbs:
            if said == verb or (said.startswith(verb + " ") and said[len(verb) + 1:] in E.TAKE_BACK_POINTERS):
                return kind
    for verb, kind in E.SPLIT_VERBS.items():  # "take that one back"
        first, last = verb.split(" ")
        if words[:1] == [first] and words[-1:] == [last] and " ".join(words[1:-1]) in E.TAKE_BACK_POINTERS:
            return kind
    return None


_CLAUSE = re.compile(r"[^.!?;,:]+[.!?;,:]*")


def _in_clauses(text: str) -> EditLesson | None:
    """An edit said among other clauses: lead-ins before it ("oh dear, silly me, forget that one"), and after it
    the step meant instead or an aside (`rest`: the text after the edit, as typed; the policy tells which)."""
    clauses = [(m.group(), m.start(), m.end()) for m in _CLAUSE.finditer(text)]
    for clause, start, end in clauses:
        words = _trimmed([w for w in split_words(clause) if w != ","], _LEAD_WORDS)
        said = " ".join(words)
        if not words or said in E.LEAD_INS:
            continue
        if any(said == p or said.startswith(p + " ") for p in W.BEFORE_THAT):  # "hang on, before that, ..."
            rest = _after_before_that(text[start:])
            return EditLesson(text=text, words=tuple(split_words(text)), kind="before", rest=rest) if rest else None
        kind = _kind_of(words) or _kind_of(_trimmed([w for w in split_words(clause) if w != ","]) or [""])
        if kind is None:
            return _reordered(text)
        rest = text[end:].strip()
        return EditLesson(text=text, words=tuple(split_words(text)), kind=kind, rest=rest)  # type: ignore[arg-type]
    return None


# A part of a step said alone: where it goes ("on the white table"), or the thing ("the blue one").
_FRAGMENT_KINDS = ("ON", "TO", "AT", "IN", "INTO", "ONTO", "WITH", "DET", "ADJ", "NAME", "NOUN", "FOOD", "OTHER",
                   "ONE", "GENERIC", "NUM", "DIRECTION", "UNIT", "COMMA", "SKIP", "FILLER")


def as_correction(edit: EditLesson, lexicon: Lexicon) -> str | None:
    """'Ah sorry, scratch that, on the white table.': a take-back followed by a part of a step with no verb
    replaces that part of the step taken back, as "no, on the white table." does; None when what follows is
    no such part (a whole step, an aside, nothing)."""
    rest = edit.rest.strip(" .!?,;:")
    if edit.kind != "scratch" or not rest:
        return None
    tokens = [t for t in lexicon.tag(rest) if t.kind not in ("SKIP", "FILLER")]
    if not tokens or tokens[0].kind in ("COMMA", "NUM") or not all(t.kind in _FRAGMENT_KINDS for t in tokens):
        return None
    return f"no, {rest}."


def _reordered(text: str) -> EditLesson | None:
    """'Actually, the river first, then the park.' / 'the other way round': the last steps in another order
    (`rest`: the things in their new order, as typed, one a line; '' for the other way round)."""
    words = _trimmed([w for w in split_words(text) if w != ","])
    said = " ".join(w for w in words if w not in E.LEAD_INS)
    if said in E.OTHER_WAY or any(said.endswith(" " + w) and said.split(" ")[0] in ("no", "sorry", "wait")
                                  for w in E.OTHER_WAY):
        return EditLesson(text=text, words=tuple(words), kind="reorder", rest="")
    lowered = re.sub(r"\s+", " ", text.replace(",", " , ")).strip()
    firsts = "|".join(re.escape(f) for f in sorted(E.FIRST, key=len, reverse=True))
    thens = "|".join(re.escape(t) for t in sorted(E.THEN, key=len, reverse=True))
    found = re.search(rf"^(?P<pre>.*?)\b(?P<a>[^,]+?) (?:{firsts}) ?,? (?:{thens}) (?P<b>.+?)[.!?]*$", lowered, re.I)
    if found is None:
        return None
    pre = [w for w in split_words(found.group("pre")) if w != ","]
    if not pre or (_trimmed(pre) and " ".join(_trimmed(pre)) not in E.LEAD_INS):
        return None  # an editing term says it is a correction: "go to the lake first, then the farm" is a step
    parts = [found.group("a"), *re.split(rf" ,? ?(?:{thens}) ", found.group("b"), flags=re.I)]
    parts = [p.strip(" ,") for p in parts if p.strip(" ,")]
    if len(parts) < 2:
        return None
    return EditLesson(text=text, words=tuple(words), kind="reorder", rest="\n".join(parts))


def _trimmed(words: list[str], around: frozenset[str] = _AROUND) -> list[str]:
    """Without the words around the edit, at either end."""
    while words and words[0] in around:
        words = words[1:]
    while words and words[-1] in around - {"then", "and"}:
        words = words[:-1]
    return words


def _times(said: str) -> int | None:
    """'do that twice', 'three times', 'do it 3 times': how often in all, or None."""
    found = _TIMES.match(said)
    if found is None:
        return None
    n = found.group("n")
    digits = re.fullmatch(r"(\d+) times", n)
    if digits:
        return int(digits.group(1)) if 1 < int(digits.group(1)) <= 10 else None
    return _NUMBERS.get(n) if _NUMBERS.get(n, 0) > 1 else None


def _after_before_that(text: str) -> str:
    """The correction after 'before that' (as typed, without the words that point at the step), or ''."""
    typed = re.sub(r"\s+", " ", text.replace(",", " , ")).strip()
    lower = typed.lower()
    words = lower.split(" ")
    start = 0
    while start < len(words) and words[start] in _AROUND | {","}:
        start += 1
    head = " ".join(words[start:])
    pointer = next((p for p in W.BEFORE_THAT if head.startswith(p + " ")), None)
    if pointer is None:
        return ""
    rest = typed.split(" ")[start + len(pointer.split(" ")):]
    while rest and rest[0] in (",", ":"):
        rest = rest[1:]
    joined = " ".join(rest).replace(" ,", ",")
    link = next((k for k in W.BEFORE_THAT_LINKS if joined.lower().startswith(k + " ")), None)
    return joined[len(link) + 1:] if link else joined
