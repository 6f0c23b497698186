"""Questions about the world and the task, read from the way people ask them: one table of forms per topic, each
form a pattern whose named groups are phrases grounded like any slot ("where is the red one?")."""
from __future__ import annotations

import re
from typing import Callable

from nlu import topics as T
from nlu.context import Context
from nlu.lexicon import Lexicon
from nlu.parser import parse
from nlu.reference import resolve
from nlu.semantics import Fragment, Problem, Question

# Contractions and chat spellings, expanded before the forms are tried ("what's on it?", "wat r u doing").
_SPELLINGS = {"what's": "what is", "whats": "what is", "where's": "where is", "wheres": "where is", "how's": "how is",
              "what're": "what are", "who's": "who is", "you're": "you are", "youre": "you are", "r": "are",
              "u": "you", "ya": "you", "wat": "what", "wot": "what", "whatcha": "what are you", "isn't": "is not",
              "aren't": "are not", "arent": "are not", "didn't": "did not", "i've": "i have", "haven't": "have not",
              "what've": "what have", "gonna": "going to", "ur": "your", "there's": "there is", "theres": "there is"}
# Openings and closings that ask nothing themselves ("robot, can you tell me where the red block is?").
_AROUND = re.compile(r"^(?:(?:hey|hi|ok|okay|so|um|uh|and|but|wait|excuse me|sorry|robot|please|quick question|"
                     r"just wondering|tell me|can you tell me|could you tell me|would you tell me|do you know|"
                     r"i wonder|i was wondering|any idea)[, ]+)*|(?:[, ]+(?:please|now|right now|at the moment|"
                     r"currently|exactly|then|again|robot|buddy|mate|dear|love|thanks))+$")
_HOLD = r"(?:holding|carrying|gripping|grasping|clutching|have in your (?:hand|hands|gripper|claw)|got in your (?:hand|gripper))"
_HAND = r"(?:hand|hands|gripper|grip|claw|grabber)"
_BE = r"(?:is|are)"
_ON = r"(?:on|in|at|on top of|inside)"


def _holding(m: re.Match[str], g: _Grounder) -> T.Topic:
    thing = m.groupdict().get("thing")
    if thing is None or thing in ("anything", "something", "any thing", "stuff"):
        return T.Holding(yes_no=thing is not None)
    found = g(thing, "object")
    return found if isinstance(found, T.NotSeen) else T.Holding(found[0], yes_no=True)


def _where(m: re.Match[str], g: _Grounder) -> T.Topic:
    thing = m["thing"]
    if thing in ("you", "you now", "you right now", "you at", "your position"):
        return T.WhereAmI()
    found = g(thing, "any")
    return found if isinstance(found, T.NotSeen) else T.WhereIs(found)


def _on_place(m: re.Match[str], g: _Grounder) -> T.Topic:
    found = g(m["place"], "any")
    if isinstance(found, T.NotSeen):
        return found
    return T.MealFoods(found[0]) if found[0] in g.meals else T.OnPlace(found[0])


def _how_many(m: re.Match[str], g: _Grounder, yes_no: bool = False) -> T.Topic:
    noun = m["kind"].strip()
    place = m.groupdict().get("place")
    at = g(place, "location") if place else None
    if isinstance(at, T.NotSeen):
        return at
    things = g.all_things() if noun.split()[-1] in _ANY_THING else g(noun, "object")
    if isinstance(things, T.NotSeen):
        return things
    return T.HowMany(things, noun, at[0] if at else None, yes_no)


def _is_on(m: re.Match[str], g: _Grounder) -> T.Topic:
    place = g(m["place"], "location")
    if isinstance(place, T.NotSeen):
        return place
    thing = g(m["thing"], "object")
    return thing if isinstance(thing, T.NotSeen) else T.IsOn(thing[0], place[0])


def _robot_at(m: re.Match[str], g: _Grounder) -> T.Topic:
    place = g(m["place"], "location")
    return place if isinstance(place, T.NotSeen) else T.IsOn("robot", place[0])


