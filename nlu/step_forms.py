"""Steps in people's shapes read as the instructions they are: "you pick up the block", "step 2, ...", "the grapes
go on the plate", "with the wrench you turn the bolt", "... , thanks"; and a taught verb used in another form than
it was taught ("tidy up" for "tidy", "go hiking" for "hike"). The words are nlu/words.py's tables."""
from __future__ import annotations

import re

from nlu import words as W
from nlu.split_names import said_around
from nlu.colloquial_words import base_of
from nlu.casual_words import CHAT_TO, CHAT_TO_BEFORE
from nlu.context import Context
from nlu.step_orders import in_order
from sim2d.catalog import ONES
from nlu.lexicon import SKIPPED_KINDS, Lexicon, getAllLemmas, split_words
from nlu.phrase_prefix import opening_length

_SENTENCE_END = re.compile(r"[.!?]+(?=\s|$)|[:;\u2014]| - ")
_ORDER = tuple(sorted(W.LESSON_STEP_WORDS, key=len, reverse=True))
_DETS = ("the", "a", "an", "this", "that", "these", "those", "my", "your")
_NUMBER_WORDS = (*ONES[1:11], *(str(n) for n in range(1, 11)), *W.ORDINALS)  # "step two", "step 2", "step second"


def prefix(words: list[str], phrases: tuple[str, ...]) -> int:
    """How many words the longest of `phrases` that opens `words` has (0: none does); the tables indexed once."""
    return opening_length(words, phrases)


def lesson_words(text: str) -> list[str]:
    """The words of a line, a sentence's end and a colon read as commas, casual spellings written out."""
    words = split_words(_SENTENCE_END.sub(",", text))
    return [x for i, w in enumerate(words) for x in _spelt_out(w, words[i + 1] if i + 1 < len(words) else "")]


def _spelt_out(word: str, after: str) -> list[str]:
    """A casual or chat spelling written out; "2" is "to" before an article ("go 2 the lab"), "ur" is "you're"
    before an -ing form ("so ur looking down the hall")."""
    if word in CHAT_TO and after in CHAT_TO_BEFORE:
        return ["to"]
    if word == "ur" and (after.endswith("ing") or after in ("gonna", "gunna", "wanna", "gotta")):  # "ur gonna grab it"
        return ["you're"]
    return W.CASUAL_FORMS.get(word, word).split()


def base_verb(word: str) -> str:
    """The verb an -ing form is of ("scouting" -> "scout"); the word itself when it is none."""
    if not word.endswith("ing") or len(word) < 5:
        return word
    lemmas = getAllLemmas(word).get("VERB", ())
    return lemmas[0] if lemmas else base_of(word) or _spelt_base(word)  # "yeeting", which English has not


def _spelt_base(word: str) -> str:
    """The verb of an -ing form by its spelling alone ("prepping" -> "prep", "vibing" -> "vibe", "zooming" ->
    "zoom"): a doubled consonant is one, and a consonant, vowel, consonant before "ing" had an "e"."""
    stem = word[:-3]
    if len(stem) >= 3 and stem[-1] == stem[-2] and stem[-1] not in "aeiouls":
        return stem[:-1]
    if len(stem) >= 2 and stem[-1] in "bcdgkmprtvz" and stem[-2] in "aiou" and stem[-3:-2] not in ("", "a", "e", "i", "o", "u"):
        return stem + "e" if len(stem) <= 3 else stem
    return stem


def base_name(words: list[str]) -> list[str]:
    """A lesson's name said with an -ing form ("patrolling", "do the tidying", "checking the desks"): as a verb."""
    n = prefix(words, W.GERUND_FRAMES)
    if n and len(words) > n and words[n].endswith("ing") and base_verb(words[n]) != words[n] \
            and not _names_a_noun(words[n:]):
        return [base_verb(words[n]), *words[n + 1:]]
    return [base_verb(words[0]), *words[1:]] if words else words


def _names_a_noun(words: list[str]) -> bool:
    """'the evening round', 'the morning walk', 'the building tour': an -ing word English has as a noun, said
    before another noun, is that noun's modifier, no verb ("evening" is not "even")."""
    return len(words) > 1 and "NOUN" in getAllLemmas(words[0]) and words[1] not in W.PARTICLES \
        and words[1].isalpha() and "NOUN" in getAllLemmas(words[1])


