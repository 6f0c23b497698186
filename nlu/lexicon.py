"""The lexicon: the robot's fixed words plus the names, kinds and descriptors of the world's things."""
from __future__ import annotations

import re
from dataclasses import dataclass
from functools import cache, lru_cache

from rapidfuzz import process
from rapidfuzz.distance import OSA

from nlu import words as W
from nlu.request_leads import expanded
from nlu.arm_words import ARM_KIND, ARM_MOVES
from nlu.aside_words import ASIDE, ASIDE_PHRASES
from nlu.colloquial_words import COLLOQUIAL_FORMS
from nlu.decimals import FRACTION_WORDS, is_number, with_decimal_points
from nlu.numbers import NUMBER_WORDS, as_digits
from nlu.taught import TaughtVerb


@dataclass(frozen=True)
class Entity:
    """A thing in the world as language sees it, given by the session (nlu never imports sim2d)."""

    symbol: str  # "beta_desk"
    kind: str  # "desk"
    sem_type: str  # "location" or "object"
    names: tuple[str, ...] = ()  # proper-name words: ("beta",)
    descriptors: tuple[str, ...] = ()  # colour, shape, size words: ("red", "cube")
    label: str = ""  # how the robot says it: "the Beta desk"
    parts: tuple[str, ...] = ()  # a meal's foods, as symbols
    affords: tuple[str, ...] = ()  # a tool's uses as actions, its usual one first: ("hitWith",)
    synonyms: tuple[str, ...] = ()  # other nouns people use for its kind, from the world file: ("table",)


@dataclass(frozen=True)
class Token:
    """A word (or fixed phrase) of the utterance, tagged with its terminal."""

    kind: str  # terminal name in grammar.lark, or "UNKNOWN"
    text: str
    said: str = ""  # as typed, when it was read as something else: a misspelling, a number in words


# Words of any script, so an unknown word is named as typed ("désk"); commas kept because they mark where a
# spoken repair starts.
_WORD = re.compile(r"\d+(?:\.\d+)?|[^\W\d_]+(?:'[^\W_]+)?|,")  # digits stand apart: "50cm" is 50 cm, "7up" 7 up; "2.5" is one number

# The kinds of token a name of the world's several words can be: taken whole before the robot's own words.
_WHOLE_KINDS = ("NAME", "NOUN", "FOOD")

# Kinds of a compass word: one is never taken for an English word typed ("easy", "mouth").
_HEADING_KINDS = ("DIRECTION", "COMPASS")

# Kinds of token that belong to no instruction: skipped before parsing (and shown by `:why`).
SKIPPED_KINDS = ("SKIP", "FILLER", ASIDE)


def split_words(text: str) -> list[str]:
    """Lower-case words; commas kept because they mark where a spoken repair starts."""
    return [w.lower() for w in typed_words(text)]


def typed_words(text: str) -> list[str]:
    """The words as typed, capitals and all, so an unknown one is named exactly ("Schreibtisch")."""
    return expanded(_WORD.findall(with_decimal_points(text.replace("\u2019", "'").replace("\u2018", "'"))))


@lru_cache(maxsize=1 << 16)  # bounded: a world's names, and a hostile world file's, are keys too
def _key(phrase: str) -> tuple[str, ...]:
    """A phrase's words as a lexicon's key: split once a process (each lexicon adds thousands of phrases, most
    of them the robot's own, which `split_words` takes apart the same way every time)."""
    return tuple(split_words(phrase))


@cache
def _robots_words(motion: bool) -> dict[tuple[str, ...], str]:
    """The robot's fixed words and their kinds, the first a lexicon holds, gathered once a process by the
    lexicon's own `_add_robots_words` (each lexicon copies them: this dict is never changed)."""
    empty = Lexicon.__new__(Lexicon)
    empty.phrases = {}
    empty._add_robots_words(motion)
    return empty.phrases


def getAllLemmas(word: str) -> dict[str, tuple[str, ...]]:
    """lemminflect's lemmas of a word, imported when first needed: its tables take 0.15 s to load, and most
    sessions start without an unknown word."""
    from lemminflect import getAllLemmas as lemmas

    return lemmas(word)


def is_verb(word: str) -> bool:
    """Whether an English word is a verb in its base form, as an imperative starts ("dance"), and not also an
    adjective or adverb ("wrong", "about"); lemminflect's lexicon knows."""
    lemmas = getAllLemmas(word)
    return word in lemmas.get("VERB", ()) and not ({"ADJ", "ADV"} & set(lemmas))


