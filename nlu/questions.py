"""Questions about the world and the task, read the way people ask them: chatty or terse, with the question in
any clause ("I always lose track, so how many blocks are on it?"), in any word order ("milk on plate?", "you are
where now?"). A question is found by its cue words (one table, `CUES`), and what it is about by the things and
places it names, grounded like any slot."""
from __future__ import annotations

import re
from dataclasses import dataclass

from nlu import topics as T
from nlu.context import Context
from nlu.lexicon import Lexicon, Token
from nlu.parser import parse
from nlu.reference import resolve
from nlu.semantics import Fragment, Problem, Question
from nlu.talk import unknown_verb

# Contractions and chat spellings, expanded before the cues are looked for ("what's on it?", "wat r u doin").
_SPELLINGS = {"what's": "what is", "whats": "what is", "wuts": "what is", "wut": "what", "where's": "where is",
              "wheres": "where is", "how's": "how is", "what're": "what are", "who's": "who is", "you're": "you are",
              "youre": "you are", "r": "are", "u": "you", "ya": "you", "wat": "what", "wot": "what", "doin": "doing",
              "whatcha": "what are you", "isn't": "is not", "aren't": "are not", "arent": "are not",
              "didn't": "did not", "i've": "i have", "haven't": "have not", "what've": "what have", "ur": "your",
              "where've": "where have", "there's": "there is", "theres": "there is", "rn": "now", "y/n": "yes or no",
              "gonna": "going to", "watcha": "what are you", "whats's": "what is", "wyd": "what are you doing",
              "thingy": "thing", "thingie": "thing", "holdin": "holding", "carryin": "carrying", "goin": "going"}
# Verbs that ask for an answer as a request does ("Report current location.", "Confirm for me: ..."): left out.
_ASKING = re.compile(r"^(?:please )?(?:confirm|report|state|tell me|tell|list)(?: for me| to me| me)?\b[: ]*")

