"""A step's parts in the order people say them, put in the order the grammar reads: the thing said first ("red
block you put on the Beta desk", "the bolt, you tighten it with the wrench"), a discourse word before its order
word ("so first you ...", "okay so next ..."), a verb without the particle it needs ("you pick the block"), the
arrival the step waits for ("and face north when you get there"), and what is carried along on the way ("go to
the bin with it"). Each part of a line (between commas and "then") is read on its own."""
from __future__ import annotations

from nlu.lexicon import Lexicon
from nlu import words as W

# Said before a step, carrying nothing of it: "so first you ...", "okay so then ...", "um, next ...".
DISCOURSE = ("so", "ok", "okay", "alright", "right", "well", "um", "uh", "erm", "oh", "ah", "now", "and", "yeah",
             "yes", "then so", "and so", "anyway", "basically", "like", "hmm", "and now")
# The arrival a step is to wait for, said after it or before it: it is the order of the steps, no more.
ARRIVALS = ("when you get there", "once you get there", "when you're there", "once you're there", "when there",
            "once there", "when you arrive", "once you arrive", "when you arrive there", "once you arrive there",
            "as soon as you get there", "after you get there", "on arrival", "when you reach it", "once you reach it",
            "when you get to it", "once you've arrived", "when you have arrived", "after you arrive", "when you are there",
            "once you are there", "upon arrival", "when you're at it", "when you get in there", "once you're in there",
            "when you're in there", "once inside", "when inside")  # a bare "there" is step_words.py's
# What the robot carries on its way, said of a going: "go to the fries bin with it", "head over with them".
CARRIED = ("with it", "with them", "with that", "with this", "with those", "with these", "with it in hand",
           "with it in your hand", "holding it", "carrying it", "with them in hand")
# A verb said without the particle its frame needs: "you pick the purple block" is picking it up.
BARE_VERBS = {"pick": ("up",)}
# What a going is said with when its verb is left out: "then into the office", "and over to the lab".
GOING_PREPS = ("into", "over to", "over into", "on to", "back to", "back into", "in to", "out to",
               "down to", "up to", "through", "on into", "across to", "round to", "around to", "along to")
# What is said of a place a thing is put on: "on the workbench where it belongs".
BELONGING = ("where it belongs", "where they belong", "where it goes", "where they go", "where it lives",
             "where they live", "where it was", "where they were", "where it came from", "where it should be",
             "where it sits", "where it's kept", "where it is kept", "where you found it", "where it started",
             "where it used to be", "where it always goes", "where it's supposed to be", "where it ought to be")
# Going on there: "go on to the mountain", "head on over to the lab".
GOING_ON = ("on to", "onto", "on over to", "on up to", "on down to", "on ahead to", "on through to")
# Order words the grammar reads itself at a step's start.
_KNOWN_ORDER = frozenset({"then", "and", "first", "next", "finally", "and then", "now", "lastly", "firstly"})
_PRONOUNS = ("it", "them", "that", "this", "one")
# Said between who does a step and its verb: "the fries you also put on the plate".
_ADVERBS = ("also", "just", "then", "now", "always", "carefully", "gently", "simply", "quickly", "too", "next")
_NP_KINDS = ("DET", "ADJ", "NAME", "NOUN", "FOOD", "OTHER", "ONE", "GENERIC", "NUM")
_SPLIT = ("then", "and then", "and after that", "after that", "and next", "next")


def prefix(words: list[str], phrases: tuple[str, ...]) -> int:
    """How many words the longest of `phrases` that opens `words` has (0: none does)."""
    return max((len(p.split()) for p in phrases if words[: len(p.split())] == p.split()), default=0)


# What a part says is not to be done, beside a step said in the same line ("go to the plate and wait there,
# you don't put it down"): nothing to do, so no step; said alone, a line is a negative (nlu/negatives.py).
NOT_DONE = ("don't", "do not", "dont", "never", "but don't", "and don't", "but do not", "and do not", "but never",
            "and never", "without", "but without", "and without", "no need to", "you don't need to",
            "you do not need to", "you don't have to", "you do not have to")


