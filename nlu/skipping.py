"""Unknown words a line is read without ("go to the end of the hallway super fast", "use the milk this time"): when
the line cannot be read because of them, it is read again without them, and the reading stands only if it is
whole and every slot grounded to one thing; the robot then says what it skipped, and `:why` lists it. A word
that would change which thing is meant ("the sweet block" when two blocks fit) is still named as unknown."""
from __future__ import annotations

from dataclasses import fields, replace
from typing import Callable

from nlu import talk
from nlu import words as W
from nlu.context import Context
from nlu.lexicon import Lexicon, Token, typed_words
from nlu.semantics import Reading, TeachEnd, Utterance

# Words that go with an unknown word they stand before ("this time", "a few", "at night", "in the corner"):
# left out with it when the line reads without them only so.
_MODIFIERS = ("DET", "ADJ", "OTHER", "NUM", "ONE", "SKIP", "FILLER")
_PREPOSITIONS = ("ON", "AT", "FOR", "WITH", "TO", "FROM", "OF")
Read = Callable[[Reading, list[Token]], None]
ReadFrame = Callable[[str, Lexicon, Context], Utterance | None]


def may_read_without(reading: Reading, tokens: list[Token]) -> bool:
    """Whether the line failed for its unknown words alone: never read, no question pending, and not an action
    the robot does not know ("frobnicate the block" is asked about, not guessed)."""
    return reading.problem is not None and reading.utterance is None and not reading.problem.pending \
        and not reading.talk and any(t.kind == "UNKNOWN" for t in tokens) and talk.unknown_verb(tokens) is None


def read_without(reading: Reading, tokens: list[Token], read: Read) -> bool:
    """Read the line again without its unknown words (then with the words that go with them); the first reading
    that is whole and grounded replaces `reading`, with a remark of what was skipped. Whether one did."""
    for reach, left_out in _ways_to_leave_out(tokens):
        if reach and _fills_a_slot(reading, tokens, left_out, read):
            continue  # "on the sprocket" is where the milk goes: put down elsewhere it is no reading
        trial = Reading(said=reading.said, question=reading.question, guessed=list(reading.guessed),
                        remarks=list(reading.remarks),
                        skipped=[w for w in reading.skipped if w not in {t.text for t in tokens if t.kind == "UNKNOWN"}])
        read(trial, [t for i, t in enumerate(tokens) if i not in left_out])
        if trial.problem is None and not trial.talk and trial.utterance is not None \
                and (trial.resolved is not None or trial.steps or trial.negated is not None):
            said = _chunks(tokens, left_out)
            trial.skipped += said
            trial.unknown = [tokens[i].said or tokens[i].text for i in sorted(left_out) if tokens[i].kind == "UNKNOWN"]
            trial.remarks.append(f"(I skipped {_listed(said)}.)")
            trial.notes.append(f"read without {_listed(said)}")
            for f in fields(Reading):
                setattr(reading, f.name, getattr(trial, f.name))
            return True
    return False


def _fills_a_slot(reading: Reading, tokens: list[Token], left_out: frozenset[int], read: Read) -> bool:
    """Whether the phrases left out stand where the verb takes a thing or place: with "it" in their place
    ("put the milk on it") the line reads; with "it" after a whole instruction ("go to the lab at it") it does not."""
    said: list[Token] = []
    for i, t in enumerate(tokens):
        if i not in left_out:
            said.append(t)
        elif t.kind in _PREPOSITIONS:
            said.append(t)
        elif i + 1 == len(tokens) or i + 1 not in left_out:
            said.append(Token("PRONOUN", "it"))
    scratch = Reading(said=reading.said)
    read(scratch, said)
    return scratch.utterance is not None


def _ways_to_leave_out(tokens: list[Token]) -> list[tuple[int, frozenset[int]]]:
    """The unknown words alone (0); with the modifiers before each (1); with a preposition before those too (2)."""
    unknown = [i for i, t in enumerate(tokens) if t.kind == "UNKNOWN"]
    ways: list[tuple[int, frozenset[int]]] = []
    for reach in (0, 1, 2):
        out: set[int] = set()
        for i in unknown:
            out.add(i)
            j = i
            if reach >= 1:
                while j > 0 and (tokens[j - 1].kind in _MODIFIERS or j - 1 in unknown):
                    j -= 1
                    out.add(j)
            if reach >= 2 and j > 0 and tokens[j - 1].kind in _PREPOSITIONS:
                out.add(j - 1)
        if reach >= 2:
            out |= _left_hanging(tokens, out)
        way = frozenset(out)
        if all(way != w for _, w in ways) and len(way) < len(tokens):
            ways.append((reach, way))
    return ways


def _left_hanging(tokens: list[Token], out: set[int]) -> set[int]:
    """The words that, once the others are left out, would stand before nothing: "at" in "at once, quick as a flash"."""
    hanging: set[int] = set()
    for i in range(len(tokens) - 1, -1, -1):
        later = [t for k, t in enumerate(tokens[i + 1:], i + 1) if k not in out and k not in hanging
                 and t.kind not in ("SKIP", "FILLER")]
        if i not in out and tokens[i].kind in (*_PREPOSITIONS, "DET") and (not later or later[0].kind == "COMMA"):
            hanging.add(i)
    return hanging


def _chunks(tokens: list[Token], left_out: frozenset[int]) -> list[str]:
    """The words left out, those side by side as one phrase, as they were typed."""
    chunks: list[list[str]] = []
    for i in sorted(left_out):
        word = tokens[i].said or tokens[i].text
        if chunks and i - 1 in left_out:
            chunks[-1].append(word)
        else:
            chunks.append([word])
    return [" ".join(c) for c in chunks]


def _listed(words: list[str]) -> str:
    quoted = [f"'{w}'" for w in words]
    return quoted[0] if len(quoted) == 1 else ", ".join(quoted[:-1]) + f" and {quoted[-1]}"


def ending_without(text: str, lexicon: Lexicon, ctx: Context, read_frame: ReadFrame) -> tuple[Utterance, list[str]] | None:
    """'ez thats it', "That's his lunch": a lesson's ending said with words the robot does not know, read without
    them; only an ending (a lesson's name is its own unknown words: "I'll teach you to tidy" is read as it is)."""
    if not ctx.teaching:
        return None
    words = typed_words(text)
    unknown = [w for w in words if w != "," and _unknown(w, lexicon)]
    if not unknown or len(unknown) == len(words):
        return None
    frame = read_frame(" ".join(w for w in words if w not in unknown), lexicon, ctx)
    return (frame, unknown) if isinstance(frame, TeachEnd) else None


def _unknown(word: str, lexicon: Lexicon) -> bool:
    tags = lexicon.tag(word)
    return len(tags) == 1 and tags[0].kind == "UNKNOWN" and word.lower() not in W.TALK_WORDS


def ending_steps_known(frame: TeachEnd, lexicon: Lexicon) -> tuple[TeachEnd, list[str]]:
    """'ez, thats it': a "step" said before the ending that is only words the robot does not know is no step."""
    empty = [s for s in frame.steps if typed_words(s) and all(_unknown(w, lexicon) for w in typed_words(s) if w != ",")]
    return (replace(frame, steps=tuple(s for s in frame.steps if s not in empty)), empty) if empty else (frame, [])