def known_english(word: str) -> bool:
    return bool(getAllLemmas(word))


def _base_forms(word: str) -> list[str]:
    """'heading' -> 'head', 'desks' -> 'desk': the lemmas of a plural or of a verb's -ing form ("would you mind
    heading over ..."); not of a past tense, which tells of something done ("oops, dropped my pen")."""
    lemmas = getAllLemmas(word)
    verbs = lemmas.get("VERB", ()) if word.endswith("ing") else ()
    return [lemma for lemma in (*lemmas.get("NOUN", ()), *verbs) if lemma != word]


def _typo_of(word: str, meant: str) -> bool:
    """Whether a three-letter word is a typing slip of the word meant: two letters swapped ("rde") or one
    left out ("lef"); other edits of so short a word make other words."""
    return (len(word) == len(meant) and sorted(word) == sorted(meant)) or \
        (len(meant) == len(word) + 1 and any(meant[:i] + meant[i + 1:] == word for i in range(len(meant))))


def _keeps_letters(typed: str, meant: str) -> bool:
    """Every letter typed stands in the word meant, in order."""
    letters = iter(meant)
    return all(c in letters for c in typed)


def _tolerance(word: str) -> int:
    """How many edits a typed word may be from the word meant: none for short words ("my" is no "me"), nor
    for words of other scripts or accents, which are named as typed ("désk")."""
    return 0 if len(word) < 4 or not (word.isascii() and word.isalpha()) else 1 if len(word) < 7 else 2


def _ordinal_meals(words: list[str]) -> list[str]:
    """'the second meal' -> 'the meal 2': meals are named by number."""
    out: list[str] = []
    for i, w in enumerate(words):
        if w in W.ORDINALS and i + 1 < len(words) and words[i + 1] == "meal":
            continue
        out.append(w)
        if w == "meal" and i > 0 and words[i - 1] in W.ORDINALS:
            out.append(str(W.ORDINALS[words[i - 1]]))
    return out