# The cues of each topic, first match wins; each a pattern searched in a clause (expanded, lower case).
CUES: tuple[tuple[str, str], ...] = (
    ("abilities", r"\b(?:capabilities|abilities|skills|what (?:sort|sorts|kind|kinds|type|types) of (?:things|stuff|jobs"
                  r"|commands|words|orders)|what (?:can|could|would|do|are) you (?:\w+ )?(?:do|able|good at|make|understand)"
                  r"|what (?:can|could|should|may) i ask|(?:things|stuff) (?:can|could) (?:you do|i ask)"
                  r"|what (?:can|could) i (?:say|tell you|get you to do)|what (?:things )?you (?:can|are able to) (?:do|make)"
                  r"|you are able to do|how do i use you|list (?:your )?(?:commands|abilities|capabilities))\b"),
    ("reachable", r"\b(?:where|which (?:places|tables|desks|spots|rooms)|what (?:places|tables|desks|spots|rooms)) (?:\w+ )?"
                  r"(?:can|could) (?:you|i send you)(?: \w+)? (?:go|drive|get|reach)\b|\bwhere (?:\w+ )?can you go\b"
                  r"|\b(?:places|tables|desks|rooms) (?:can )?you (?:can )?(?:go|reach)\b"),
    ("asked", r"\b(?:(?:what|which)\b.*\b(?:i|we) (?:just )?(?:ask|asked|asking|tell|told|say|said|gave|give|want|wanted|request)"
              r"|what did (?:\w+ )?ask you|(?:order|command|instruction|request) i (?:just )?gave"
              r"|(?:last|previous|latest|current) (?:command|instruction|order|request|thing i asked)"
              r"|remind me what|what (?:was |were )?(?:you|i) (?:was |were )?(?:told|asked)|instruction received"
              r"|what did you hear)\b"),
    ("facing", r"\b(?:which|what) (?:way|direction|compass direction|heading|bearing)\b.*\b(?:face|facing|faced|point|pointing"
               r"|pointed|look|looking|turned|front)\b|\b(?:you are|are you) (?:facing|pointing|pointed|turned)\b"
               r"|\byour (?:heading|bearing|orientation)\b|\bwhich way (?:is )?(?:your )?front\b"),
    ("menu", r"\b(?:meals|menu)\b"),  # "what meals do you know?" (issue 26)
    ("meal", r"\bmeal\b"),
    ("how_many", r"\b(?:how many|how much|number of|count of|count the|total of|[a-z]+ count)\b"),
    ("where", r"\b(?:where|whereabouts|location|position|(?:which|what) (?:room|place|part|area|spot|bit|zone))\b"),
    ("holding", r"\b(?:holding|carrying|gripping|grasping|clutching|hold of|got hold|in (?:your|you) (?:hand|hands|gripper"
                r"|grip|claw)|your (?:hand|hands|gripper|grip|claw)|(?:hand|hands|gripper|grip|claw|grabber) (?:is |are )?"
                r"(?:empty|free|full)|you (?:hold|have|carry|got)\b|in the (?:hand|gripper))\b"),
    ("why_stopped", r"\bwhy\b.*\b(?:stop|stopped|stopping|wait|waiting|pause|paused|halt|halted|not moving|not going"
                    r"|stand still|standing still)\b|\bwhat (?:is wrong|happened|went wrong)\b"),
    ("next", r"\bnext\b|\bafter (?:this|that)\b|\b(?:left|queued|waiting|still) to do\b|\bon your list\b"),
    ("doing", r"\b(?:doing|up to|busy|working on|what is going on|your (?:task|job|plan))\b"),
    ("on_place", r"\b(?:what|which|anything|something|contents|content|list|empty|bare|clear|stuff|objects|things|items)\b"),
    ("is_on", r"\b(?:on|at|in|near|by|reached|arrived|got to|made it to)\b"),
)
# A light verb said as a request ("do meal one", "let's do meal one today, okay?"): no question, even with a "?"
# ("do you ...", "does meal two have grapes?" ask).
_DOING = re.compile(r"^(?:let's |lets |let us |now |just |can you |could you |please )*(?:do|make|prepare|cook|fix)"
                    r"(?! (?:you|i|we|they|it|that|this|ya)\b)(?: (?:the|a|an|number|me|us))* meal\b")
_COMPILED = tuple((name, re.compile(cue)) for name, cue in CUES)
_WH = re.compile(r"\b(?:what|where|which|how|whereabouts|why)\b")
_ASKS = re.compile(r"^(?:is|are|do|does|did|have|has|was|were|am|any|anything)\b|\b(?:yes or no|right|correct|yet)$"
                   r"|\b(?:tell me|remind me|confirm|wondering|know|contents|capabilities|abilities|location|position"
                   r"|list|last (?:command|instruction|order|request))\b")
# Verbs that name no request in a question ("your hand", "how many places", "what does it contain").
_NOT_ACTS = frozenset({"hand", "hold", "place", "contain", "have", "carry", "grip", "grasp", "clutch", "got", "position",
                       "count", "report", "list"})
_OPENING = re.compile(r"^(?:(?:yo|hey|hi|so|ok|okay|um|uh|hmm|and|but|oh|well|robot|sorry|excuse me|please"
                      r"|(?:y'know|you know|ya know|guess) what) )+")  # "Y'know what, I reckon ...": no question
_TERSE = re.compile(r"\b(?:contents|capabilities|abilities|location|position|count)\b")  # "current position"
_EMPTY = re.compile(r"\b(?:empty|bare|clear|free)\b")
# Kinds of token a phrase naming a thing or place is made of.
_PHRASE_KINDS = frozenset({"DET", "ADJ", "NAME", "NOUN", "FOOD", "OTHER", "MEAL", "NUM", "NUMBER", "ONE", "GENERIC"})
_ROBOT = re.compile(r"\b(?:you|yourself)\b")


@dataclass(frozen=True)
class _Clause:
    words: str  # expanded, lower case
    asked: bool  # it ended with "?"
    at: int = 0  # its place in what was said: "it" in it may be what a clause before it named


