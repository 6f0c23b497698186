"""Lines said in telegraphic form read as the instructions they stand for: a thing and a place without a verb is put
there ("orange juice on the plate"), several things put on one place are each put ("chicken and fries on the plate"),
the thing left out of a put is the one named or held ("place on the Beta desk"), a food without its article ("put
chicken on the plate"), "go grab", "drop it off", "make it tight with the wrench", "up one more", and places said
one after another are gone to ("Office doorway, then office.")."""
from __future__ import annotations

from nlu.lexicon import Lexicon, Token
from sim2d.catalog import TOOL_USES

_NP = ("DET", "ADJ", "NAME", "NOUN", "FOOD", "OTHER", "ONE", "GENERIC")
_JOINS = ("THEN", "COMMA", "SEQ")
_PLACE = ("ON", "TO", "AT")
# Words a food keeps its own article after (or none): a list of foods, a meal's, a swap's.
_BEFORE_FOOD = ("DET", "ADJ", "NAME", "OTHER", "FOOD", "NUM", "ONE")
_SWAP_KINDS = ("INSTEAD", "NOT", "IS", "MEAL", "V_SWAP", "REPLACE", "BUT")
# A verb said after "go" is the errand ("go grab the block", "go and get the cup"): going there is its own part.
_ERRANDS = ("V_GRASP", "V_PICK", "V_GIVE", "V_PUT", "V_TOOL", "V_RETRIEVE", "V_USE")
_PUTS = ("V_PUT", "V_GRASP", "V_GIVE", "V_MOVE")
# What a tool use leaves the thing, said with "make": "make it tight" is tighten it (the catalog's table).
_RESULTS = {w: u.verb for u in TOOL_USES for w in u.results}
_SO = ("nice", "and", "good", "really", "very", "real", "super", "nice and")  # "make it nice and tight"
_THE, _IT, _PUT, _THEN = Token("DET", "the"), Token("PRONOUN", "it"), Token("V_PUT", "put"), Token("THEN", "then")


def telegraphic(tokens: list[Token], lexicon: Lexicon) -> list[Token]:
    """The tagged words with what telegraphic speech leaves out filled in; as they are when nothing is."""
    if not tokens:
        return tokens
    out = _listed(_bare_foods(tokens))
    out = _one_more(_made_so(_drop_off(_go_and_do(out))))
    out = _places_gone_to(out, lexicon)
    out = _object_left_out(_verbless_puts(out, lexicon))
    return _set_down_once(_each_put(out))


def _listed(tokens: list[Token]) -> list[Token]:
    """'the milk, the cereal(,) and the grapes': a list of things, its commas read as 'and' (not as parts)."""
    out: list[Token] = []
    i = 0
    while i < len(tokens):
        j = i
        groups, joins = 0, []
        while j < len(tokens) and tokens[j].kind in _NP:
            k = j
            while k < len(tokens) and tokens[k].kind in _NP:
                k += 1
            groups += 1
            m = k
            while m < len(tokens) and tokens[m].kind in ("COMMA", "AND"):
                m += 1
            if m == k or m >= len(tokens) or tokens[m].kind not in _NP:
                j = k
                break
            joins.append(tokens[k:m])
            j = m
        kinds = [t.kind for js in joins for t in js]
        if (groups >= 3 and "COMMA" in kinds and kinds[-1] == "AND") or ["COMMA", "AND"] in [[t.kind for t in js] for js in joins]:
            if j + 1 < len(tokens) and tokens[j].kind == "COMMA" and tokens[j + 1].kind in ("ON", "AT", "TO"):
                j += 1  # "the blue block, and the red block, on the desk": the comma after the list too
            part = tokens[i:j]
            out += [Token("AND", "and") if t.kind == "COMMA" else t for n, t in enumerate(part)
                    if not (t.kind == "COMMA" and (n + 1 == len(part) or part[n + 1].kind == "AND"))]
            i = j
        else:
            out.append(tokens[i])
            i += 1
    return out


def _clauses(tokens: list[Token]) -> list[tuple[int, int]]:
    """Where each part of the line starts and ends: between "then", a comma, and an "and" before a verb."""
    spans: list[tuple[int, int]] = []
    start = 0
    for i, t in enumerate(tokens):
        verb_next = i + 1 < len(tokens) and tokens[i + 1].kind.startswith("V_")
        if t.kind in _JOINS or (t.kind == "AND" and verb_next):
            spans.append((start, i))
            start = i + 1
    spans.append((start, len(tokens)))
    return [(s, e) for s, e in spans if e > s]


