"""Negative commands as people say them: what not to do, alone or followed by what to do instead.

"Don't pick it up, just go to the desk", "No, do not use pliers. Use wrench.", "skip the socket", "don't bother
with the sofa", "forget the soda", "no need to go to the bridge": the first clause names a part of the task (by
its verb and things, or by a thing alone); the rest, when there is one, is said again after it, as a correction
of what is left. A bare "wait, don't" drops the last instruction, as "cancel that" does."""
from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Callable

from nlu.context import Context
from nlu.lexicon import Lexicon
from nlu.semantics import Instruction, Negate, Reading

# What may open the line and says nothing of what not to do ("Oh, no, dear, ...", "Negative, ...").
_OPENERS = ("no", "nah", "nope", "oh", "wait", "actually", "sorry", "hmm", "um", "negative", "ok", "okay", "dear",
            "please", "oh no", "you know what", "on second thought", "hang on", "hold on", "no no", "oops", "ah", "well")
# A clause that says what not to do; the group `what` is what follows ("the socket", "pick it up").
_NOT_DO = r"(?:don't|dont|do not|never|you (?:don't|dont|do not) (?:need|have) to|you need not|no need to|there's no need to|" \
          r"theres no need to|there is no need to|you can skip|no need for)"
_THING_ONLY = r"(?:skip|forget(?: about)?|leave out|drop|(?:don't|dont|do not) (?:bother with|do|worry about|bother about)|" \
              r"never mind|nevermind|no need for)"
# Words that open what is said instead and add nothing to it ("..., just go to the desk").
_INSTEAD_LEADS = ("just", "only", "but", "instead", "rather", "and", "then", "please", "dear")
# A rest that only comments ("I don't need it after all", "the farm is enough"): nothing to do, so not said again.
_COMMENTS = re.compile(r"^(?:i (?:don't|dont|do not) need (?:it|that|them)|(?:that|it)(?:'s| is) (?:not needed|enough)|"
                       r"the .+ (?:is|are) enough|that's all|thats all|that is all|not needed)\b")
# Words around a thing that are not its name: "skip the grapes please", "don't pick up the block".
_PARTICLES = frozenset("please too also either up down off out over it them as well now".split())
# "don't", "actually don't do that": after the openers are taken off (_without_openers), not by a pattern of
# openers, whose "no" and "no no" backtracked without end on "no no no ..." (the fuzz's hostile line)
_BARE = re.compile(r"^(?:don't|dont|do not)(?: do it| do that)?$")


def _bare(clause: str) -> bool:
    """A "don't" with nothing after it: what not to do is the task under way."""
    return bool(_BARE.match(_without_openers(clause)))


@dataclass(frozen=True)
class NotThis:
    """A negative command read off a line: `said` (what not to do, plainly, or None for a thing alone),
    `thing` (the words of a thing whose part is dropped), `then` (what to do instead, or None)."""

    said: str | None
    thing: str | None
    then: str | None


def _clauses(text: str) -> list[str]:
    """The line's clauses, lower case: split at commas, full stops, semicolons and dashes."""
    parts = re.split(r"[,.;!?]+|\s-+\s", text.lower().replace("’", "'"))
    return [" ".join(re.findall(r"[a-z0-9']+", p)) for p in parts if re.search(r"[a-z0-9]", p)]


def _stages(clause: str) -> list[str]:
    """The clause with none, one, two ... of its openers taken off: "no need to ..." opens with "no" too."""
    stages = [clause]
    while True:
        words = stages[-1]
        o = next((o for o in sorted(_OPENERS, key=len, reverse=True) if words == o or words.startswith(o + " ")), None)
        if o is None:
            return stages
        stages.append(words[len(o) + 1:])


def _without_openers(clause: str) -> str:
    return _stages(clause)[-1]


def _instead(rest: list[str]) -> str | None:
    """What the line says to do instead, after the negative clause: its clauses, their leading 'just' dropped."""
    kept = []
    for clause in rest:
        words = _without_openers(clause).split()
        while words and words[0] in _INSTEAD_LEADS:
            words = words[1:]
        if words[:2] in (["do", "it"], ["do", "that"], ["do", "this"], ["try", "it"]) and words[2:3] in (["with"], ["using"]):
            words = words[2:]  # "..., do it with the socket": the tool in place of the one not to use
        said = " ".join(words)
        if said and said not in _OPENERS and not _COMMENTS.match(said):
            kept.append(said)
    return ", ".join(kept) or None


def negative(text: str) -> NotThis | None:
    """The negative command `text` says, or None when it says none."""
    clauses = _clauses(text)
    if not clauses:
        return None
    if _bare(" ".join(clauses)):
        return NotThis(None, None, None)
    at = next((i for i, c in enumerate(clauses) if _without_openers(c)), None)
    if at is None:
        return None
    rest = _instead(clauses[at + 1:])
    if _bare(clauses[at]) and rest is not None:  # "actually don't, use the mallet instead": what instead
        return NotThis(None, None, rest)
    for head in _stages(clauses[at]):
        m = re.match(rf"^{_THING_ONLY} (?P<thing>(?:the |that |this |those |these )?[a-z0-9' ]+?)(?: (?:part|step|bit|one too))?$", head)
        if m and not re.match(r"^(?:it|that|what i said)$", m["thing"]):
            return NotThis(None, " ".join(w for w in m["thing"].split() if w not in _PARTICLES), rest)
        # "don't forget the milk", "don't stop": what is asked for, not what is not to be done
        m = re.match(rf"^{_NOT_DO} (?!forget|skip|miss|leave|stop|wait|hesitate|be |worry)(?P<what>[a-z].*)$", head)
        if m is not None:
            return NotThis(f"don't {m['what']}", None, rest)
    return None


