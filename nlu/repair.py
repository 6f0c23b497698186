"""Disfluency repair inside one utterance: fillers, repeated words and false starts go before meaning is built."""
from __future__ import annotations

from nlu.lexicon import SKIPPED_KINDS, Token
from nlu.words import editing_kinds

# Editing terms that can interrupt an utterance mid-way ("the green, ah, no, ah, red box").
_INTERRUPTING = editing_kinds("term", "cancel")
# Where what "I said ..." names ends: the next editing or cancel term, or "instead".
_EDGE = editing_kinds("term", "instead", "cancel")
# Editing terms that may open an utterance before a sequence word ("actually, then grab it").
_OPENING = editing_kinds("term", "instead")
# Kinds that can stand for one another where a repair retraces: "meal four, no, one", "the red, no, the
# other block", "left, no, up".
_CLASS = {"ONE": "NUM", "ADJ": "NAME", "OTHER": "NAME", "UP": "DIRECTION", "DOWN": "DIRECTION"}
# Bounds what a person's input can make the repair do: each false start removed shortens the utterance.
MAX_WORDS = 200


def _class(kind: str) -> str:
    return _CLASS.get(kind, kind)


def repair(tokens: list[Token]) -> tuple[list[Token], str]:
    """The tokens the parser should see, and a note describing any false start that was removed."""
    out: list[Token] = []
    for tok in tokens[:MAX_WORDS]:
        if tok.kind in SKIPPED_KINDS + ("COMMA", "SEQ"):
            continue
        if out and out[-1] == tok and tok.kind not in ("NAME", "ADJ"):
            continue  # "the the"
        out.append(tok)
    # "Then, grab the block." / "And then go to the Alpha desk.": a sequence word opening the utterance
    # joins it to what was said before; the utterance on its own starts after it.
    lead = next((i for i, t in enumerate(out) if t.kind not in _OPENING), len(out))
    while lead < len(out) and out[lead].kind in ("THEN", "AND"):
        del out[lead]
    out, said = _said_but_meant(out)
    notes = [said] if said else []
    while True:
        out, note = _false_start(out)
        if not note:
            return out, "; ".join(notes)
        notes.append(note)


def _said_but_meant(tokens: list[Token]) -> tuple[list[Token], str]:
    """'I said the Beta desk but I meant the Alpha desk': what was said is the part replaced."""
    start = next((i for i, t in enumerate(tokens) if t.kind == "SAID"), None)
    if start is None:
        return tokens, ""
    end = next((i for i in range(start + 1, len(tokens)) if tokens[i].kind in _EDGE), None)
    if end is None:
        return [t for t in tokens if t.kind != "SAID"], ""
    cut = end - 1 if tokens[end - 1].kind == "BUT" else end
    dropped = " ".join(t.text for t in tokens[start:cut])
    said = tokens[start + 1 : cut]
    if said and not any(t.kind.startswith("V_") for t in said):
        # a part, not a whole instruction: kept as what is rejected ("I meant fries, not grapes")
        return tokens[:start] + tokens[end:] + [Token("NOT", "not"), *said], f"replaced: '{dropped}'"
    return tokens[:start] + tokens[end:], f"replaced: '{dropped}'"


def _false_start(tokens: list[Token]) -> tuple[list[Token], str]:
    """'pass me the green no red box' -> 'pass me the red box': the words after the editing term replace
    the words before it from the last place where the same kind of word stood (Levelt's retracing).
    One false start at a time; the caller repeats until none is left."""
    start = 0
    while start < len(tokens) and tokens[start].kind in _EDGE:
        start += 1
    end = len(tokens)
    while end > start and tokens[end - 1].kind in _EDGE:
        end -= 1
    for i in range(start + 1, end - 1):
        if tokens[i].kind not in _INTERRUPTING:
            continue
        j = i
        while j < end and tokens[j].kind in _INTERRUPTING:
            j += 1
        before, after = tokens[start:i], tokens[j:end]
        if not after:
            break
        first = _class(after[0].kind)
        retrace = next((k for k in range(len(before) - 1, -1, -1) if _class(before[k].kind) == first), None)
        if retrace is None:
            continue  # nothing to retrace to: not a false start ("go to the desk, no" is handled elsewhere)
        if retrace > 0 and before[retrace - 1].kind == "NOT":
            retrace -= 1  # "not the box, I meant the green block": the 'not' went with the box, not the block
        fixed = tokens[:start] + before[:retrace] + after + tokens[end:]
        dropped = " ".join(t.text for t in before[retrace:] + tokens[i:j])
        return fixed, f"false start removed: '{dropped}'"
    return tokens, ""
