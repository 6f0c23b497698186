"""A line said in a lesson that corrects the step just said among asides and negated parts ("Oh dear, not the
peaches, he never eats those. The grapes, please."): the correction it means, said plainly ("no, the grapes")."""
from __future__ import annotations

import re

from nlu import lesson_edit_words as E
from nlu import words as W
from nlu.lexicon import Lexicon, split_words

_CLAUSE = re.compile(r"[^.!?;,:]+")
_AROUND = frozenset({*(t for t in W.EDITING_TERMS if " " not in t), *W.FILLERS, "please", "ok", "okay", "oh", "nope",
                     "actually", "sorry", "oops", "whoops", "no", *(w for w in E.LEAD_INS if " " not in w),
                     *(w for w in E.VOCATIVES if " " not in w)})
_NEGATED = ("not", "don't", "do not", "never", "no not", "not the", "instead of")  # "not the fries", "don't tighten it"
_MEANT = ("i meant", "i mean", "i want", "i wanted", "it's", "it is", "but", "rather", "make it", "it should be",
          "make that", "change it to", "change that to", "change it to be", "we'll use", "we will use", "use")
# Leads that say by themselves that the clause after them replaces a part of the last step ("make it three squares").
_CORRECTING = ("make it", "make that", "change it to", "change that to", "change it to be", "it should be")
# A take-back of a part of the step, named by its word ("scratch that last right"): what it names is left out.
_PART_BACK = tuple(f"{verb} {pointer}" for verbs in E.TAKE_BACK_VERBS.values() for verb in verbs
                   for pointer in ("that last", "the last", "that", "the"))
_OPENS = ("no", "nah", "nope", "wait", "actually", "sorry", "oops", "whoops", "hmm", "ah", "oh", "correction")
_PLAIN = frozenset({"the", "a", "an", "one", "that", "this"})


def meant(text: str, lexicon: Lexicon) -> str | None:
    """The correction `text` means without its asides ("he never eats those"), apologies ("I make mistake") and
    the parts it negates ("not the fries", "don't tighten it"), as "no, ..."; None when it negates nothing."""
    kept: list[str] = []
    left_out = negated = False
    for clause in _CLAUSE.findall(text):
        words = _trimmed(split_words(clause))
        said = " ".join(words)
        if said in _PART_BACK and kept:
            return None  # "Then the milk. Actually, skip that.": a step, then its take-back, heard in turn
        if any(said == n or said.startswith(n + " ") for n in (*_NEGATED, *_PART_BACK)):
            left_out = negated = True
            continue
        negated = negated or any(said.startswith(m + " ") for m in _CORRECTING)
        if not words or said in E.LEAD_INS:
            left_out = left_out or bool(clause.strip())
            continue
        lead = next((m for m in _MEANT if said.startswith(m + " ")), None)
        if lead is not None:
            words, left_out = words[len(lead.split(" ")):], True
        if any(t.kind == "UNKNOWN" for t in lexicon.tag(" ".join(words))):
            left_out = True  # an aside: words the robot does not know, in a line that says the step elsewhere
            continue
        kept.append(" ".join(words))
    if len(kept) > 1 and _restated(kept) and split_words(text)[:1] and split_words(text)[0] in _OPENS:
        kept, negated = kept[-1:], True  # "no wait the star one, the orange star": the last says it in full
    if not kept or not negated:  # only a line that negates what it corrects says it is a correction
        return None
    if len(kept) == 1 and [t.kind for t in lexicon.tag(kept[0])] == ["V_TOOL"]:
        kept = [kept[0] + " it"]  # "Not loosen. Tighten.": the verb alone is said of the same thing
    plain = "no, " + ", ".join(kept) + "."
    return plain if plain.lower() != text.strip().lower() else None


def _restated(kept: list[str]) -> bool:
    """Each part said before the last names the same thing as it, in fewer words ("the star one" before "the
    orange star"): the person said one thing again, more fully."""
    last = set(kept[-1].split(" ")) - _PLAIN
    return all(set(k.split(" ")) - _PLAIN <= last and set(k.split(" ")) - _PLAIN for k in kept[:-1])


def _trimmed(words: list[str]) -> list[str]:
    while words and words[0] in _AROUND:
        words = words[1:]
    while words and words[-1] in _AROUND:
        words = words[:-1]
    return words


# What keeps the robot as it is, said of a step ("keep holding it", "hold on to it"): no step of its own.
_AS_IT_IS = ("keep holding it", "keep holding on to it", "keep it in your hand", "keep it", "hold on to it",
             "hang on to it", "don't let go", "do not let go", "don't let go of it", "keep hold of it", "stay put")
_STAY = re.compile(r"^(?:just |and |then |and just |and then )*(?:wait|stay|stand|hang around|hang out|hover|park)"
                   r"(?: there)?(?:,)? (?:at|by|near|next to|beside|in front of|over at|over by) (?P<place>.+)$", re.I)


def staying(text: str) -> str | None:
    """A step said as staying somewhere ("keep holding it and just wait at the Beta desk"): going there, said
    plainly ("go to the Beta desk."), without the negated parts that restate a take-back ("don't put it down")
    or what keeps the robot as it is; None when the line says no such step."""
    kept: list[str] = []
    stays = False
    for clause in re.split(r"[.!?;]+|,? and (?=just |then |wait |stay |stand )", text):
        said = " ".join(split_words(clause)).strip(" ,")
        if not said or said in _AS_IT_IS or any(said.startswith(n + " ") for n in _NEGATED):
            continue
        found = _STAY.match(said)
        if found is None and any(said.startswith(k + " and ") for k in _AS_IT_IS):
            found = _STAY.match(said.split(" and ", 1)[1])
        if found is not None:
            stays = True
            said = f"go to {found.group('place')}"
        kept.append(said)
    return ". ".join(kept) + "." if stays and kept else None


def sentences(text: str) -> list[str]:
    """The sentences of a line ("Put the juice on the plate. Oh sorry, no, the milk."), each heard in turn
    when the line as a whole is not understood in a lesson: a step, then its correction."""
    found = [m.group().strip() for m in re.finditer(r"[^.!?]+[.!?]*", text)]
    out: list[str] = []
    for x in (x for x in found if any(ch.isalnum() for ch in x)):
        if out and not _trimmed(split_words(out[-1])):  # "No no! Loosen it!": the editing term opens the next
            out[-1] = out[-1].rstrip(".!? ") + ", " + x
        else:
            out.append(x)
    return out