def part_naming(thing: str, lexicon: Lexicon, ctx: Context) -> Instruction | None:
    """The part of the last task that has `thing` among its things ("the socket", "the sofa", "the blue one"),
    latest first; None when no part has it or more than one thing fits the words."""
    words = {w for w in thing.split() if w not in ("the", "that", "this", "a", "one", "thing")}
    if not words:
        return None
    fits = {e.symbol for e in lexicon.entities
            if words <= {e.kind, *e.synonyms, *e.names, *e.descriptors, *e.label.lower().split()}}
    # a thing moved before a place: "no need to move the blue one" names the blue block, not the blue table it goes on
    for places in (False, True):
        for i in ctx.search_order():
            part = ctx.parts[i]
            if any(a.symbol in fits and (places or a.sem_type != "location") for a in part.args):
                return part
    return None


def _names(said: Instruction, part: Instruction) -> bool:
    """Whether what is not to be done names `part`: its action, and things among the part's."""
    return said.action == part.action and {a.symbol for a in said.args if a.symbol} <= {a.symbol for a in part.args}


def _whole_task(dropped: Instruction | None, ctx: Context) -> bool:
    """Whether each of the task's several parts has the thing not to be done (an errand of it)."""
    things = {a.symbol for a in dropped.args if a.symbol and a.sem_type != "location"} if dropped else set()
    return len(ctx.parts) > 1 and bool(things) and all(things & {a.symbol for a in p.args} for p in ctx.parts)


def _restates(trial: Reading, dropped: Instruction, ctx: Context) -> bool:
    """'..., just go to the desk' asked 'Which desk?' while a part kept has one of those desks: it says again what
    is kept, and needs no question."""
    if trial.problem is None or trial.problem.pending is None:
        return False
    asked = set(trial.problem.candidates)
    return any(part != dropped and trial.problem.pending[0].action == part.action
               and any(a.symbol in asked for a in part.args) for part in ctx.parts)


def _not_done(nope: NotThis, text: str, lexicon: Lexicon, ctx: Context, read: Callable[[str], Reading]) -> Reading | None:
    """The reading of what not to do alone: a part named by its verb and things, or by a thing alone."""
    if nope.said is not None:
        reading = read(nope.said)
        if reading.negated is not None and reading.problem is None:
            return reading
    words = (nope.thing or " ".join((nope.said or "").split()[2:])).split()  # "don't move the red box": the red box
    part = part_naming(" ".join(w for w in words if w not in _PARTICLES), lexicon, ctx)
    if part is None:
        return None
    return Reading(said=text, utterance=Negate(text=text, instruction=part), negated=part)


def read_negative(text: str, lexicon: Lexicon, ctx: Context, read: Callable[[str], Reading]) -> Reading | None:
    """The reading of a negative command, with what it says to do instead kept in `after` -- or, when that corrects
    the very part not to be done ("don't use the pliers, use the wrench"), the correction alone. None when the line
    says no negative command, or names nothing of the task (it is then read as any line is)."""
    nope = negative(text) if ctx.parts and not ctx.teaching and not ctx.lesson_steps else None
    if nope is None:
        return None
    place = ctx.discourse.latest("location")
    if nope.said is not None and place is not None and place.label:  # "don't go there": the place named last
        nope = NotThis(re.sub(r"\b(?:over |back )?there\b", f"to {place.label.lower()}", nope.said), None, nope.then)
    if nope.said is None and nope.thing is None and nope.then is not None:
        trial = read(f"no, {nope.then}")  # "actually don't, use the mallet instead": the correction it says
        if trial.problem is None and not trial.talk:
            trial.said = text
            return trial
    if nope.said is None and nope.thing is None:  # "wait, don't": the last instruction dropped
        reading: Reading | None = read("cancel that")
    else:
        reading = _not_done(nope, text, lexicon, ctx, read)
    if reading is None:
        return None
    reading.said = text
    if nope.then is not None and _whole_task(reading.negated, ctx):
        # "Don't move the red block. Move the blue block instead." after an errand of the red block: the errand is
        # dropped whole, and what instead is a new instruction
        dropped = read("cancel that")
        dropped.said, dropped.after = text, nope.then
        return dropped
    if nope.then is not None:
        trial = read(f"no, {nope.then}")
        dropped = reading.negated
        if trial.problem is None and trial.corrects is not None and dropped is not None and _names(dropped, trial.corrects):
            trial.said = text
            return trial
        if trial.problem is None or (trial.problem.pending and not (dropped and _restates(trial, dropped, ctx))):
            reading.after = f"no, {nope.then}"
        else:
            reading.skipped.append(nope.then)
    return reading
