"""A thing said first and taken up again by a pronoun (left dislocation): "Also cereal, put it on the plate.",
"The red block, pick it up.", "that hammer, grab it pls", "Blue box - move it to the white table." The thing is
put back in the pronoun's place and the sentence read plainly ("Also put the cereal on the plate."). Only a phrase
that names a thing of the world (its words all the world's) is taken so; each sentence of the line on its own."""
from __future__ import annotations

import re

from nlu.lexicon import Entity, Lexicon

_LEADS = r"(?:(?:also|and|then|now|next|plus|oh|ok|okay|right|so|after that|and then|and also)\s+)*"
_DETS = frozenset({"the", "that", "this", "a", "an", "those", "these", "my", "your"})
# the leads are taken possessively (`*+`): "and and and ..." otherwise splits between leads and the phrase
# in exponentially many ways before it finds no comma (the suite's hostile fuzz hung on it)
_SHAPE = re.compile(rf"^(?P<lead>\s*{_LEADS}+)(?P<np>[a-z'][a-z' ]*?)\s*(?:,|\s-|\s–|\s—|:)\s*(?P<rest>.+)$", re.IGNORECASE)
_PRONOUN = re.compile(r"\b(it|them)\b", re.IGNORECASE)
_SENTENCES = re.compile(r"(?<=[.!?;])\s+")


def _words_of(e: Entity) -> set[str]:
    return {e.kind, *e.synonyms, *e.names, *e.descriptors, *e.label.lower().split()}


def _names_a_thing(np: str, lexicon: Lexicon) -> bool:
    said = [w for w in np.lower().split() if w not in _DETS]
    return bool(said) and any(e.sem_type not in ("location", "meal") and set(said) <= _words_of(e)
                              for e in lexicon.entities)


def _plain(sentence: str, lexicon: Lexicon) -> str:
    m = _SHAPE.match(sentence)
    if m is None or not _PRONOUN.search(m["rest"]) or not _names_a_thing(m["np"], lexicon):
        return sentence
    np = m["np"].strip()
    thing = np if np.split()[0].lower() in _DETS else f"the {np}"
    return f"{m['lead']}{_PRONOUN.sub(thing, m['rest'], count=1)}"


def fronted_said_plainly(text: str, lexicon: Lexicon) -> str | None:
    """`text` with each thing said first and taken up by "it" put in its place; None when none is."""
    sentences = _SENTENCES.split(text.strip())
    plain = [_plain(s, lexicon) for s in sentences]
    return " ".join(plain) if plain != sentences else None
