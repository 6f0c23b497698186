"""Words of a step or command read as a listener would: the arm's moves, "him"/"her"/"them" for one thing, "there"
for the place just named, verbs shared or met in an obvious frame ("pop it on the desk": put), several steps
joined by commas, a subject or filler said again in each part ("... and then you go to"), and sounds and
adverbials that carry nothing ("bang bang!", "good and hard", "all the way")."""
from __future__ import annotations

from nlu.arm_words import (
    ARM_DETERMINERS, ARM_EXTENTS, ARM_MOVES, ARM_NOUNS, ARM_VERBS_DOWN, ARM_VERBS_NEUTRAL, ARM_VERBS_UP,
)
from nlu.aside_words import ASIDE
from nlu.context import Context
from nlu.errands import errands
from nlu.joins import joined
from nlu.lexicon import Lexicon, Token, split_words
from nlu.step_forms import lesson_words, plain_step, prefix
from nlu.telegraphic import telegraphic
from sim2d.catalog import TOOL_USES

# Words that only make a height higher: "really high", "super high".
_INTENSIFIERS = ("really", "very", "super", "real", "way")
# "him"/"her" said of a thing (in many languages every noun has a gender): "it".
_THING_PRONOUNS = ("him", "her", "he", "she")
# Words between a verb and its place that say only how or how far: "go all the way to", "pop it over on".
_ON_THE_WAY = ("all the way", "back out", "back over", "back", "out", "over", "right back", "straight", "way",
               "on over", "on back", "right on over")
_PREPOSITIONS = ("to", "on", "onto", "in", "into", "at", "down", "up", "inside", "over to", "on to", "in to")
# What follows a step and tells only how it is done or why: "so I can see it", "good and hard".
_PURPOSE = ("so that", "so")
# (Those nlu/asides.py finds by their place, "nice and gentle", stay for it.) "hard" alone is no misspelt "hand".
_MANNER = ("good and hard", "nice and hard", "really hard", "real hard", "hard", "good and proper", "real good",
           "nice and firm")
# Said of a thing to be worked on with a tool: "give the bolt a good hit".
_HOW_MUCH = ("good", "quick", "little", "hard", "proper", "big", "nice", "firm", "gentle", "solid", "few", "couple")
_TOOL_VERBS = tuple(v for use in TOOL_USES for v in use.verbs if " " not in v)
_SOUNDS = (*_TOOL_VERBS, "boom", "pow", "bam", "wham", "clang", "crash", "yay", "woo", "there")
# Keeping hold of what is held is nothing to do: "hold it there", "keep holding it".
_HOLD = (("hold", "it", "there"), ("hold", "it"), ("keep", "holding", "it"), ("keep", "hold", "of", "it"),
         ("hold", "on", "to", "it"), ("keep", "it", "there"), ("hold", "them", "there"), ("hold", "them"),
         # staying where it went is nothing more to do either: "go to the desk and wait there"; nor is touching nothing
         ("wait", "there"), ("stay", "there"), ("wait", "for", "me", "there"), ("stay", "put"), ("wait", "here"),
         ("stay", "here"), ("don't", "touch", "anything"), ("do", "not", "touch", "anything"), ("dont", "touch", "anything"),
         ("don't", "touch", "a", "thing"), ("don't", "do", "anything", "else"), ("touch", "nothing"))
# Order words inside a line, said as "then": "go to the lab and at the end you go to the door".
_LATER = ("at the end", "in the end", "at last", "after that", "afterwards", "after this", "and after that",
          "and at the end", "and in the end", "and finally", "finally", "lastly", "next")
_JOINS = ("and", "then", ",", "and then")
_SUBJECTS = ("you", "we", "you will", "you would", "you just", "you then")  # "we would like ...": a lead-in
_BEFORE_SUBJECT = ("please", "now", "so", "ok", "okay", "no", "right", "well", "then", "just", "oh")
_PLACE_PREPS = ("ON", "TO", "AT")
_NP_KINDS = ("DET", "ADJ", "NAME", "NOUN", "FOOD", "OTHER", "ONE", "GENERIC", "PRONOUN")


def step_text(text: str, lexicon: Lexicon, ctx: Context) -> tuple[str, list[str]]:
    """`text` after plain_step, with the words above read as they are meant, and the words left out as filling
    no slot (`:why` lists them)."""
    said = plain_step(text, lexicon, ctx)
    words = lesson_words(said)
    if not words:
        return said, []
    dropped: list[str] = []
    out = _manner(_pronouns(_arm(words), lexicon), dropped)
    out = _sounds_first(_later_as_then(_hold_dropped(_on_the_way(out, dropped, frozenset(lexicon.taught)), dropped)),
                        dropped)
    out = _subjects_dropped(_give_a_hit(out, dropped), lexicon, dropped)
    if out == [w for w in split_words(said)]:
        return said, []
    return " ".join(out).replace(" ,", ","), dropped