def _bare_foods(tokens: list[Token]) -> list[Token]:
    """'put chicken on the plate', 'then milk': a food said without its article, as a person learning the language
    or in a hurry says it; a meal's foods and a swap's keep theirs ("meal five is soda and pizza")."""
    if any(t.kind in _SWAP_KINDS for t in tokens) or not any(t.kind == "FOOD" for t in tokens):
        return tokens
    out: list[Token] = []
    for i, t in enumerate(tokens):
        before = tokens[i - 1].kind if i else None
        if t.kind == "FOOD" and before not in _BEFORE_FOOD and (i + 1 == len(tokens) or tokens[i + 1].kind != "NOUN"):
            out.append(_THE)
        out.append(t)
    return out


def _go_and_do(tokens: list[Token]) -> list[Token]:
    """'go grab the red block', 'go and get the cup': the errand is the instruction."""
    out: list[Token] = []
    i = 0
    while i < len(tokens):
        t = tokens[i]
        if t.kind == "V_GO" and t.text in ("go", "come") and (not out or out[-1].kind in (*_JOINS, "AND")):
            j = i + 2 if i + 1 < len(tokens) and tokens[i + 1].kind == "AND" else i + 1
            if j < len(tokens) and tokens[j].kind in _ERRANDS:
                i = j
                continue
        out.append(t)
        i += 1
    return out


def _drop_off(tokens: list[Token]) -> list[Token]:
    """'drop it off', 'drop the letter off at the farm': putting it down (there)."""
    out = list(tokens)
    for s, e in reversed(_clauses(tokens)):
        if out[s].kind != "V_PUT":
            continue
        k = next((j for j in range(s + 1, e) if out[j].kind == "FROM" and out[j].text == "off"), None)
        if k is None or k == s + 1:
            continue
        if k + 1 == e:
            out[k] = Token("DOWN", "down")
        elif out[k + 1].kind in _PLACE:
            del out[k]
    return out


def _made_so(tokens: list[Token]) -> list[Token]:
    """'make it tight with the wrench': the tool use that leaves a thing so, with the thing."""
    for i, t in enumerate(tokens):
        if t.text != "make" or not t.kind.startswith("V_"):
            continue
        j = i + 1
        while j < len(tokens) and (tokens[j].kind in _NP or tokens[j].kind == "PRONOUN"):
            j += 1
        k = j
        while k < len(tokens) and tokens[k].text in _SO:
            k += 1
        said = tokens[k].said or tokens[k].text if k < len(tokens) else ""
        if j > i + 1 and said in _RESULTS:
            verb = Token("V_TOOL", _RESULTS[said], f"make ... {said}")
            return [*tokens[:i], verb, *tokens[i + 1:j], *tokens[k + 1:]]
    return tokens


def _one_more(tokens: list[Token]) -> list[Token]:
    """'up one more', 'right one more square': one more step that way."""
    out: list[Token] = []
    for i, t in enumerate(tokens):
        if "more" in (t.text, t.said) and i > 0 and tokens[i - 1].kind in ("ONE", "NUM"):
            continue
        out.append(t)
    return out


def _verbless_puts(tokens: list[Token], lexicon: Lexicon) -> list[Token]:
    """'orange juice on the plate', '..., the green box on the white table': a part that names things and a place
    they go on, with no verb, is a put."""
    out = list(tokens)
    for s, e in reversed(_clauses(tokens)):
        if any(t.kind.startswith("V_") or t.kind == "PRONOUN" for t in out[s:e]):
            continue
        while s < e and (out[s].kind in ("SKIP", "FILLER", "NO") or out[s].kind.startswith("EDIT")):
            s += 1  # "no, I think the blue block to the Alpha desk"
        k = next((j for j in range(s, e) if out[j].kind not in (*_NP, "AND")), e)
        # "to" only of a thing: "the farm to the bridge" is a route, no put
        into = ("ON", "AT") if k > s and _names_a_place(out[s:k], lexicon) else ("ON", "AT", "TO")
        if k > s and out[s].kind in _NP and k + 1 < e and out[k].kind in into and out[k + 1].kind in _NP:
            out.insert(s, _PUT)
    return out