def expanded(text: str) -> str:
    words = re.findall(r"[a-z0-9'/]+", text.lower().replace("’", "'"))
    return " ".join(_SPELLINGS.get(w, w) for w in words)


def _clauses(text: str) -> list[_Clause]:
    """The clauses of `text`, the last first: the question mostly ends what a person says."""
    parts = re.findall(r"[^.!?;,:]+[.!?;,:]*", text.lower())
    plain = [_ASKING.sub("", _OPENING.sub("", expanded(p))) for p in parts]
    asking = [bool(_ASKING.match(_OPENING.sub("", expanded(p)))) for p in parts]  # "List the things on the bench."
    out = sorted(reversed([_Clause(w, "?" in p or a, k) for k, (p, w, a) in enumerate(zip(parts, plain, asking)) if w]),
                 key=lambda c: not c.asked)
    whole = _ASKING.sub("", _OPENING.sub("", expanded(text)))
    return out + [_Clause(whole, "?" in text, 0)] if len(out) > 1 else out


def read_question(text: str, lexicon: Lexicon, ctx: Context) -> Question | None:
    """The question `text` asks about the world or the task, or None when it asks none (a request, "can you
    put the red block on the desk?", is no question)."""
    ground = _Grounder(lexicon, ctx)
    fallback: T.Topic | None = None
    clauses = _clauses(text)
    said = sorted(clauses[:-1] if len(clauses) > 1 else clauses, key=lambda c: c.at)
    for clause in clauses:
        ground.before = next((m for c in reversed(said) if c.at < clause.at  # "And the mallet, where is it?"
                              for m in [ground.named(c)] if m), None)
        topic = _topic(clause, ground)
        if isinstance(topic, T.NotSeen):
            fallback = fallback or topic
        elif topic is not None:
            return Question(topic)
    return Question(fallback) if fallback is not None else None


def _topic(clause: _Clause, ground: _Grounder) -> T.Topic | None:
    said = clause.words
    tokens = ground.lexicon.tag(said)
    # a request names what to do before it asks anything: "put the milk where the plate is", "could you put ...?"
    act = next((i for i, t in enumerate(tokens) if t.kind.startswith("V_") and t.text not in _NOT_ACTS), None)
    wh = next((i for i, t in enumerate(tokens) if _WH.fullmatch(t.text)), None)
    if (act is not None and (wh is None or act < wh)) or said.startswith("what if") or _DOING.match(said):
        return None
    asks = clause.asked or wh is not None or bool(_ASKS.search(said))
    if not asks or (unknown_verb(tokens) and wh is None and not _TERSE.search(said)):
        return None  # "pop it on the desk, would you?": a request
    mentions = ground.mentions(tokens)
    for name, cue in _COMPILED:
        if not cue.search(said):
            continue
        topic = _READERS[name](said, mentions, ground)
        if topic is not None:
            return topic
    return None


@dataclass(frozen=True)
class _Mentions:
    things: tuple[tuple[str, ...], ...]  # each phrase naming things (several when it fits several), in order
    places: tuple[tuple[str, ...], ...]
    meals: tuple[str, ...]
    missing: T.NotSeen | None  # a phrase that names nothing in the world
    at: tuple[tuple[str, ...], ...] = ()  # the places named after "on", "at" or "in"


def _abilities(said: str, m: _Mentions, g: _Grounder) -> T.Topic | None:
    return T.Abilities()


def _asked(said: str, m: _Mentions, g: _Grounder) -> T.Topic | None:
    return T.Asked()


def _menu(said: str, m: _Mentions, g: _Grounder) -> T.Topic | None:
    return T.Menu() if not m.meals else _meal(said, m, g)  # "which of the meals has grapes, meal two?"


def _meal(said: str, m: _Mentions, g: _Grounder) -> T.Topic | None:
    food = m.things[0][0] if m.things and len(m.things[0]) == 1 else None  # "does meal two include grapes?"
    return T.MealFoods(m.meals[0], food) if m.meals else m.missing