def in_order(words: list[str], lexicon: Lexicon) -> list[str]:
    """`words` with each part read in the grammar's order (the module's doc), a part that says only what is not
    done left out beside one that says a step; as they are when none needs it."""
    parts = _parts(words, lexicon)
    # only after a step: "Wait, the flibber block." and "don't go there, go here" are no step with what is not done
    first = next((k for k, p in enumerate(parts) if p[1] and not _not_done(p[1])
                  and any(t.kind.startswith("V_") for t in lexicon.tag(" ".join(p[1])))), len(parts))
    kept = [p for k, p in enumerate(parts) if k <= first or not _not_done(p[1])]
    if first < len(parts) and len(kept) < len(parts):
        parts = kept
        while parts and not parts[-1][1]:
            parts = parts[:-1]
        parts[0] = ([], parts[0][1])  # nothing joins the first part to one before it
    return [w for joint, part in parts for w in (*joint, *part)]


# Staying where the step left the robot, said after it ("go to the plate and you wait there"): nothing more to do.
STAYING = ("wait there", "stay there", "wait a bit", "wait a moment", "wait a second", "stay put",
           "hang on there", "stand there", "wait here", "stay here", "just wait", "just wait there", "just stay there",
           "hold on there", "wait for a bit", "wait a little", "stay there a bit", "wait there a bit",
           "wait there for a bit", "stand still", "hang around there", "hang out there", "wait for me there",
           "and wait", "and stay", "stay right there", "wait right there")


def _not_done(part: list[str]) -> bool:
    """'you don't put it down', 'but never let go', 'without dropping it', 'you wait there': what is not to be
    done, or nothing more than staying."""
    bare = part[prefix(part, ("and", "but", "then", "and then")):]
    bare = bare[prefix(bare, W.STEP_SUBJECTS):]
    return bool(part) and (bool(prefix(bare, NOT_DONE)) or " ".join(bare) in STAYING)


def _without_staying(words: list[str]) -> list[str]:
    """'go to the plate and you wait there': the step, without the staying said after it."""
    for i in range(len(words) - 1, 0, -1):
        if words[i] == "and" and _not_done(words[i + 1:]) and " ".join(words[i + 1:]) not in NOT_DONE:
            return words[:i]
    return words


def _parts(words: list[str], lexicon: Lexicon) -> list[tuple[list[str], list[str]]]:
    """The parts of a line, each read in order, with the words that join each to the one before it."""
    out: list[tuple[list[str], list[str]]] = []
    joint: list[str] = []
    part: list[str] = []
    i = 0
    while i <= len(words):
        n = prefix(words[i:], _SPLIT) if i < len(words) and (not part or words[i - 1] == ",") else 0
        bare = part[prefix(part, W.LESSON_STEP_WORDS):]  # "then the blue block, you put it ..."
        later = words[i + 1:]
        if i < len(words) and words[i] == "," and _thing_alone(bare, lexicon) and \
                _fronted([*bare, *later], lexicon, bare=not prefix(later, W.STEP_SUBJECTS)) != [*bare, *later]:
            if prefix(later, W.STEP_SUBJECTS):
                i += 1  # "the blue block, you put it on the desk": the thing said first, before a comma
            else:
                words = [*words[:i], "you", *later]  # "the soda, grab it": as if who does it were said
            continue
        if i == len(words) or words[i] == "," or (n and part):
            out.append((joint, _part(part, lexicon)))
            joint = words[i:i + (n or 1)]
            i += n or 1
            part = []
            continue
        part.append(words[i])
        i += 1
    return out


def _part(words: list[str], lexicon: Lexicon) -> list[str]:
    if not words:
        return words
    lead: list[str] = []
    d = 0
    while (n := prefix(words[d:], DISCOURSE)) and len(words) > d + n:
        d += n
    if d and (prefix(words[d:], W.LESSON_STEP_WORDS) or prefix(words[d:], W.STEP_SUBJECTS) or _verb_at(words[d:], lexicon)):
        words = words[d:]  # "okay so first you ...": the discourse words carry nothing
    while (n := prefix(words, W.LESSON_STEP_WORDS)) and len(words) > n:
        lead, words = [*lead, *words[:n]], words[n:]
    if lead and not set(lead) <= _KNOWN_ORDER:
        lead = ["then"]  # "and after you move south": an order word the grammar has not, as the one it has
    if (n := prefix(words, ARRIVALS)) and len(words) > n:
        words = words[n:]  # "once you get there, face north"
    words = _carried(_fronted(_arrival_after(_without_staying(words), lexicon), lexicon), lexicon)
    if (g := prefix(words, GOING_PREPS)) and _thing_alone(words[g:], lexicon):
        words = ["go", *words]  # "and then into the office": going there
    words = _going_on(_without_belonging(words, lexicon), lexicon)
    n = prefix(words, W.STEP_SUBJECTS) if _verb_at(words[prefix(words, W.STEP_SUBJECTS):], lexicon) else 0
    return [*lead, *words[:n], *_with_particle(words[n:], lexicon)]