def _is_verb(words: list[str], lexicon: Lexicon) -> bool:
    tokens = lexicon.tag(" ".join(words[:4])) if words else []
    return bool(tokens) and tokens[0].kind.startswith("V_")


def _without_tails(words: list[str], lexicon: Lexicon) -> list[str]:
    """'..., thanks', '..., bang!', '... , okay?': what follows the step and carries nothing is left out. Only
    after an instruction ("Well, thank you." is thanks), and only what the lexicon would not skip by itself
    (a skipped "please" stays, so :why still lists it)."""
    if not any(t.kind.startswith("V_") for t in lexicon.tag(" ".join(w for w in words if w != ","))):
        return words
    while True:
        while words and words[-1] in (",", "and"):
            words = words[:-1]
        cut = max((i for i, w in enumerate(words) if w == ","), default=-1)
        tail = " ".join(words[cut + 1:])
        if cut > 0 and (tail in W.STEP_TAILS or echoes_the_tool_verb(words[:cut], tail, lexicon)) \
                and not _skipped_anyway(tail, lexicon):
            words = words[:cut]
            continue
        n = next((len(t.split()) for t in W.STEP_TAILS_BARE if words[-len(t.split()):] == t.split()), 0)
        if n and len(words) > n + 1 and not _skipped_anyway(" ".join(words[-n:]), lexicon):
            words = words[:-n]
            continue
        return words


def echoes_the_tool_verb(step: list[str], tail: str, lexicon: Lexicon) -> bool:
    """'hit the bolt, bang!': a verb of the step's tool use said again alone, as the sound of it."""
    said = lexicon.tag(tail)
    return len(said) == 1 and said[0].kind == "V_TOOL" and any(t.kind == "V_TOOL" for t in lexicon.tag(" ".join(step)))


def _skipped_anyway(tail: str, lexicon: Lexicon) -> bool:
    return all(t.kind in SKIPPED_KINDS for t in lexicon.tag(tail))


def _without_numbering(words: list[str]) -> list[str]:
    """'step one, ...', 'step 2: ...', 'the first step is to ...'."""
    n = prefix(words, W.STEP_NUMBERING)
    if n == 1 and words[0] == "step":
        n = 2 if len(words) > 2 and words[1] in _NUMBER_WORDS else 0
    if not n:
        return words
    words = words[n:]
    while words and words[0] in (",", "is", "to"):
        words = words[1:]
    return words


def _plain(rest: list[str], lexicon: Lexicon, ctx: Context) -> list[str]:
    """The step after its order words, as an instruction."""
    n = prefix(rest, W.STEP_BY)
    if n and len(rest) > n:  # "finish by putting it on the desk"
        return [base_verb(rest[n]), *rest[n + 1:]]
    n = prefix(rest, W.STEP_ENDS_AT)
    if n and len(rest) > n:  # "end at the door"
        return ["go", "to", *rest[n:]]
    if rest[:1] in (["with"], ["using"]):  # "with the wrench (,) you turn the bolt"
        for j in range(2, len(rest)):
            later = rest[j + 1:] if rest[j] == "," else rest[j:]
            if rest[j] == "," or prefix(later, W.STEP_SUBJECTS) or _is_verb(later, lexicon):
                return [*_plain(later, lexicon, ctx), "with", *rest[1:j]]
        return rest
    n = prefix(rest, W.STEP_SUBJECTS)
    if n and _is_verb(rest[n:], lexicon):  # "you pick up the block", "we go to the lab"
        return rest[n:]
    return _placing(rest, ctx)


def _placing(rest: list[str], ctx: Context) -> list[str]:
    """'the grapes go on the plate' (and, in a lesson, 'the peaches on the plate'): the thing is put there."""
    if rest[:1] and rest[0] not in _DETS:
        return rest
    for i in range(2, min(len(rest), 7)):
        n = prefix(rest[i:], W.STEP_PLACINGS)
        m = prefix(rest[i + n:], W.STEP_PLACE_WORDS)
        if m and (n or not any(w in rest[:i] for w in (",", "and", "not"))):
            where = rest[i + n + m:]
            return ["put", *rest[:i], "on", *where] if where else rest
    return rest