def _holding(said: str, m: _Mentions, g: _Grounder) -> T.Topic | None:
    yes_no = bool(_ASKS.search(said)) and not re.search(r"\bwhat\b", said)
    if m.at and not re.search(r"\b(?:hand|hands|gripper|grip|claw|holding|carrying)\b", said):
        return None  # "which tools have you got there on the workbench?": what is on the place (`_on_place`)
    if m.things:
        return T.Holding(m.things[0][0], yes_no=True)
    return T.Holding(yes_no=yes_no, empty=bool(_EMPTY.search(said)))


def _how_many(said: str, m: _Mentions, g: _Grounder) -> T.Topic | None:
    after = re.search(r"\b(?:how many|how much|number of|count of|count the|total of)((?: [a-z]+){1,3})", said)
    before = re.search(r"\b([a-z]+) count\b", said)  # "item count on the plate?"
    nouns = after.group(1).split() if after else [before.group(1)] if before else []
    noun, things = next(((w, g.of_noun(w)) for w in nouns if g.of_noun(w) is not None), (None, None))
    if noun is None or things is None:
        return m.missing or T.NotSeen("How many of what? Name a kind of thing, like the blocks.")
    place = m.at[0][0] if m.at else None
    return T.HowMany(things, noun, place)


def _where(said: str, m: _Mentions, g: _Grounder) -> T.Topic | None:
    if m.things:
        return T.WhereIs(m.things[0])
    if m.places and not _ROBOT.search(said):
        return T.WhereIs(m.places[0])
    if _ROBOT.search(said) or re.search(r"\b(?:position|location)\b", said):
        return T.WhereAmI()
    return m.missing  # "where can I find it?" with nothing named: another clause may name it


def _doing(said: str, m: _Mentions, g: _Grounder) -> T.Topic | None:
    return T.Doing()


def _on_place(said: str, m: _Mentions, g: _Grounder) -> T.Topic | None:
    kinds = [t for t in m.things if len(t) > 1]  # "what tools are on the bench?": the kind said
    if (m.things and not kinds) or not m.places:
        return m.missing if not m.things and not m.places else None
    empty = bool(_EMPTY.search(said))
    any_at = bool(re.search(r"\b(?:anything|something|any)\b", said))
    place = (m.at or m.places)[0][0]
    return T.OnPlace(place, asks="empty" if empty else "any" if any_at else "what", only=kinds[0] if kinds else ())


def _is_on(said: str, m: _Mentions, g: _Grounder) -> T.Topic | None:
    if not m.places:
        return m.missing
    if m.things:
        return T.IsOn(m.things[0][0], m.places[0][0])
    return T.IsOn("robot", m.places[0][0]) if _ROBOT.search(said) else None


_READERS = {"why_stopped": lambda said, m, g: T.WhyStopped(), "facing": lambda said, m, g: T.Facing(), "next": lambda said, m, g: T.Next(),
            "reachable": lambda said, m, g: T.Reachable(g.places((m.things or [()])[0])),
            "abilities": _abilities, "asked": _asked, "meal": _meal, "menu": _menu, "holding": _holding, "how_many": _how_many,
            "where": _where, "doing": _doing, "on_place": _on_place, "is_on": _is_on}