def _object_left_out(tokens: list[Token]) -> list[Token]:
    """'place on the Beta desk', 'put down on the white table': what is put is what was just named or is held."""
    out: list[Token] = []
    for i, t in enumerate(tokens):
        out.append(t)
        if t.kind != "V_PUT":
            continue
        j = i + 1 + (i + 1 < len(tokens) and tokens[i + 1].kind == "DOWN")
        if j + 1 < len(tokens) and tokens[j].kind in ("ON", "AT") and tokens[j + 1].kind in _NP:
            out.append(_IT)
    return out


def _each_put(tokens: list[Token]) -> list[Token]:
    """'put the chicken and the fries on the plate': each thing put there in turn (the robot holds one at a time)."""
    for s, e in _clauses(tokens):
        while s < e - 1 and tokens[s].kind in ("SKIP", "FILLER"):  # "could you put ...", "um, put ..."
            s += 1
        if tokens[s].kind not in _PUTS:
            continue
        k = next((j for j in range(s + 1, e) if tokens[j].kind not in (*_NP, "AND", "COMMA")), e)  # "A, B and C"
        things = _split_on_and(tokens[s + 1:k])
        if len(things) < 2 or k + 1 >= e or tokens[k].kind not in ("ON", "AT", "TO"):  # "move A and B to the desk"
            continue
        place = tokens[k:e]
        parts = [[tokens[s], *thing, *place] for thing in things]
        joined = [t for n, p in enumerate(parts) for t in ([_THEN] if n else []) + p]
        return [*tokens[:s], *joined, *_each_put(tokens[e:])]
    return tokens


def _set_down_once(tokens: list[Token]) -> list[Token]:
    """'carry it over to the Alpha desk and set it down': setting it down there is the put said before, not another."""
    spans = _clauses(tokens)
    for n in range(len(spans) - 1, 0, -1):
        (s0, e0), (s, e) = spans[n - 1], spans[n]
        put_there = tokens[s0].kind in _PUTS and any(t.kind in _PLACE for t in tokens[s0 + 1:e0])
        down = [t.kind for t in tokens[s:e]] in (["V_PUT", "PRONOUN", "DOWN"], ["V_PUT", "DOWN", "PRONOUN"],
                                                  ["V_PUT", "PRONOUN"])
        if put_there and down:
            tokens = [*tokens[:e0], *tokens[e:]]
    return tokens


def _split_on_and(np: list[Token]) -> list[list[Token]]:
    parts: list[list[Token]] = [[]]
    for t in np:
        if t.kind in ("AND", "COMMA") and parts[-1]:  # "the milk, the cereal and the grapes"; ", and"
            parts.append([])
        elif t.kind in ("AND", "COMMA"):
            continue
        else:
            parts[-1].append(t)
    return parts if all(parts) else [np]


def _places_gone_to(tokens: list[Token], lexicon: Lexicon) -> list[Token]:
    """'Office doorway, then office.': places said alone one after another, a route, each a step of going there (one
    place alone is a correction's part: "the lab")."""
    if any(t.kind.startswith("V_") or t.kind.startswith("EDIT") or t.kind in ("NO", "WAIT") for t in tokens):
        return tokens
    quiet = ("SKIP", "FILLER")  # "..., and then the city, please": a please is no part of the route
    spans = [(s, e) for s, e in _clauses(tokens) if any(t.kind not in quiet for t in tokens[s:e])]
    spans = [(next(k for k in range(s, e) if tokens[k].kind not in quiet), e) for s, e in spans]
    if len(spans) < 2 or not all(all(t.kind in (*_NP, *quiet) for t in tokens[s:e])
                                 and _names_a_place([t for t in tokens[s:e] if t.kind not in quiet], lexicon)
                                 for s, e in spans):
        return tokens
    out = list(tokens)
    for s, _ in reversed(spans):
        out[s:s] = [Token("V_GO", "go"), Token("TO", "to")]
    return out


def _names_a_place(np: list[Token], lexicon: Lexicon) -> bool:
    """The phrase's last word is the kind or name of a place of the world, and of no thing to be moved."""
    word = np[-1].text
    named = [e for e in lexicon.entities if word == e.kind or word in e.synonyms or word in e.names]
    return bool(named) and all(e.sem_type == "location" for e in named)
