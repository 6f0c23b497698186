"""Whole clauses said around a step that add none of it: a reason ("..., because the patient is waiting"), a
purpose ("... so Grandma can see it"), a memory ("..., just like I used to do for my grandchildren"), a remark
("..., that's where my grandson sits", "He won't eat anything else!"). They are found here by their leads
(nlu/aside_words.py); the line is then read without them (nlu/aside_reading.py)."""
from __future__ import annotations

import re
from dataclasses import dataclass

from nlu import aside_words as A
from nlu.context import Context
from nlu.ending_frames import named_end
from nlu.lesson_edits import lesson_edit
from nlu.lessons import read_lesson
from nlu.lexicon import Lexicon, Token

_WORD = re.compile(r"'?[^\W_]+(?:'[^\W_]+)*")
_SENTENCE = re.compile(r"[^.!?;]+[.!?;]*")
_COMMA = re.compile(r",|\s[\u2014\u2013-]+\s|[\u2014\u2013]")
_THING_KINDS = frozenset({"NOUN", "NAME", "FOOD", "ADJ", "ONE", "MEAL", "GENERIC", "OTHER"})
_BE = frozenset({"is", "are", "was", "were"})
_DETERMINERS = frozenset({"the", "a", "an", "my", "your", "his", "her", "our", "their"})
_LEADS = sorted({*A.REASON_LEADS, *A.REMARK_LEADS}, key=lambda lead: -len(lead.split(" ")))


@dataclass(frozen=True)
class Word:
    """A word of the line as typed, lower-cased, with where it stands in the line."""

    text: str
    typed: str
    start: int
    end: int


@dataclass(frozen=True)
class Cut:
    """The line without its asides (`plain`, "" when the line was only asides) and the asides, as typed."""

    plain: str
    asides: tuple[str, ...]


def cut_asides(text: str, lexicon: Lexicon, ctx: Context) -> Cut | None:
    """The line with the clauses and sentences that add no step left out; None when it has none."""
    text = text.replace("\u2019", "'").replace("\u2018", "'")
    spans: list[tuple[int, int, int]] = []  # (start, end, where the aside's own words start)
    for found in _SENTENCE.finditer(text):
        words = _words(text, found.start(), found.end())
        if not words:
            continue
        if _sentence_aside(found.group(), words, lexicon, ctx):
            spans.append((found.start(), found.end(), words[0].start))
            continue
        if not found.group().rstrip().endswith("?"):  # "Sorry, where are you?": a question asks, it is no aside
            spans += _clause_asides(text, found.start(), found.end(), words[0].start, lexicon)
        else:  # "I left my glasses somewhere, could you ...?": a request asked, what was told before it aside
            spans += story_aside(text, found.start(), found.end(), lexicon)
    if not spans:
        return None
    asides = tuple(text[own:end].strip(" ,.!?;\u2014\u2013-") for _, end, own in spans)
    plain, last = [], 0
    for start, end, _ in spans:
        plain.append(text[last:start])
        last = end
    plain.append(text[last:])
    said = re.sub(r"\s+([,.!?;])", r"\1", re.sub(r"\s+", " ", "".join(plain))).strip(" ,")
    return Cut(said if any(ch.isalnum() for ch in said) else "", asides)


def _words(text: str, start: int, end: int) -> list[Word]:
    return [Word(m.group().lower(), m.group(), m.start() + start, m.end() + start)
            for m in _WORD.finditer(text[start:end])]


def _sentence_aside(sentence: str, words: list[Word], lexicon: Lexicon, ctx: Context) -> bool:
    """A sentence that is only a remark about someone or something ("Oh, they loved that.", "My father taught
    me this.", "The coffee is there."): no step, correction, lesson frame or ending, and no thing named."""
    said = _opened(words)
    if len(said) < 2 or read_lesson(sentence, lexicon, ctx) is not None or lesson_edit(sentence) is not None:
        return False
    if named_end([w.text.lower() for w in said]):  # "So that is how we tidy away.": a lesson's ending, no remark
        return False
    if role_named(said, lexicon):  # "White table is the home."
        return True
    lead = _lead(said, 0)
    telling = said[0].text in A.TELLING_SUBJECTS or _statement(said)
    if lead is None and not telling:
        return False
    if lead is not None and lead in A.NEED_SUBJECT and not _subject_at(said, len(lead.split(" ")), words):
        return False
    return _adds_no_step(said, lexicon, names_allowed=False)