def plain_step(text: str, lexicon: Lexicon, ctx: Context) -> str:
    """`text` as an instruction, when it is a step said in one of people's other shapes; else `text` as it is."""
    words = lesson_words(text)
    if not words:
        return text
    words = in_order(_without_numbering(_without_tails(words, lexicon)), lexicon)
    lead: list[str] = []
    while (n := prefix(words, _ORDER)) and len(words) > n:
        lead, words = [*lead, *words[:n]], words[n:]
        while words and words[0] == ",":
            words = words[1:]
    out = [*lead, *_plain(words, lexicon, ctx)] if words else lead
    out = as_taught(out, lexicon)
    if [w for w in out if w != ","] == [w for w in split_words(text) if w != ","]:
        return text  # nothing read otherwise (a sentence's end read as a comma is no change)
    return " ".join(out).replace(" ,", ",")


def as_taught(words: list[str], lexicon: Lexicon) -> list[str]:
    """A taught verb said in another form than it was taught: its -ing form ("go hiking"), with a particle it was
    taught without ("tidy up the desk" for "tidy"), or without the one it was taught with ("chill" for "chill out")."""
    phrases = [p.split() for p in lexicon.taught]
    if not phrases or not words:
        return words
    s = next((i for i, w in enumerate(words) if w not in ("now", "then", "and", "please", "just", ",", "ok", "okay",
                                                            "so", "next", "first", "finally")), len(words))
    head, w = words[:s], words[s:]
    n = prefix(w, W.GERUND_FRAMES)
    if n and len(w) > n and w[n].endswith("ing") and any(p[0] == base_verb(w[n]) for p in phrases):
        w = [base_verb(w[n]), *w[n + 1:]]
    elif w and any(p[0] == base_verb(w[0]) for p in phrases):
        w = [base_verb(w[0]), *w[1:]]
    if not w or any(w[: len(p)] == p and (len(p) > 1 or not _particle(w[1:2])) for p in phrases):
        return [*head, *w]
    around = said_around(w, lexicon)  # "put the green crate to sleep" for "put to sleep"
    if around is not None:
        return [*head, *around]
    light = _light_use(w, phrases)
    if light is not None:
        return [*head, *light]
    for p in phrases:
        if p[0] != w[0] or (len(p) > 1 and (len(p) > 2 or p[1] not in W.PARTICLES)):
            continue
        if len(p) == 1 and _particle(w[1:2]):  # "tidy up the desk" for "tidy"
            return [*head, *p, *w[2:]]
        if len(p) == 2 and w[1:2] != p[1:] and not _built_in_verb(w[0], lexicon):  # "chill" for "chill out"
            return [*head, *p, *w[1:]]
    return [*head, *w]


def _built_in_verb(word: str, lexicon: Lexicon) -> bool:
    """A verb of the robot's own: said without the particle a lesson's name has ("put" for "put away"), it is
    still its own verb."""
    kind = lexicon.phrases.get((word,), "")
    return kind.startswith("V_") and kind != W.TAUGHT_KIND


def _light_use(words: list[str], phrases: list[list[str]]) -> list[str] | None:
    """A lesson named with a light verb used with another article or none, or for someone: "do dogleg", "do the
    dogleg" and "make me a fruit plate" for "do a dogleg", "make a fruit plate"; None when it is no such use."""
    for p in phrases:
        n = prefix(p, W.LIGHT_VERBS)
        if not n or words[:n] != p[:n] or len(p) == n:
            continue
        rest = words[n:]
        rest = rest[1:] if rest[:1] and rest[0] in W.LIGHT_FOR else rest
        rest = rest[1:] if rest[:1] and rest[0] in W.LIGHT_ARTICLES else rest
        core = p[n + 1:] if p[n] in W.LIGHT_ARTICLES else p[n:]
        if core and rest[: len(core)] == core:
            return [*p, *rest[len(core):]]
    return None


def _particle(words: list[str]) -> bool:
    """A particle that introduces no thing ("up", "out", "away"; not "on the lake", "off the desk")."""
    return bool(words) and words[0] in W.PARTICLES and W.FUNCTION_WORDS.get(words[0]) in ("UP", "DOWN", None)