def _fixed(topic: T.Topic) -> Callable[[re.Match[str], _Grounder], T.Topic]:
    return lambda m, g: topic


_ANY_THING = ("things", "objects", "items", "stuff", "thing", "object", "item")


# Each topic's forms, tried in order on the whole question (expanded, lower case, without its "?").
FORMS: tuple[tuple[str, Callable[[re.Match[str], _Grounder], T.Topic]], ...] = (
    (rf"what (?:are you|you are|is it you are|do you have|have you got|you have|you got|thing are you) {_HOLD}", _fixed(T.Holding())),
    (rf"what (?:is|are|do you have|have you got|you have|you got|have you) (?:in|inside) your {_HAND}", _fixed(T.Holding())),
    (r"what (?:do you have|have you got|you got|are you holding onto)", _fixed(T.Holding())),
    (rf"(?:is|are) your {_HAND} (?:empty|free|full)", _fixed(T.Holding(yes_no=True))),
    (rf"(?:are you|you are|are you still) {_HOLD} (?P<thing>.+?)", _holding),
    (rf"(?:do you have|have you got|you have|you got|do you still have) (?P<thing>.+?)(?: in your {_HAND})?", _holding),
    (rf"is (?P<thing>.+?) in your {_HAND}", _holding),
    (r"what (?:are you|you are|are you currently|are you busy) (?:doing|up to|working on|busy with)", _fixed(T.Doing())),
    (r"what is your (?:task|job|current task|plan|goal)|where are you (?:going|headed|heading|off to)|what is going on"
     r"|are you (?:busy|done|finished|working|free|idle|ready|doing anything|still going)|how is it going", _fixed(T.Doing())),
    (r"what (?:will you do|are you going to do|are you doing|do you do|comes|happens|is|will you do after (?:this|that)) next"
     r"|what is (?:next|after (?:this|that)|left|waiting|queued|on your list)|what (?:else )?(?:do you have|have you got|is there) (?:left )?to do",
     _fixed(T.Next())),
    (r"what (?:did|have) i (?:ask|asked|tell|told|say|said|want|wanted)(?: you)?(?: to do)?(?: last| just now)?"
     r"|what (?:was|is) (?:my|the) (?:last )?(?:instruction|command|request|order|task)", _fixed(T.Asked())),
    (r"what (?:can|could|do|are) you (?:do|able to do|good at|understand)|what (?:can|should|could|do) i "
     r"(?:say|ask|tell you|ask you to do|do with you)|how do i (?:use|talk to) you|what are your (?:skills|abilities|commands)"
     r"|what (?:commands|words|things|orders) (?:do you|can you) (?:understand|know|do)|help(?: me)?", _fixed(T.Abilities())),
    (r"why (?:did you|have you|are you|do you)(?: just)? (?:stop|stopped|stopping|wait|waiting|not moving|pause|paused|halt|halted)"
     r"|why (?:are not|did not|do not|have not) you (?:move|moving|go|going|doing anything|finish|finished)|what (?:is wrong|happened)",
     _fixed(T.WhyStopped())),
    (r"where (?:are you|you are)(?: now| right now| at)?|what is your (?:position|location)|where do you stand", _fixed(T.WhereAmI())),
    (r"how many (?P<kind>[a-z ]+?) (?:are|is) (?:there )?(?:on|in|at|on top of) (?P<place>.+?)", _how_many),
    (r"how many (?P<kind>[a-z ]+?) (?:does|do|can) (?P<place>.+?) (?:have|hold|carry)", _how_many),
    (r"how many (?P<kind>[a-z ]+?)(?: (?:are there|do you see|can you see|are left|do you know|exist|are there in all|"
     r"are there altogether|have we got|do we have|are in the world|there are))?", _how_many),
    (rf"(?:is|are) there (?:a|an|any) (?P<kind>[a-z ]+?) {_ON} (?P<place>.+?)", lambda m, g: _how_many(m, g, True)),
    (rf"(?:is|are) there (?:anything|something|stuff) {_ON} (?P<place>.+?)", _on_place),
    (rf"what(?: things| objects| stuff| else)? (?:is|are)(?: there)? (?:left )?{_ON} (?P<place>.+?)", _on_place),
    (rf"what (?:do you see|can you see|lies|sits|is sitting|is lying|is left|have you put|did you put|goes|belongs) {_ON} (?P<place>.+?)", _on_place),
    (rf"what {_ON} (?P<place>.+?)", _on_place),
    (r"what (?:is|are|does) (?P<place>meal .+?)(?: made of| have| contain| consist of| include| again)?", _on_place),
    (r"(?:is|are) (?P<place>.+?) (?:empty|clear|free|full)", _on_place),
    (rf"(?:are you|you are) (?:at|near|by|in|next to) (?P<place>.+?)", _robot_at),
    (rf"(?:is|are) (?P<thing>.+?) (?:still )?{_ON} (?P<place>.+?)", _is_on),
    (rf"where (?:is|are|did you (?:put|leave|place|take)|have you (?:put|left|placed|taken)|can i find|do i find|would i find|"
     rf"should i look for) (?P<thing>.+?)", _where),
    (rf"where (?P<thing>.+?) (?:is|are|went|ended up|has gone|have gone)", _where),
)
_COMPILED = tuple((re.compile(form), read) for form, read in FORMS)