def _clause_asides(text: str, start: int, end: int, first: int, lexicon: Lexicon) -> list[tuple[int, int, int]]:
    """The asides inside one sentence: a part after a comma that is one, or a clause a subordinator opens."""
    cuts = [start, *(m.start() + start for m in _COMMA.finditer(text[start:end])), end]
    found = story_aside(text, start, end, lexicon)
    found_story = bool(found)
    for k, (a, b) in enumerate(zip(cuts, cuts[1:])):
        words = _words(text, a, b)
        if k == 0 and found_story:
            continue
        if k > 0 and _part_aside(words, lexicon):
            found.append((a, b, words[0].start if words else a))
            continue
        for i in range(len(words)):
            if words[i].start == first:
                continue  # the sentence's first word opens the step itself ("When I say ...", "So you ...")
            if words[i].text in _POINTING and role_named(words[i:], lexicon):  # "... on the white table thats its bed"
                found.append((words[i - 1].end, words[-1].end, words[i].start))
                break
            stop = _inline_aside(words, i, lexicon)
            if stop is not None:
                found.append((words[i - 1].end if i else a, stop, words[i].start))
                break
    return found


def story_aside(text: str, start: int, end: int, lexicon: Lexicon) -> list[tuple[int, int, int]]:
    """The sentence's first part when it tells how things stand before a request, a question or not ("I left my
    glasses somewhere, could you pop into the office?"): [(start, end, where its words start)], or []."""
    cuts = [start, *(m.start() + start for m in _COMMA.finditer(text[start:end])), end]
    if len(cuts) < 3:
        return []
    words = _words(text, cuts[0], cuts[1])
    if _story_before_request(words, _words(text, cuts[1], cuts[2]), lexicon):
        return [(cuts[0], cuts[1], words[0].start)]
    return []


def _story_before_request(words: list[Word], then: list[Word], lexicon: Lexicon) -> bool:
    """A part that tells how things stand, said before a request ("I left my glasses somewhere, could you ...",
    "my phone's in there somewhere, please ..."): it names nothing of the world and asks nothing itself."""
    said = [w.text for w in then[:2]]
    asks = said[:1] in (["please"], ["pls"], ["plz"]) or said in _ASKING
    return bool(words) and asks and words[0].text in _STORY_SUBJECTS and len(words) > 1 and \
        _adds_no_step(words, lexicon, names_allowed=False)


_STORY_SUBJECTS = frozenset({*A.TELLING_SUBJECTS, "i", "i'm", "im", "i've", "ive", "i'd", "it's", "its"})
_ASKING = [[v, y] for v in ("could", "can", "would", "will", "cud", "can't", "couldn't") for y in ("you", "u", "ya")]


def _part_aside(words: list[Word], lexicon: Lexicon) -> bool:
    """'..., that's where my grandson sits', '..., the coffee is there', '..., just like I used to do'."""
    said = _opened(words)
    if not said or named_end([w.text.lower() for w in said]):  # "..., so that's how we tidy away"
        return False
    if role_named(said, lexicon):  # "..., that's its bed"
        return True
    lead = _lead(said, 0)
    if lead is not None and lead in A.REASON_LEADS:
        if lead in A.NEED_SUBJECT and not _subject_at(said, len(lead.split(" ")), words):
            return False
        return _adds_no_step(said, lexicon, names_allowed=True)
    if lead is not None and lead in A.NEED_SUBJECT and not _subject_at(said, len(lead.split(" ")), words):
        return False
    if lead is not None:
        said_more = len(said) > len(lead.split(" ")) or lead in ("you know", "you see")
        return said_more and _adds_no_step(said, lexicon, names_allowed=lead not in A.MAY_NAME)
    if said[0].text in A.TELLING_SUBJECTS and len(said) > 1 or _statement(said):
        # "..., my husband wants his chicken": what someone wants is the reason, and may name the thing
        wants = any(w.text in _WANTING for w in said[1:5])
        return _adds_no_step(said, lexicon, names_allowed=wants)
    return False


def _inline_aside(words: list[Word], i: int, lexicon: Lexicon) -> int | None:
    """Where a clause opened at word i by a subordinator ends ("so Grandma can see it", "cuz it's funnier"),
    when it adds no step; None when no such clause opens there."""
    lead = _lead(words, i)
    if lead is None or lead not in A.REASON_LEADS:
        return None
    after = i + len(lead.split(" "))
    if after >= len(words) or lead in A.NEED_SUBJECT and not _subject_at(words, after, words):
        return None
    stop = next((k for k in range(after, len(words)) if words[k].text == "then"
                 or words[k].text == "and" and k + 1 < len(words) and words[k + 1].text in ("then", "you")), len(words))
    if stop < len(words) and words[stop].text == "then" and words[stop - 1].text == "and":
        stop -= 1
    return words[stop - 1].end if _adds_no_step(words[i:stop], lexicon, names_allowed=True) else None


