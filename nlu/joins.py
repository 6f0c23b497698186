"""How the parts of a long command are joined, read as a listener reads them:
- a run of joining words with fillers and commas in it ("..., and then, um, bring me ...") is one "then";
- "on" after a join and before "to" ("..., and then on to the bridge") says only that the robot goes on;
- "after" or "afterwards" opening a part before its verb ("go to the kitchen, after go to the office") is "then"
  (an "after" that opens a clause with a subject, "after you take it", orders the other way and is left alone);
- where a thing to fetch is said as a clause after it ("take the blue brick, it's on the Beta table", "grab the
  block which is on the desk") is where it is taken from."""
from __future__ import annotations

from nlu.lexicon import Token

_JOINS = ("COMMA", "AND", "THEN", "SEQ")
_QUIET = ("FILLER", "SKIP")  # fillers and words that fill no slot, said between the joining words
_FILLER_WORDS = ("like", "basically", "y'know", "ya know", "you know", "i guess", "kinda", "sorta", "erm")
_AFTER = ("after", "afterwards", "afterward", "later")
_NP = ("DET", "ADJ", "NAME", "NOUN", "FOOD", "OTHER", "ONE", "GENERIC")
_FETCH = ("V_GRASP", "V_PICK", "V_GIVE", "V_RETRIEVE")
_IT_IS = (("it's",), ("it", "is"), ("its",), ("which", "is"), ("that", "is"), ("that's",), ("which's",),
          ("it", "sits"), ("it's", "sitting"), ("it", "is", "sitting"), ("that", "sits"), ("which", "sits"))
_WHERE = ("ON", "IN", "AT")


def joined(tokens: list[Token]) -> list[Token]:
    return _no_trailing_comma(_where_it_is(_onward(_runs_as_one(_after_as_then(tokens)))))


def _no_trailing_comma(tokens: list[Token]) -> list[Token]:
    """'fetch me the red box, dear': a comma with nothing but words that fill no slot after it ends nothing."""
    end = len(tokens)
    while end and tokens[end - 1].kind in (*_QUIET, "ASIDE"):
        end -= 1
    k = end
    while k and tokens[k - 1].kind == "COMMA":
        k -= 1
    return tokens[:k] + tokens[end:] if k < end and k else tokens


_ONWARD = ("on", "onward", "onwards", "along", "over", "across", "back")


def _onward(tokens: list[Token]) -> list[Token]:
    """'go to the farm and then on to the bridge': 'on' between a join and 'to' says only that the robot goes on."""
    out = list(tokens)
    for i in range(1, len(out) - 1):
        if out[i - 1].kind in _JOINS and out[i].text.lower() in _ONWARD and out[i + 1].kind == "TO":
            out[i] = Token("SKIP", out[i].text, out[i].said)
    return out


def _after_as_then(tokens: list[Token]) -> list[Token]:
    out = list(tokens)
    for i, t in enumerate(out):
        starts = i > 0 and out[i - 1].kind in _JOINS
        if t.kind == "UNKNOWN" and t.text.lower() in _AFTER and starts and i + 1 < len(out) \
                and (out[i + 1].kind.startswith("V_") or out[i + 1].kind == "TO"):
            out[i] = Token("THEN", "then", t.said or t.text)
    return out


def _runs_as_one(tokens: list[Token]) -> list[Token]:
    """'..., and then, um, put it ...': the joining words of a run with a 'then' in it are one 'then'."""
    out: list[Token] = []
    i = 0
    while i < len(tokens):
        if tokens[i].kind not in _JOINS:
            out.append(tokens[i])
            i += 1
            continue
        j = i
        while j < len(tokens) and (tokens[j].kind in (*_JOINS, *_QUIET) or _filler(tokens[j])):
            j += 1
        run = [Token("FILLER", t.text) if _filler(t) else t for t in tokens[i:j]]
        joins = [t for t in run if t.kind in _JOINS]
        then = next((t for t in joins if t.kind == "THEN"), None)
        if then is not None and len(joins) > 1 and j < len(tokens):
            out += [t for t in run if t.kind in _QUIET] + [then]
        else:
            out += run
        i = j
    return out


def _filler(t: Token) -> bool:
    return t.kind == "UNKNOWN" and t.text.lower() in _FILLER_WORDS


def _where_it_is(tokens: list[Token]) -> list[Token]:
    """'take the blue brick, it's on the Beta table': 'take the blue brick from the Beta table'."""
    out = list(tokens)
    i = 0
    while i < len(out):
        n = _it_is_at(out, i)
        if n and i > 0 and out[i + n].kind in _WHERE and _fetched_before(out, i):
            start = i - 1 if out[i - 1].kind == "COMMA" else i
            said = " ".join(t.said or t.text for t in out[i:i + n + 1])
            out[start:i + n + 1] = [Token("FROM", "from", said)]
            i = start + 1
            continue
        i += 1
    return out


def _it_is_at(tokens: list[Token], i: int) -> int:
    words = [t.text.lower() for t in tokens[i:i + 4]]
    n = max((len(w) for w in _IT_IS if tuple(words[:len(w)]) == w), default=0)
    return n if n and i + n + 1 < len(tokens) and tokens[i + n + 1].kind in (*_NP, "DET") else 0


def _fetched_before(tokens: list[Token], i: int) -> bool:
    """A thing to fetch was named just before: the clause's verb fetches, and a thing ends the words before."""
    k = i - 1 if tokens[i - 1].kind == "COMMA" else i
    if k == 0 or tokens[k - 1].kind not in ("NOUN", "FOOD", "NAME", "ONE", "OTHER", "GENERIC"):
        return False
    j = k - 1
    while j >= 0 and tokens[j].kind not in _JOINS and not tokens[j].kind.startswith("V_"):
        j -= 1
    return j >= 0 and tokens[j].kind in _FETCH