def expanded(text: str) -> str:
    """The question as the forms read it: lower case, contractions expanded, without what asks nothing."""
    words = re.findall(r"[a-z0-9']+", text.lower().replace("’", "'"))
    plain = " ".join(_SPELLINGS.get(w, w) for w in words)
    return _AROUND.sub("", plain).strip()


def read_question(text: str, lexicon: Lexicon, ctx: Context) -> Question | None:
    """The question `text` asks about the world or the task, or None when it asks none the forms know."""
    said = expanded(text)
    for form, read in _COMPILED:
        m = form.fullmatch(said)
        if m is not None:
            return Question(read(m, _Grounder(lexicon, ctx)))
    return None


class _Grounder:
    """A phrase of a question to the things it names, as a slot of an instruction is grounded."""

    def __init__(self, lexicon: Lexicon, ctx: Context) -> None:
        self.lexicon, self.ctx = lexicon, ctx
        self.meals = frozenset(e.symbol for e in lexicon.entities if e.sem_type == "meal")
        self.kinds = frozenset(k for e in lexicon.entities for k in (e.kind, *e.synonyms))

    def __call__(self, phrase: str, sem_type: str) -> tuple[str, ...] | T.NotSeen:
        words = " ".join(self._singular(w) for w in re.sub(r"^(?:the|a|an|any|your|my|our|that|this|these|those) (?=.)",
                                                            "the ", phrase).split())
        tokens = self.lexicon.tag(words)
        parsed = parse(words, tokens, self.lexicon)
        unknown = [t.text for t in tokens if t.kind == "UNKNOWN"]
        if unknown or not isinstance(parsed, Fragment):
            return T.NotSeen(f"I don't know the word '{unknown[0]}'." if unknown else f"I don't know what '{phrase}' is.")
        found = resolve(parsed.part.ref, sem_type, self.lexicon.entities, self.ctx.discourse)
        if isinstance(found, Problem):
            return tuple(found.candidates) if found.candidates else T.NotSeen(found.reply)
        return (found.symbol,)

    def _singular(self, word: str) -> str:
        """A kind's plural as its kind ("blocks", "boxes", "batteries"), so a question about many is grounded."""
        for singular in (word[:-1], word[:-2], word[:-3] + "y"):
            if word.endswith("s") and singular in self.kinds:
                return singular
        return word

    def all_things(self) -> tuple[str, ...]:
        """Every thing that can be picked up or lies somewhere: what "things" counts."""
        return tuple(e.symbol for e in self.lexicon.entities if e.sem_type not in ("location", "meal"))
