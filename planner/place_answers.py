"""The robot's own "Which doorway do you mean: ...?" about places, and its answer by how they lie: the places it
offers are listed nearest first (so "the second" is the second one along, as well as the second it said), and
"the one on the left", "the nearer one", "the far one", "the one behind you" pick among those offered from the
robot's pose, said again as that place's name so the answer is taken like one said by name."""
from __future__ import annotations

import math
import re
from dataclasses import replace

from nlu.lexicon import Lexicon
from nlu.relation_words import Relation, bare, find, words_of
from nlu.semantics import Problem
from planner.by_relation import _Place, _described, ordered  # the one geometry of sides and order
from planner.dialogue import Ask, Command, Conversation, Rehear, Reply, Scene

_LISTED = re.compile(r"^(?P<ask>.*?: )(?P<names>.*)\?$")
# What may open or close an answer ("Um, the one on the left, please."): it says nothing of which one.
_AROUND = frozenset(("um", "uh", "er", "erm", "oh", "well", "ok", "okay", "please", "i", "mean", "meant", "want", "go",
                     "to", "through", "take", "with", "yes", "yeah", "hmm", "so", "like", "just", "pick", "choose",
                     "you", "can", "should", "let's", "lets", "try", ",", ".", "!", "?", "sir", "dear", "thanks",
                     "pls", "plz", "thx", "ta", "mate", "bro", "dude", "man", "ma'am", "now", "then", "there"))


def nearest_first(problem: Problem | None, scene: Scene, lexicon: Lexicon) -> Problem | None:
    """A question offering places where the robot steers by distance and angle, its places nearest first: the
    order a person counts them in ("the second" is the second one along)."""
    if problem is None or len(problem.candidates) < 2 or not lexicon.motion:
        return problem
    spots = {s.name: (s.x, s.y) for s in scene.spots}
    m = _LISTED.match(problem.reply)
    if m is None or any(c not in spots or c not in scene.labels for c in problem.candidates):
        return problem
    x, y = scene.robot
    ordered = tuple(sorted(problem.candidates, key=lambda c: math.hypot(spots[c][0] - x, spots[c][1] - y)))
    names = [scene.labels[c] for c in ordered]
    if m["names"] != _listing([scene.labels[c] for c in problem.candidates]):
        return problem  # a question worded some other way: left as it was asked
    return replace(problem, reply=f"{m['ask']}{_listing(names)}?", candidates=ordered)


def _listing(names: list[str]) -> str:
    return ", ".join(names[:-1]) + " or " + names[-1] if len(names) > 1 else names[0]


def answered_by_relation(text: str, scene: Scene, talk: Conversation, lexicon: Lexicon) -> tuple[Command, ...] | None:
    """"The one on the right." while "Which doorway do you mean: ...?" waits: the place offered that lies so,
    said by its name; None when no question about places waits, or the line picks none by how it lies."""
    asked = talk.question
    spots = {s.name: (s.x, s.y) for s in scene.spots}
    if asked is None or len(asked.candidates) < 2 or any(c not in spots for c in asked.candidates):
        return None
    relation = relation_of(words_of(text))
    if relation is None:
        return None
    chosen = picked(relation, scene, list(asked.candidates))
    # asked again first: the name is heard as the answer to the question still waiting
    if chosen is None:
        return None
    label = scene.labels.get(chosen, chosen)
    return Ask(asked), Rehear(label), Reply(f"(I took that as {label}, {_described(relation, relation.anchor)}.)")


def relation_of(words: list[str]) -> Relation | None:
    """How an answer picks a place by how it lies, or None: "the one on your left", "the left one", "left",
    "the nearer one", "the closest", "the one ahead", "the far one"."""
    said = [w for w in words if w not in _AROUND]
    if not said:
        return None
    if len(said) == 1 and said[0] in ("left", "right"):  # "Left."
        return Relation(side=said[0])
    found = find(said if said[0] in ("the", "that", "this") else ["the", *said], frozenset(), fragment=True)
    if found is not None and found.start <= 1 and found.end == len(said) + (0 if said[0] in ("the", "that", "this")
                                                                          else 1):
        return found.relation
    plain = [w for w in said if w not in ("the", "one")]
    if len(plain) == 1 and plain[0] in ("nearer", "nearest", "closer", "closest", "near"):
        return Relation(nearest=True)
    if len(plain) == 1 and plain[0] in ("further", "furthest", "farther", "farthest", "far"):
        return Relation(furthest=True)
    return bare(said)


def picked(relation: Relation, scene: Scene, among: list[str]) -> str | None:
    """Which of `among` (places, by symbol) the relation picks from the robot's pose now; None when none does."""
    spots = {s.name: (s.x, s.y) for s in scene.spots}
    pose = (scene.at.pose[0], scene.at.pose[1], math.degrees(scene.at.pose[2]) % 360)
    order = ordered(relation, pose, [_Place(c, *spots[c]) for c in among if c in spots])
    n = relation.order or 1
    index = -1 if n < 0 else n - 1
    return order[index] if order and index < len(order) else None
