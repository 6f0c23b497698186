"""What people say around a lesson's frame: asides before and after an opening ("Quick, here's how you ...",
"... , if you would"), endings with praise, thanks and filler ("That's it, thanks!", "ok that's basically it"),
an ending that names the lesson loosely ("That's the paper round, dear."), and an aside said inside a lesson
("Are you ready?"), which is no step. The words are nlu/frame_words.py's tables."""
from __future__ import annotations

from dataclasses import replace

from nlu import frame_words as F
from nlu.colloquial_words import COLLOQUIAL_FORMS
from nlu.ending_frames import named_end
from nlu import words as W
from nlu.lexicon import Lexicon, Token, known_english
from nlu.step_forms import base_verb, prefix
from nlu.step_orders import in_order


def comma_parts(words: list[str]) -> list[list[str]]:
    """The parts of a line between commas (a sentence's end is one), empty ones left out."""
    parts: list[list[str]] = [[]]
    for w in words:
        if w == ",":
            parts.append([])
        else:
            parts[-1].append(w)
    return [p for p in parts if p]


def plain_part(part: list[str]) -> list[str]:
    """A part of an ending as the tables write it: lead words and fillers left out, "thats" and "that is" as
    "that's" ("and that is basically it" -> "that's it")."""
    words = [F.ENDING_SPELLINGS.get(w, w) for w in part]
    text = " " + " ".join(words) + " "
    for said, meant in F.ENDING_PHRASINGS.items():
        text = text.replace(f" {said} ", f" {meant} ")
    words = [w for w in text.split() if w not in F.ENDING_FILLERS]
    while words and words[0] in F.ENDING_LEADS:
        words = words[1:]
    return words


def is_tail(part: list[str]) -> bool:
    """Praise, thanks, a check the person is followed or a name they call the robot: no step and no ending."""
    said = " ".join(plain_part(part))
    return not said or said in F.ENDING_TAILS or said in W.STEP_TAILS or said in F.VOCATIVE_PARTS


def is_done(part: list[str]) -> bool:
    """An ending that does not name the lesson: "that's it", "is all", "there you go"."""
    done = (*W.LESSON_DONE, *F.MORE_DONE)
    raw = " ".join(F.ENDING_SPELLINGS.get(w, w) for w in part)
    # "End of procedure.", "and end of demonstration"
    if raw in done or [w for w in part if w not in F.ENDING_LEADS][:2] == ["end", "of"]:
        return True
    return raw not in F.ENDING_TAILS and raw not in W.STEP_TAILS and " ".join(plain_part(part)) in done


def evaluation_alone(words: list[str]) -> bool:
    """A whole line that only says how easy the lesson was ("ez", "easy peasy, thanks", "piece of cake lol"):
    said after its steps, it ends it."""
    parts = comma_parts(words)
    said = [" ".join(F.ENDING_SPELLINGS.get(w, w) for w in p) if " ".join(F.ENDING_SPELLINGS.get(w, w) for w in p)
            in F.EVALUATION_ENDS else " ".join(plain_part(p)) for p in parts]  # "piece of cake" keeps its "of"
    return any(s in F.EVALUATION_ENDS for s in said) and all(s in F.EVALUATION_ENDS or is_tail(p)
                                                             for s, p in zip(said, parts))


def names_loosely(part: list[str], lesson_words: tuple[str, ...]) -> bool:
    """'That's the paper round', 'This is set up', 'that's a snack': the lesson's own words after a pointing
    frame, with no word that is not the lesson's (only while a lesson is taught, whose words they are)."""
    words = plain_part(part)
    n = prefix(words, F.LOOSE_ENDS)
    if not n or not lesson_words:
        return False
    own = set(lesson_words) - set(F.ENDING_ARTICLES)
    # "that's looking in on the lab"; "the evening rounds" keeps its "evening"
    rest = [w if w in own else base_verb(w) for w in words[n:] if w not in F.ENDING_ARTICLES]
    return bool(rest) and all(w in own for w in rest) and bool(set(rest) - set(W.LIGHT_VERBS))


