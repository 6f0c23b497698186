"""An activity the robot has no word for, said with a light verb: "do 2 bunny hops", "do a little dance",
"perform a cartwheel", "can you do a backflip". The light verb is no unknown word (the robot says "do it again"),
and the activity is not a thing to look for: the reply names the activity and how it could be taught, never
"I don't know the word 'do'." (issue 24: no dead-end reply)."""
from __future__ import annotations

from nlu.lexicon import Token
from nlu.talk import content

# Verbs that say only "carry out" of the activity named after them.
LIGHT_VERBS = frozenset({"do", "perform", "attempt", "execute", "show me", "try"})
# What may stand between the light verb and the activity: "a", "2", "some", "little".
_QUANTITY = frozenset({"some", "few", "couple", "of", "more", "several", "many", "lots"})
_BETWEEN = frozenset({"DET", "NUM", "ONE", "QUANT"})


def unknown_activity(tokens: list[Token]) -> str | None:
    """The reply to a light verb before an activity of words the robot does not know, or None."""
    words = content(tokens)
    if len(words) < 2 or words[0].text not in LIGHT_VERBS:
        return None
    rest = words[1:]
    while rest and rest[0].kind in _BETWEEN:
        rest = rest[1:]
    if not rest or any(t.kind != "UNKNOWN" for t in rest):
        return None  # "do the twist" names a known verb; "do it again" is read as said
    said = [t.said or t.text for t in rest]
    while len(said) > 1 and said[0] in _QUANTITY:  # "some jumping jacks": one is "a jumping jack"
        said = said[1:]
    activity = " ".join(t.said or t.text for t in words[1:])
    one = " ".join([*said[:-1], _singular(said[-1])])
    return (f"I don't know how to {words[0].text} {activity}. You can teach me: say 'watch, this is a {one}', "
            f"then the steps, then 'that's a {one}'.")


def _singular(word: str) -> str:
    """'hops' -> 'hop', 'dances' -> 'dance', 'dance' -> 'dance': enough for naming an activity back."""
    if word.endswith("ies") and len(word) > 4:
        return word[:-3] + "y"
    if word.endswith(("ches", "shes", "xes")):
        return word[:-2]
    return word[:-1] if word.endswith("s") and not word.endswith("ss") else word
