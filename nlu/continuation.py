"""Whether a line goes on with a lesson said in one line ("To close up, first go to the chair." ... "Then go to
the door.", "and the milk", "No, the blue one."): a word that orders steps or takes one back opens it."""
from __future__ import annotations

from nlu.step_forms import lesson_words, prefix

# Words that order one more step after those said: "then ...", "and the milk", "after that ...", "finally ...".
CONTINUATIONS = ("then", "and", "and then", "next", "after that", "after this", "afterwards", "finally", "lastly",
                 "also", "plus", "second", "secondly", "third", "thirdly", "fourth", "last", "last of all", "after",
                 "and finally", "and after that", "and next", "and lastly", "and last", "once there", "from there",
                 "then after that", "followed by", "step two", "step three", "step four", "next step", "last step",
                 "the next step", "the last step", "also then", "oh and", "oh and then", "and also", "as well as")
# Words that take back or change a step said: "No, the blue one.", "Actually, the woods first.", "Scratch that."
CORRECTION_CUES = ("no", "nope", "nah", "not", "actually", "sorry", "oops", "whoops", "wait", "i mean", "i meant",
                   "rather", "instead", "scratch", "undo", "skip", "correction", "make that", "change that", "oh no",
                   "hmm no", "hang on", "hold on", "my bad", "my mistake", "mistake", "wrong", "erase", "delete",
                   "forget that", "cancel that", "strike that", "before that", "do that", "repeat that", "twice",
                   "swap", "switch", "change", "remove", "replace", "drop that", "take that back", "redo", "er", "erm")
# What may open such a line before its word and change nothing: "Ok, then ...", "Oh, and the milk".
_LEADS = ("ok", "okay", "oh", "um", "uh", "umm", "so", "well", "right", "alright", "hmm", "yeah", "yes", "good",
          "great", ",")


def continues(text: str) -> bool:
    """Whether `text` opens with a word that orders a further step or corrects one said ("then go to the door",
    "after that, ...", "no, the blue one"): it belongs to a lesson said in one line just before."""
    words = lesson_words(text.lower())
    if prefix(words, CONTINUATIONS) or prefix(words, CORRECTION_CUES):
        return True  # "and ..." is a lead too, but is itself the continuation
    while words and words[0] in _LEADS:
        words = words[1:]
    return bool(prefix(words, CONTINUATIONS) or prefix(words, CORRECTION_CUES))


def orders_next(text: str) -> bool:
    """Whether `text` orders one step more after those said ("Then the milk.", "And then two squares west.",
    "Next, the peaches."), and takes none back: in a lesson such a line is a step of its own, even when it says
    only what changes from the step before (that step again, with this in its slot)."""
    words = lesson_words(text.lower())
    while words and words[0] in _LEADS:
        words = words[1:]
    n = prefix(words, CONTINUATIONS)
    return bool(n) and not prefix(words[n:], CORRECTION_CUES)


# A step of going back where the robot came from, said without the place: "head back", "then come back again".
_BACK = ("go back", "head back", "come back", "walk back", "drive back", "roll back", "go back there",
         "head back there", "come back here", "go back again", "head back again", "come back again", "return",
         "come on back", "head on back", "go on back")


def goes_back(text: str) -> bool:
    """Whether `text` is a step of going back where the robot was before the step just said, naming no place
    ("Then head back.", "and you come back again")."""
    words = lesson_words(text.lower())
    while words and words[0] in _LEADS:
        words = words[1:]
    words = words[prefix(words, CONTINUATIONS):]
    words = [w for w in words if w not in (",", "you", "we", "just", "please", "now")]
    return " ".join(words) in _BACK