def _without_belonging(words: list[str], lexicon: Lexicon) -> list[str]:
    """'put it back on the workbench where it belongs': the place, without what is said of it."""
    for tail in BELONGING:
        n = len(tail.split())
        if len(words) > n + 2 and words[-n:] == tail.split() and \
                lexicon.tag(" ".join(words[-n - 1:-n]))[-1:] and lexicon.tag(words[-n - 1])[-1].kind in ("NOUN", "NAME"):
            return words[:-n]
    return words


def _going_on(words: list[str], lexicon: Lexicon) -> list[str]:
    """'go on to the mountain', 'carry on over to the farm': going on there is going there."""
    for j in range(len(words) - 2):
        n = prefix(words[j + 1:], GOING_ON)
        if n and len(words) > j + n + 1 and [t.kind for t in lexicon.tag(words[j])] == ["V_GO"]:
            return [*words[:j + 1], "to", *_going_on(words[j + 1 + n:], lexicon)]
    return words


def _thing_alone(words: list[str], lexicon: Lexicon) -> bool:
    """Whether `words` only name a thing or a place ("red block", "the office")."""
    tokens = lexicon.tag(" ".join(words)) if words else []
    return bool(tokens) and all(t.kind in _NP_KINDS for t in tokens)


def _verb_at(words: list[str], lexicon: Lexicon) -> bool:
    tokens = lexicon.tag(" ".join(words[:4])) if words else []
    return bool(tokens) and tokens[0].kind.startswith("V_")


def _arrival_after(words: list[str], lexicon: Lexicon) -> list[str]:
    """'face north when you get there': the step, without the arrival it waits for."""
    for a in ARRIVALS:
        n = len(a.split())
        if len(words) > n and words[-n:] == a.split() and _verb_at(words, lexicon):
            return words[:-n]
    return words


def _fronted(words: list[str], lexicon: Lexicon, bare: bool = False) -> list[str]:
    """'red block you put on Beta desk', 'the mallet, you hit the bolt with it', 'the soda, grab it': the thing
    first, then who does it (when `bare`, after a comma, no one need be said) and the verb; said as the verb and
    the rest, the thing where the pronoun that stands for it is, or after the verb when none does."""
    for k in range(1, min(len(words), 7)):
        n = prefix(words[k:], W.STEP_SUBJECTS)
        n += prefix(words[k + n:], _ADVERBS) if n else 0  # "the fries you also put on the plate"
        if not (n or bare and k == len([w for w in words[:k]])) or not _verb_at(words[k + n:], lexicon):
            continue
        thing = [w for w in words[:k] if w != ","]
        if not _thing_alone(thing, lexicon):
            return words
        rest = words[k + n:]
        verb = lexicon.tag(" ".join(rest[:4]))[0].text.split()
        v = len(verb) if rest[:len(verb)] == verb else 1
        after = rest[v:]
        at = next((i for i, w in enumerate(after) if w in _PRONOUNS[:2]), None)
        if at is not None:  # "you hit the bolt with it", "grab it": "it" is the thing said first
            return [*rest[:v], *after[:at], *thing, *after[at + 1:]]
        if bare:
            return words
        return [*rest[:v], *thing, *after]
    return words


def _carried(words: list[str], lexicon: Lexicon) -> list[str]:
    """'go to the fries bin with it': going there, what is held carried along (the robot keeps it)."""
    start = max((i + 1 for i, w in enumerate(words) if w in ("and", "then")), default=0)  # "... and go to X with it"
    tokens = lexicon.tag(" ".join(words[start:start + 3]))
    if not tokens or tokens[0].kind != "V_GO":
        return words
    for c in CARRIED:
        n = len(c.split())
        if len(words) > n + 1 and words[-n:] == c.split():
            return words[:-n]
    return words


def _with_particle(words: list[str], lexicon: Lexicon) -> list[str]:
    """'pick the purple long block': the verb with the particle its frame needs, when none is said after it."""
    if not words or words[0] not in BARE_VERBS or len(words) < 2:
        return words
    particle = BARE_VERBS[words[0]]
    if any(p in words[1:] for p in particle):
        return words
    tokens = lexicon.tag(" ".join(words[1:]))
    if not tokens or tokens[0].kind not in (*_NP_KINDS, "PRONOUN"):
        return words
    return [words[0], *particle, *words[1:]]