class Lexicon:
    """Maps phrases to terminals; the world's entities supply names, kinds and descriptors."""

    def __init__(self, entities: list[Entity], motion: bool = False, taught: tuple[TaughtVerb, ...] = ()) -> None:
        """motion: the world is steered by compass, distance and angle ("turn left 45 degrees", "face north");
        taught: the verbs taught so far (nlu/taught.py), which grow as the robot is taught."""
        self.entities = list(entities)
        self.motion = motion
        # The order is the precedence: a phrase keeps the first kind it is added with. The robot's own words
        # come first and are the same in every lexicon, so they are gathered once a process (_robots_words).
        self.phrases: dict[tuple[str, ...], str] = dict(_robots_words(motion))
        self._add_world_words()
        # A taught verb never takes a word from the robot or the world; a phrase of several words ("set the
        # table") is matched whole before its first word's own meaning.
        for v in taught:  # a colloquial verb taught ("wander", "yeet") is the lesson, said of things or not
            if v.phrase in COLLOQUIAL_FORMS:
                self.phrases[tuple(split_words(v.phrase))] = W.TAUGHT_KIND
        self.taught = {v.phrase: v for v in taught
                       if self.phrases.setdefault(tuple(split_words(v.phrase)), W.TAUGHT_KIND) == W.TAUGHT_KIND}
        # A taught verb whose word is a built-in one ("swap", "serve"): said of things, it is the taught verb.
        self.shadowed = {v.phrase: v for v in taught if v.phrase not in self.taught and v.arity}
        for word, kind in W.FALLBACK_WORDS.items():
            self._add(word, kind)
        for phrase in ASIDE_PHRASES:  # after the world's words: a world with honey keeps its honey
            self._add(phrase, ASIDE)
        self._index_names()
        self.longest = max(len(p) for p in self.phrases)
        self.words = frozenset(w for p in self.phrases for w in p)
        # Misspellings are taken for the words of the world first, then for the robot's own words.
        world = {w for e in self.entities for w in (e.kind, *e.synonyms, *e.names, *e.descriptors)}
        # An aside's words are no guess for a misspelling ("mate" is not "make"), unless the robot's own too.
        # A colloquial verb is no guess either ("check" is not "chuck"): it is read only as typed.
        own = {w for p, k in self.phrases.items() if k != ASIDE for w in p} - set(COLLOQUIAL_FORMS)
        self._spellable = sorted({w for w in own if w.isalpha() and len(w) >= 3} | set(NUMBER_WORDS))
        self._world_words = world

    def _add_robots_words(self, motion: bool) -> None:
        """The robot's fixed English (nlu/words.py), the more specific roles first (into an empty lexicon:
        `_robots_words` keeps what it makes)."""
        if motion:  # first, so "turn" is a turn before it is a tool use ("turn the bolt" still parses)
            for phrase, kind in W.MOTION_WORDS.items():
                self._add(phrase, kind)
        # Teaching phrases come first: "that is how you" must not read as the editing term "that is".
        for phrase, kind in W.TEACHING_PHRASES.items():
            self._add(phrase, kind)
        self._add("wait for me", "WAIT_ME")
        for word in W.SEQUENCE_WORDS:
            self._add(word, "SEQ")
        self._add_each((("CANCEL", W.CANCEL_TERMS), ("SAID", W.SAID_TERMS), ("RESUME", W.RESUME_WORDS)))
        for term in W.EDITING_TERMS + W.EVERYDAY_EDITING_TERMS:
            self._add(term, W.OWN_TERMINAL.get(term, "EDIT"))
        self._add(W.INSTEAD, "INSTEAD")
        self._add_each((("NOT", W.NOT_WORDS), ("BUT", W.BUT_WORDS), ("DONT", W.DONT_WORDS), ("FILLER", W.FILLERS),
                        ("SKIP", W.SKIP_WORDS)))
        for word, kind in W.FUNCTION_WORDS.items():
            self._add(word, kind)
        for word, (frame, _) in W.VERBS.items():
            self._add(word, frame)
        for phrase in ARM_MOVES:
            self._add(phrase, ARM_KIND)

    def _add_each(self, tables: tuple[tuple[str, tuple[str, ...]], ...]) -> None:
        for kind, terms in tables:
            for term in terms:
                self._add(term, kind)

    def _add_world_words(self) -> None:
        """The names, kinds, synonyms and descriptors of the world's things."""
        # Foods first: "fries" is a food before it is the name of the fries bin.
        for e in sorted(self.entities, key=lambda e: e.sem_type != "food"):
            if e.sem_type == "meal":
                continue  # "meal number two": MEAL, NUMBER and NUM are fixed words
            self._add(e.kind, "FOOD" if e.sem_type == "food" else "NOUN")
            for noun in e.synonyms:
                self._add(noun, "NOUN")
            for name in e.names:
                self._add(name, "NAME")
            for d in e.descriptors:
                self._add(d, "ADJ")
        for sem_type, noun in W.GENERAL_NOUNS.items():
            if any(e.sem_type == sem_type for e in self.entities):
                self._add(noun, "NOUN")

    def _index_names(self) -> None:
        """The world's names of several words ("seven up", "energy drink", "peanut butter") are taken whole
        before anything else, so a word of one that is also the robot's own ("up", "seven") stays in it."""
        self.whole_names = {k: self.phrases[k] for k in (
            tuple(split_words(w)) for e in self.entities if e.sem_type != "meal"
            for w in (*e.names, e.kind, *e.synonyms)) if len(k) > 1 and self.phrases.get(k) in _WHOLE_KINDS}
        # A name with a number word in it may be typed with digits: "7 up", "7up", "7-Up" for "seven up".
        self._digit_names = {tuple(as_digits([w])[0][0] if w in NUMBER_WORDS else w for w in k): k
                             for k in self.whole_names}
        self._digit_names = {d: k for d, k in self._digit_names.items() if d != k}

    def _add(self, phrase: str, kind: str) -> None:
        key = _key(phrase)
        # A word already known keeps its first, more specific role ("no" stays an editing term).
        self.phrases.setdefault(key, kind)

    def spelling(self, word: str) -> str | None:
        """The one word of the lexicon a misspelt word is closest to, within a few edits; None when none or
        several are as close (a guess between two words is no guess)."""
        if word in self.words or word in W.TALK_WORDS or word in NUMBER_WORDS or word in FRACTION_WORDS:
            return None
        drawn = re.sub(r"(.)\1\1+", r"\1\1", word)  # a word drawn out ("wheee", "pleeease"): said longer
        if drawn != word:
            return next((w for w in (drawn, re.sub(r"(.)\1+", r"\1", drawn)) if w in self.words), None) \
                or self.spelling(drawn)
        form = W.WORD_FORMS.get(word)
        if form in self.words:
            return form
        base = next((b for b in _base_forms(word) if b in self.words), None)
        if base is not None:  # "heading over" is "head over", "the desks" "the desk"
            return base
        short = len(word) == 3 and word.isascii() and word.isalpha()
        limit = 1 if short else _tolerance(word)
        if not limit:
            return None
        found = process.extract(word, self._spellable, scorer=OSA.distance, score_cutoff=limit, limit=None)
        if short:
            found = [f for f in found if _typo_of(word, f[0])]
        # People seldom mistype the first letter (unless they swap it with the next): "sick" is not "pick".
        found = [f for f in found if f[0][0] == word[0] or sorted(f[0]) == sorted(word)]
        # The compass words are a letter from many everyday words: "easy" is no "east", "wet" no "west".
        found = [f for f in found if self.phrases.get((f[0],)) not in _HEADING_KINDS or not known_english(word)]
        if not found:
            return None
        best = min(d for _, d, _ in found)
        closest = [w for w, d, _ in found if d == best]
        # Ties: letters swapped beat letters changed ("wiat" is "wait", not "what"); then the world's words.
        # then a letter left out beats a letter too many ("thre" is "three", not "the")
        for better in (lambda w: sorted(w) == sorted(word), lambda w: _keeps_letters(word, w),
                       lambda w: w in self._world_words):
            if len(closest) > 1 and any(better(w) for w in closest):
                closest = [w for w in closest if better(w)]
        return closest[0] if len(closest) == 1 else None

    def tag(self, text: str) -> list[Token]:
        """Longest-match tagging, so "i mean" and "excuse me" are one token each. Number words become digits
        and misspelt words the words they are closest to; each such token keeps what was typed."""
        typed = typed_words(text)
        lower = [w.lower() for w in typed]
        # Misspellings first, so a misspelt number word is read as a number.
        spelt = self._digits_as_names([w if w == "," or is_number(w) else (self.spelling(w) or w) for w in lower])
        words = _ordinal_meals(spelt)
        whole = self._whole_names(words)
        ws, origin = as_digits(words, frozenset(k for start, n in whole.items() for k in range(start, start + n)))
        # where each whole name starts among the words out (its words stayed words, so it spans as many)
        starts = {j: whole[k] for j, k in enumerate(origin) if k in whole}
        said: dict[int, str] = {}  # as typed, where it was read as another word: a misspelling
        unknown_as_typed: dict[int, str] = {}  # an unknown word, capitals and all ("Schreibtisch")
        for j, k in enumerate(origin):  # the meal ordinals keep the count of words, so k indexes `typed` too
            if spelt[k] != lower[k] and not is_number(spelt[k]):
                said[j] = lower[k]
            unknown_as_typed[j] = typed[k]
        out: list[Token] = []
        i = 0
        while i < len(ws):
            if ws[i] == ",":
                out.append(Token("COMMA", ","))
                i += 1
                continue
            # A phrase stops short of the next whole name: "pick up the seven up" keeps "seven up" whole.
            upto = next((j for j in sorted(starts) if j > i), len(ws))
            for n in ((starts[i],) if i in starts else range(min(self.longest, upto - i), 0, -1)):
                key = tuple(ws[i : i + n])
                if key in self.phrases:
                    guessed = any(k in said for k in range(i, i + n))
                    as_typed = " ".join(said.get(k, ws[k]) for k in range(i, i + n)) if guessed else ""
                    out.append(Token(self.phrases[key], " ".join(key), as_typed))
                    i += n
                    break
            else:
                kind = "NUM" if is_number(ws[i]) else "UNKNOWN"
                out.append(Token(kind, ws[i], said.get(i, "") or (unknown_as_typed.get(i, "") if kind == "UNKNOWN" else "")))
                i += 1
        return out

    def _digits_as_names(self, words: list[str]) -> list[str]:
        """The words with a name typed with digits ("7 up") written as the world writes it ("seven up")."""
        out = list(words)
        for digits, name in self._digit_names.items():
            n = len(digits)
            for i in range(len(out) - n + 1):
                if tuple(out[i : i + n]) == digits:
                    out[i : i + n] = name
        return out

    def _whole_names(self, words: list[str]) -> dict[int, int]:
        """Where the world's names of several words stand among the words: start -> how many words, leftmost
        and longest first."""
        found: dict[int, int] = {}
        longest = max((len(k) for k in self.whole_names), default=0)
        i = 0
        while i < len(words):
            n = next((n for n in range(min(longest, len(words) - i), 1, -1)
                      if tuple(words[i : i + n]) in self.whole_names), 0)
            if n:
                found[i] = n
                i += n
            else:
                i += 1
        return found

    def vocabulary(self) -> list[str]:
        """Every word the robot understands, for completion and speech grammars."""
        return sorted({w for p in self.phrases for w in p})
