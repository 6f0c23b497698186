"""Lines that look like something the robot could act on and are not, made from a world's own words: commands
that look doable but name no action it has, near-misses of sentences the grammar allows (a word changed,
dropped or misspelt), fragments and ordinals with nothing or something to answer, questions, and talk. They
drive the honest-acknowledgement invariant (repl/honesty.py) in `doinstead fuzz` and the tests."""
from __future__ import annotations

import random

from nlu.lexicon import Entity, Lexicon
from repl.sentences import Sentences
from sim2d.catalog import HEADINGS

# Verbs and phrases a person tries that name no action of any world, with the words that go with them.
UNDOABLE = (
    "turn to face {dir}", "proceed forward", "spin around twice", "can you back up a little bit", "do a little dance",
    "face the {place}", "look at {thing}", "wiggle {thing}", "jump over {thing}", "sing me a song",
    "throw {thing} across the room", "paint {thing} green", "eat {thing}", "climb onto {place}",
    "fly to {place}", "hover above {place}", "roll over", "reverse slowly", "zigzag to {place}",
    "make me a sandwich", "count to ten", "rotate ninety degrees", "please blink twice", "hide under {place}",
)
FRAGMENTS = ("the second", "the first one", "the last", "the other one", "that one", "both", "neither",
             "{place}", "{thing}", "to {place}", "with {thing}", "the big one", "number three", "again?",
             "more", "less", "faster", "slower", "a bit", "twice")
QUESTIONS = ("what is {thing}?", "where is {place}?", "is {thing} heavy?", "why?", "what time is it?",
             "who are you?", "can you see {thing}?", "did you finish?", "how far is {place}?",
             "what colour is {thing}?", "are you tired?", "is {thing} on {place}?")
TALK = ("my phone rang", "nice weather today", "I had coffee", "the door is open", "hmm let me think",
        "my daughter visited yesterday", "lol ok", "whatever", "brb", "I love this robot",
        "that was fun", "the patient in bed four is asleep", "my coffee went cold")
MISSPELT = {"go": "og", "put": "ptu", "pick": "pikc", "desk": "dsek", "block": "blcok", "the": "teh"}


class NearMisses:
    """The lines of one world; `sample` picks one of a kind ("undoable", "near", "fragment", "question",
    "talk") or of any."""

    KINDS = ("undoable", "near", "fragment", "question", "talk")

    def __init__(self, sentences: Sentences, things: list[str], places: list[str], directions: list[str]) -> None:
        self.sentences = sentences
        self.things, self.places = things or ["the box"], places or ["the door"]
        self.directions = directions or [HEADINGS[0].word]

    def sample(self, rnd: random.Random, kind: str | None = None) -> str:
        kind = kind or rnd.choice(self.KINDS)
        if kind == "near":
            return self._near(rnd)
        table = {"undoable": UNDOABLE, "fragment": FRAGMENTS, "question": QUESTIONS, "talk": TALK}[kind]
        return self._fill(rnd.choice(table), rnd)

    def _fill(self, template: str, rnd: random.Random) -> str:
        return template.format(thing=rnd.choice(self.things), place=rnd.choice(self.places),
                               dir=rnd.choice(self.directions))

    def _near(self, rnd: random.Random) -> str:
        """A sentence the grammar allows with one word changed: dropped, misspelt, doubled, or made up."""
        words = self.sentences.sample(rnd, "instruction").split()
        if not words:
            return "go"
        i = rnd.randrange(len(words))
        how = rnd.choice(("drop", "misspell", "double", "invent"))
        if how == "drop" and len(words) > 1:
            del words[i]
        elif how == "misspell":
            w = words[i]
            words[i] = MISSPELT.get(w.lower(), w[::-1] if len(w) > 2 else w + "x")
        elif how == "double":
            words.insert(i, words[i])
        else:
            words.insert(i, rnd.choice(("blorp", "quickly-ish", "thingy", "whatsit", "kinda", "yonder")))
        return " ".join(words)


def of_lexicon(lexicon: Lexicon) -> NearMisses:
    """The lines of a world, from its lexicon's entities."""
    things = [_name(e) for e in lexicon.entities if e.sem_type in ("object", "tool", "food")]
    places = [_name(e) for e in lexicon.entities if e.sem_type == "location"]
    dirs = [" ".join(p) for p, k in lexicon.phrases.items() if k == "DIRECTION"][:8]
    return NearMisses(Sentences(lexicon), things, places, dirs)


def _name(entity: Entity) -> str:
    label = entity.label or entity.symbol.replace("_", " ")
    return label if label.lower().startswith("the ") else f"the {label}"
