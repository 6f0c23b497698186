"""Disfluency repair inside one utterance: fillers, repeated words and false starts go before meaning is built."""
from __future__ import annotations

from nlu.lexicon import Token

# Editing terms that can interrupt an utterance mid-way ("the green, ah, no, ah, red box").
_INTERRUPTING = ("EDIT", "WAIT", "WELL", "NO")


def repair(tokens: list[Token]) -> tuple[list[Token], str]:
    """The tokens the parser should see, and a note describing any false start that was removed."""
    out: list[Token] = []
    for tok in tokens:
        if tok.kind in ("FILLER", "COMMA", "SEQ"):
            continue
        if out and out[-1] == tok and tok.kind not in ("NAME", "ADJ"):
            continue  # "the the"
        out.append(tok)
    return _false_start(out)


def _false_start(tokens: list[Token]) -> tuple[list[Token], str]:
    """'pass me the green no red box' -> 'pass me the red box': the words after the editing term replace
    the words before it from the last place where the same kind of word stood (Levelt's retracing)."""
    start = 0
    while start < len(tokens) and tokens[start].kind in _INTERRUPTING + ("INSTEAD",):
        start += 1
    end = len(tokens)
    while end > start and tokens[end - 1].kind in _INTERRUPTING + ("INSTEAD",):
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
        retrace = next((k for k in range(len(before) - 1, -1, -1) if before[k].kind == after[0].kind), None)
        if retrace is None:
            continue  # nothing to retrace to: not a false start ("go to the desk, no" is handled elsewhere)
        fixed = tokens[:start] + before[:retrace] + after + tokens[end:]
        dropped = " ".join(t.text for t in before[retrace:] + tokens[i:j])
        fixed2, note2 = _false_start(fixed)  # a second false start in the same utterance
        note = f"false start removed: '{dropped}'"
        return fixed2, note + ("; " + note2 if note2 else "")
    return tokens, ""