def ending_parts(words: list[str], lesson_words: tuple[str, ...]) -> tuple[list[str], list[str], bool] | None:
    """A line that ends the lesson: (the steps said before the ending, the words of an ending that names the
    lesson, whether an ending without a name closes it); None when the line has no ending at its end. The
    ending is the last parts of the line, each an ending, a loose name or praise, thanks and the like."""
    parts = comma_parts(words)
    k = len(parts)
    named: list[str] = []
    ended = False
    while k > 0:
        part = parts[k - 1]
        if is_done(part) or names_loosely(part, lesson_words):
            ended = True
        elif (prefix(plain_part(part), (*W.LESSON_ENDS, *F.MORE_ENDS)) or named_end(plain_part(part))) and not named:
            named, ended = plain_part(part), True
        elif not is_tail(part):
            break
        k -= 1
    if not ended:
        return None
    steps = [w for p in parts[:k] for w in (*p, ",")][:-1]
    return steps, named, True


def ending_alone(words: list[str]) -> bool:
    """A whole line that only ends a lesson without naming it ("That's it, thanks!", "Is all."), not a word
    that acknowledges ("Got it.", "Understood.")."""
    got = ending_parts(words, ())
    return got is not None and not got[0] and not got[1] and \
        any(is_done(p) and " ".join(plain_part(p)) not in F.ACKNOWLEDGEMENTS for p in comma_parts(words))


def opening_after_lead(words: list[str], openings: tuple[str, ...]) -> list[str]:
    """'Quick, here's how you ...', 'Watch closely, this is how we ...': a short part before the comma that an
    opening follows is an aside; the words from the opening on. `words` as they are when none is found."""
    cut = words.index(",") if "," in words else -1
    if 0 < cut <= F.LEAD_ASIDE_WORDS:
        rest = words[cut + 1:]
        n = prefix(rest, openings)
        if n >= 2 or (n and rest[0] != "to"):
            return rest
    return words


def aside_tail(part: list[str], lexicon: Lexicon) -> bool:
    """'..., if you would', '..., sweetheart, it's ever so easy', '..., like my old dad used to': a part after
    an opening's name that is no step (it opens with no verb the robot knows nor any order word)."""
    said = " ".join(part)
    if prefix(part, W.LESSON_STEP_MARKS) or prefix(part, W.LESSON_STEP_WORDS) or said in W.LESSON_DONE:
        return False
    if prefix(part, F.OPENING_ASIDES) or is_tail(part):
        return True
    first = lexicon.tag(" ".join(in_order(part, lexicon)))[:1]  # "red block you put on Beta desk" is a step
    return not first or not first[0].kind.startswith("V_")


def lesson_aside(words: list[str]) -> bool:
    """'Are you ready?', 'Listen carefully.', 'Pay attention now.': said inside a lesson, no step."""
    parts = comma_parts(words)
    return bool(parts) and all(" ".join(plain_part(p)) in F.LESSON_ASIDES or is_tail(p) for p in parts) \
        and any(" ".join(plain_part(p)) in F.LESSON_ASIDES for p in parts)


def as_typed(tokens: list[Token]) -> list[Token]:
    """A lesson's name as it was typed: a word English knows is no misspelling of another ("greet" is not
    "great", "pack" not "pick", "the shapes" not "the shaped"), so it stays a word of the new name; a colloquial
    verb ("yeet", "snag") is taught because the person takes it for one the robot does not know."""
    return [replace(t, kind="UNKNOWN", text=t.said, said=t.said)
            if t.said and t.kind != "UNKNOWN" and " " not in t.said and not t.text.isdigit() and known_english(t.said)
            else replace(t, kind="UNKNOWN", said=t.text) if t.text in COLLOQUIAL_FORMS and not t.said
            else t for t in tokens]


def steps_to_come(steps: tuple[str, ...]) -> bool:
    """'this', 'like this', 'the following': said where the steps would be, it points at those the next lines say."""
    return bool(steps) and all(" ".join(plain_part(s.split())) in F.STEPS_TO_COME or s in F.STEPS_TO_COME
                               for s in steps)


def without_pointer(name: list[str]) -> list[str]:
    """A lesson's name without what points at the steps to come after it ("sort a block like this")."""
    for n in (3, 2):
        if len(name) > n and " ".join(name[-n:]) in F.STEPS_TO_COME and name[-n] in ("like", "as", "this", "the"):
            return name[:-n]
    return name