class _Grounder:
    """Phrases of a question to the things they name, as a slot of an instruction is grounded."""

    def __init__(self, lexicon: Lexicon, ctx: Context) -> None:
        self.lexicon, self.ctx = lexicon, ctx
        self.before: tuple[str, ...] | None = None  # what a clause before the one read named
        self.kinds = {k: e.kind for e in lexicon.entities for k in (e.kind, *e.synonyms)}

    def named(self, clause: _Clause) -> tuple[str, ...] | None:
        """The last thing or place a clause names, if any."""
        m = self.mentions(self.lexicon.tag(clause.words))
        return (m.things or m.places or [None])[-1]

    def mentions(self, tokens: list[Token]) -> _Mentions:
        things: list[tuple[str, ...]] = []
        places: list[tuple[str, ...]] = []
        at: list[tuple[str, ...]] = []
        meals: list[str] = []
        missing: T.NotSeen | None = None
        named: list[tuple[str, ...]] = []
        for span, after_on in _spans(tokens):
            # "The socket, where can I find it?": "it" is what the question named before it
            it = [t.text for t in span] == ["it"]
            found = (named[-1] if named else self.before or self._ground(span)) if it else self._ground(span)
            if found is None or isinstance(found, T.NotSeen):
                missing = missing or found
                continue
            named.append(found)
            types = {e.sem_type for e in self.lexicon.entities if e.symbol in found}
            (meals.extend(found) if types == {"meal"} else places.append(found) if types == {"location"}
             else things.append(found))
            at += [found] if types == {"location"} and after_on else []
        return _Mentions(tuple(things), tuple(places), tuple(meals), missing, tuple(at))

    def _ground(self, span: list[Token]) -> tuple[str, ...] | T.NotSeen | None:
        """What the longest start of `span` that reads as a phrase names ("meal 3" of "meal 3 container")."""
        if [t.text for t in span] == ["it"]:
            latest = self.ctx.discourse.latest("any")
            return (latest.symbol,) if latest is not None else None
        unknown = [t.text for t in span if t.kind == "UNKNOWN"]
        if unknown:  # "where is the green desk?"
            return T.NotSeen(f"I don't know the word '{unknown[0]}'.")
        if span[0].kind != "DET":  # "milk on plate?": a bare name is a phrase too
            span = [Token("DET", "the"), *span]
        for end in range(len(span), 1, -1):
            words = " ".join(t.text for t in span[:end])
            parsed = parse(words, span[:end], self.lexicon)
            if isinstance(parsed, Fragment):
                break
        else:
            return None
        found = resolve(parsed.part.ref, "any", self.lexicon.entities, self.ctx.discourse)
        if isinstance(found, Problem):
            return tuple(found.candidates) if found.candidates else T.NotSeen(found.reply)
        return (found.symbol,)

    def places(self, some: tuple[str, ...] = ()) -> tuple[str, ...]:
        """The places the robot can go to: those a phrase named ("which tables"), or all."""
        return some or tuple(e.symbol for e in self.lexicon.entities if e.sem_type == "location")

    def of_noun(self, noun: str) -> tuple[str, ...] | None:
        """What a noun counts: a kind's things ("blocks", "bins"), or every thing, food, tool or place."""
        wanted = _GENERIC.get(noun)
        if wanted is not None:
            return tuple(e.symbol for e in self.lexicon.entities if e.sem_type in wanted)
        kind = next((self.kinds[s] for s in (noun, noun[:-1], noun[:-2], noun[:-3] + "y") if s in self.kinds), None)
        return tuple(e.symbol for e in self.lexicon.entities if e.kind == kind) if kind else None


_GENERIC = {**{w: ("object", "tool", "food", "workpiece") for w in ("things", "thing", "objects", "object", "items",
                                                                       "item", "stuff")},
            **{w: ("food",) for w in ("food", "foods", "foodstuffs")}, **{w: ("tool",) for w in ("tools", "tool")},
            **{w: ("location",) for w in ("places", "place", "locations", "spots", "destinations")}}


def _spans(tokens: list[Token]) -> list[tuple[list[Token], bool]]:
    """The runs of tokens that can name a thing or place ("the alpha table", "meal 3", "it"), each with whether
    it follows "on", "at" or "in" (a place asked about)."""
    spans: list[tuple[list[Token], bool]] = []
    current: list[Token] | None = None
    before = ""
    for t in tokens:
        if t.kind in _PHRASE_KINDS or (t.kind == "UNKNOWN" and current and current[-1].kind in ("DET", "ADJ", "NAME")):
            if current is None:
                current = []
                spans.append((current, before in _ON_WORDS))
            current.append(t)
        else:
            current = None
            if t.kind == "PRONOUN" and t.text == "it":
                spans.append(([t], before in _ON_WORDS))
        before = t.text
    return [(s, on) for s, on in spans if any(t.kind not in ("DET", "NUMBER", "GENERIC", "ONE") for t in s)]


_ON_WORDS = frozenset({"on", "at", "in", "inside", "near", "by", "of"})