def _arm(words: list[str]) -> list[str]:
    """'lift your arm up high', 'put the arm down', 'arm up': the lexicon's 'raise arm' or 'lower arm'."""
    out: list[str] = []
    i = 0
    while i < len(words):
        move, n = _arm_at(words, i)
        if not move:
            move, n = _held_up_at(words, i)
        if move:
            out += move.split()
            i += n
        else:
            out.append(words[i])
            i += 1
    return out


def _arm_at(words: list[str], i: int) -> tuple[str, int]:
    """The arm move said at words[i] and how many words it takes; ("", 0) when none is."""
    w = words[i]
    verb = w if w in (*ARM_VERBS_UP, *ARM_VERBS_DOWN, *ARM_VERBS_NEUTRAL) else None
    j = i + 1 if verb else i
    particle = words[j] if verb and j < len(words) and words[j] in ("up", "down") else None
    j += 1 if particle else 0
    j += 1 if j < len(words) and words[j] in ARM_DETERMINERS else 0
    n = prefix(words[j:], ARM_NOUNS)
    if not n:
        return "", 0
    j += n
    extent = prefix(words[j:], ARM_EXTENTS)
    said = words[j:j + extent]
    up = particle == "up" or "up" in said or "high" in said or "higher" in said
    down = particle == "down" or "down" in said
    if up == down:
        up, down = (verb in ARM_VERBS_UP and not down), (verb in ARM_VERBS_DOWN and not up)
    if up == down or (verb is None and not said):
        return "", 0
    return ("raise arm" if up else "lower arm"), j + extent - i


def _held_up_at(words: list[str], i: int) -> tuple[str, int]:
    """'hold it up really high with your arm', 'lift it up in the air': the arm raised with the thing in hand (a
    height or the arm must be said: "lift it up" alone is picking it up)."""
    if words[i] not in (*ARM_VERBS_UP, "hold") or words[i + 1:i + 3] not in (["it", "up"], ["them", "up"]):
        return "", 0
    j = i + 3
    while j < len(words) and words[j] in _INTENSIFIERS:
        j += 1
    extent = prefix(words[j:], ARM_EXTENTS)
    j += extent
    arm = words[j:j + 1] == ["with"] and (n := prefix(words[j + 2:], ARM_NOUNS)) and words[j + 1] in ARM_DETERMINERS
    j += 2 + n if arm else 0
    return ("raise arm", j - i) if extent or arm else ("", 0)


def _pronouns(words: list[str], lexicon: Lexicon) -> list[str]:
    """'put him on the desk': a thing's 'him' or 'her' is 'it' (not 'her cup': a possessive before a noun)."""
    out = list(words)
    for i, w in enumerate(words):
        if w in _THING_PRONOUNS and i > 0:
            after = lexicon.tag(words[i + 1]) if i + 1 < len(words) and words[i + 1] != "," else []
            if not after or after[0].kind not in ("NOUN", "FOOD", "ADJ", "NAME"):
                out[i] = "it"
    return out


def _manner(words: list[str], dropped: list[str]) -> list[str]:
    """'..., good and hard', '... so I can see it': a step's manner or purpose said after it."""
    out: list[str] = []
    i = 0
    while i < len(words):
        n = prefix(words[i:], _MANNER)
        if n and i > 0 and (i + n == len(words) or words[i + n] in _JOINS or words[i - 1] == ","):
            dropped.append(" ".join(words[i:i + n]))
            i += n
            continue
        n = prefix(words[i:], _PURPOSE)
        if n and i > 0 and len(words) > i + n and words[i + n] in ("i", "we", "you", "it", "they", "everyone"):
            end = next((k for k in range(i + n, len(words)) if words[k] in _JOINS), len(words))
            dropped.append(" ".join(words[i:end]))
            i = end
            continue
        out.append(words[i])
        i += 1
    while out and out[-1] in (",", "and"):
        out.pop()
    return out


def _on_the_way(words: list[str], dropped: list[str], taught: frozenset[str] = frozenset()) -> list[str]:
    """'go all the way to the door', 'pop it over on the desk', 'put it back down on the bench'; but a verb taught
    with such a word keeps it ("pop over to the chair")."""
    out: list[str] = []
    i = 0
    while i < len(words):
        n = 0
        while (more := prefix(words[i + n:], _ON_THE_WAY)):  # "all the way over to"
            n += more
        named = any(" ".join(words[j:i + n]) in taught for j in range(max(0, i - 3), i))
        if n and i > 0 and prefix(words[i + n:], _PREPOSITIONS) and words[i - 1] != "back" and not named:
            dropped.append(" ".join(words[i:i + n]))
            i += n
            continue
        out.append(words[i])
        i += 1
    return out