# What someone is said to want or like: a reason for the step, not a step ("..., she loves her peaches").
_WANTING = frozenset({"wants", "wanted", "likes", "liked", "loves", "loved", "needs", "prefers", "enjoys", "fancies",
                      "adores", "craves", "asked", "ordered", "hates", "is", "was", "can't", "won't", "doesn't"})
# What says a thing just named is something to the person: "that's its bed", "this is the home".
_POINTING = frozenset({"that's", "thats", "that", "this", "it's", "its", "it"})
_NAMING = ("that's", "thats", "that is", "this is", "it's", "it is", "is", "are")
# "its bed", "his dinner"; "the home" only of a thing named ("White table is the home"): "this is a bunny hop",
# "that's the bunny hop" name a lesson
_ROLE_DETERMINERS = frozenset({"its", "his", "her", "their", "our", "my", "your"})


def role_named(words: list[Word], lexicon: Lexicon) -> bool:
    """'White table is the home.', 'thats its bed', 'this is the kitty's house': what a thing of the step is to
    the person, in words the world has not ("home", "bed"), naming none of its things: a remark, no step. Its
    subject is a pointing word or a thing of the world said with no verb; "this is a bunny hop" names a lesson."""
    texts = [w.text for w in words]
    for naming in _NAMING:
        parts = naming.split(" ")
        k = next((i for i in range(len(texts)) if texts[i:i + len(parts)] == parts), None)
        if k is None:
            continue
        subject, rest = texts[:k], texts[k + len(parts):]
        if len(rest) < 2 or len(rest) > 4 or rest[0] not in _ROLE_DETERMINERS and not (rest[0] == "the" and subject):
            return False
        if any(t in A.CORRECTING for t in texts):
            return False
        said = lexicon.tag(" ".join(rest[1:]))
        if not all(t.kind == "UNKNOWN" for t in said):
            return False
        told = lexicon.tag(" ".join(subject)) if subject else []
        return all(t.kind in (*_THING_KINDS, "DET") for t in told) and (bool(subject) or naming != "is")
    return False


def _opened(words: list[Word]) -> list[Word]:
    """The words without what may open an aside ("and", "oh")."""
    k = 0
    while k < len(words) - 1 and words[k].text in A.OPENERS:
        k += 1
    return words[k:]


def _lead(words: list[Word], i: int) -> str | None:
    """The aside's lead said at word i, the longest first ("so that" before "so")."""
    for lead in _LEADS:
        parts = lead.split(" ")
        if [w.text for w in words[i:i + len(parts)]] == parts:
            return lead
    return None


def _subject_at(words: list[Word], j: int, line: list[Word]) -> bool:
    """Someone said at word j: a pronoun, "my grandson", "the plate", or a name typed with a capital ("Grandma")
    that is not the first word of the sentence."""
    if j >= len(words):
        return False
    w = words[j]
    return w.text in A.SUBJECTS or (w.typed[:1].isupper() and w.start != line[0].start)


def _statement(words: list[Word]) -> bool:
    """'the coffee is there', 'my spot is by the lake': a thing said to be somewhere or some way."""
    return words[0].text in _DETERMINERS and any(w.text in _BE for w in words[2:5])


def _adds_no_step(words: list[Word], lexicon: Lexicon, names_allowed: bool) -> bool:
    """No word that corrects, no verb of the robot's (said as typed, not guessed from a misspelling), and, unless
    `names_allowed`, no thing of the world named."""
    if any(w.text in A.CORRECTING for w in words):
        return False
    tokens = lexicon.tag(" ".join(w.text for w in words))
    if any(t.kind.startswith("V_") and not t.said and not _named(tokens, i) for i, t in enumerate(tokens)):
        return False
    return names_allowed or not any(t.kind in _THING_KINDS and not t.said for t in tokens)


def _named(tokens: list[Token], i: int) -> bool:
    """A verb of the robot's said as a noun, after a determiner ("she was a wonderful cook")."""
    k = i - 1
    while k >= 0 and tokens[k].kind in ("UNKNOWN", "ADJ", "GOOD"):
        k -= 1
    return k >= 0 and tokens[k].kind == "DET" and tokens[k].text in ("a", "an", "the", "my", "your")