def _hold_dropped(words: list[str], dropped: list[str]) -> list[str]:
    """'grab the block and hold it there': keeping hold is nothing more to do (said alone, it stays)."""
    out = list(words)
    for i in range(len(words) - 1, 0, -1):
        n = max((len(h) for h in _HOLD if tuple(out[i:i + len(h)]) == h), default=0)
        if n and out[i - 1] in _JOINS and (i + n == len(out) or out[i + n] in _JOINS):
            start = i - 1
            while start > 0 and out[start - 1] in _JOINS:
                start -= 1
            dropped.append(" ".join(out[i:i + n]))
            out = out[:start] + out[i + n:]
    return out


def _later_as_then(words: list[str]) -> list[str]:
    """'... and at the end you go to the door': an order word inside a line joins its parts as 'then'."""
    out: list[str] = []
    i = 0
    while i < len(words):
        n = prefix(words[i:], _LATER)
        if n and len(words) > i + n:
            out = [*out, "then"] if out and out[-1:] != ["then"] else out
            i += n
            while i < len(words) and words[i] == ",":
                i += 1
            continue
        out.append(words[i])
        i += 1
    return out


def _sounds_first(words: list[str], dropped: list[str]) -> list[str]:
    """'bang bang, hit the bolt': the sound of the work said before it."""
    cut = words.index(",") if "," in words else 0
    if cut and all(w in _SOUNDS for w in words[:cut]) and len(words) > cut + 1:
        dropped.append(" ".join(words[:cut]))
        return words[cut + 1:]
    return words


def _give_a_hit(words: list[str], dropped: list[str]) -> list[str]:
    """'give the bolt a good hit': how much of a hit is said of no slot."""
    out = list(words)
    i = 0
    while i < len(out):
        if out[i] in ("a", "another", "it") and i + 1 < len(out):
            j = i + 1
            while j < len(out) and out[j] in (*_HOW_MUCH, "and", "really", "very"):
                j += 1
            if j > i + 1 and j < len(out) and out[j] in _TOOL_VERBS:
                dropped.append(" ".join(out[i + 1:j]))
                out = out[:i + 1] + out[j:]
        i += 1
    return out


def _subjects_dropped(words: list[str], lexicon: Lexicon, dropped: list[str]) -> list[str]:
    """'... and you put it on the desk', '..., then you go to the farm': the subject said again in a part."""
    out: list[str] = []
    i = 0
    while i < len(words):
        lead = 1 if words[i] in ("there", "here") else 0  # "and there you go to the table" ("there you go": none)
        n = prefix(words[i + lead:], _SUBJECTS)
        n = n + lead if n else 0
        opens = not out or out[-1] in _JOINS or out[-1] in _BEFORE_SUBJECT  # "no, please you put the fries ..."
        marker = words[i + n:i + n + 2] in (["know", "what"], ["see", "what"])  # "you know what, ...": no subject
        if n and opens and not marker and i + n + lead < len(words) and _verb_at(words[i + n:], lexicon):
            dropped.append(" ".join(words[i:i + n]))
            i += n
            continue
        out.append(words[i])
        i += 1
    return out


def _verb_at(words: list[str], lexicon: Lexicon) -> bool:
    tokens = lexicon.tag(" ".join(words[:4]))
    return bool(tokens) and (tokens[0].kind.startswith("V_") or tokens[0].kind == "UNKNOWN")


def step_tokens(text: str, lexicon: Lexicon, ctx: Context) -> list[Token]:
    """The tagged words of a step or command, its parts joined and its verbs and places filled in as meant."""
    said, dropped = step_text(text, lexicon, ctx)
    tokens = errands(joined(_commas_as_joins(_unknown_verb_as_put(telegraphic(lexicon.tag(said), lexicon)))))
    # what was left out is kept as asides: skipped before parsing, and listed by `:why`
    last = ctx.discourse.latest("location")  # "... and place it there as well": the place said last before
    before = lexicon.tag(last.label.removeprefix("the ")) if last is not None and last.label else []
    return [*_there_as_the_place(_verbs_shared(tokens), before), *(Token(ASIDE, d) for d in dropped)]


def _clause_starts(tokens: list[Token]) -> list[int]:
    """Where each part of a line starts: the line's start, and after each joining word or comma."""
    starts = [0]
    for i, t in enumerate(tokens):
        if t.kind in ("AND", "THEN", "COMMA", "SEQ") and i + 1 < len(tokens) \
                and tokens[i + 1].kind not in ("AND", "THEN", "COMMA", "SEQ"):
            starts.append(i + 1)
    return starts


def _unknown_verb_as_put(tokens: list[Token]) -> list[Token]:
    """'pop it on the desk', 'chuck the box in the bin': an unknown verb before a thing and a place it goes
    on or in is 'put', and the robot says so ("I took 'pop' as 'put'")."""
    out = list(tokens)
    for s in _clause_starts(tokens) if tokens else ():
        if out[s].kind != "UNKNOWN" or s + 2 >= len(out):
            continue
        j = s + 1
        while j < len(out) and out[j].kind in (*_NP_KINDS, "DOWN", "UP", "SKIP"):
            j += 1
        while j < len(out) and out[j].text == "them":  # read as the things or the thing named (nlu/plural.py)
            j += 1
        np_said = any(out[k].kind in _NP_KINDS or out[k].text == "them" for k in range(s + 1, j))
        if np_said and j + 1 < len(out) and out[j].kind in ("ON", "TO") and out[j].text != "to" \
                and out[j + 1].kind in _NP_KINDS:
            out[s] = Token("V_PUT", "put", out[s].said or out[s].text)
    return out


def _commas_as_joins(tokens: list[Token]) -> list[Token]:
    """'pick up the saw, cut the plank with it, then ...': a comma before a verb, or in a list that ends with
    'and' or 'then' ('the exit sign, the cone, then the plant'), joins two parts."""
    out: list[Token] = []
    for i, t in enumerate(tokens):
        later = any(x.kind in ("AND", "THEN") for x in tokens[i + 1:])
        # past the words that fill no slot: "..., also put the cereal on it", "..., please grab the box"
        after = next((x for x in tokens[i + 1:] if x.kind not in ("SKIP", "FILLER")), None)
        if t.kind == "COMMA" and out and after is not None and any(x.kind.startswith("V_") for x in out) \
                and (after.kind.startswith("V_") or (later and after.kind in _NP_KINDS)):
            out.append(Token("THEN", "then"))
            continue
        out.append(t)
    return out


def _verbs_shared(tokens: list[Token]) -> list[Token]:
    """'put the red block on the shelf and the blue block on the table': a part with a thing and a place but no
    verb takes the verb of the part before it."""
    out = list(tokens)
    starts = _clause_starts(out) if out else []
    for n in range(1, len(starts)):
        s = starts[n]
        j = s
        while j < len(out) and out[j].kind in _NP_KINDS and out[j].kind != "PRONOUN":
            j += 1
        if j == s or j + 1 >= len(out) or out[j].kind not in _PLACE_PREPS or out[j + 1].kind not in _NP_KINDS:
            continue
        verb = [t for t in out[starts[n - 1]:s] if t.kind.startswith("V_")][:1]
        if verb and verb[0].kind in ("V_PUT", "V_GIVE", "V_MOVE", "V_GRASP"):
            # after a bare comma the part is a step of its own: "..., the green box on the white table"
            joined = [Token("THEN", "then")] if out[s - 1].kind == "COMMA" else []
            out = out[:s - len(joined)] + joined + verb + out[s:]
            starts = [*starts[:n + 1], *(k + 1 for k in starts[n + 1:])]
    return out


def _there_as_the_place(tokens: list[Token], before: list[Token]) -> list[Token]:
    """'go to the desk and put it down there': 'there' is the place the line named last, or when it names none,
    the place named last before it (`before`: its words)."""
    out: list[Token] = []
    place: list[Token] = [Token("DET", "the"), *before] if before else []
    for i, t in enumerate(tokens):
        if t.text == "there" and t.kind == "UNKNOWN" and place and any(x.kind == "V_PUT" for x in out):
            out += [Token("ON", "on"), *place]
            continue
        out.append(t)
        if t.kind in _PLACE_PREPS:
            k = i + 1
            while k < len(tokens) and tokens[k].kind in _NP_KINDS and tokens[k].kind != "PRONOUN":
                k += 1
            place = list(tokens[i + 1:k]) or place
    return out


def them_as_it(tokens: list[Token], ctx: Context) -> list[Token]:
    """'pick up the pliers and put them down', 'pick up the grapes' ... 'now put them on the plate': 'them' left
    after the things named in the line were spread (nlu/plural.py) is the one thing named before, or the thing
    the conversation named last; with nothing named at all it stays, and the robot asks."""
    if not any(t.text == "them" and t.kind == "UNKNOWN" for t in tokens):
        return tokens
    k = next(i for i, t in enumerate(tokens) if t.text == "them" and t.kind == "UNKNOWN")
    named = any(t.kind in ("NOUN", "FOOD") for t in tokens[:k])
    if not named and ctx.discourse.latest("object") is None:
        return tokens
    return [Token("PRONOUN", "it") if t.text == "them" and t.kind == "UNKNOWN" else t for t in tokens]
