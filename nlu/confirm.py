"""Asking before acting on speech the recogniser is unsure of: "Did you say 'go to the Beta desk'?".

Each heard utterance comes with the decoder's confidence (0..1). Below a threshold the robot asks instead
of acting, and the next utterance answers: a yes carries out what was asked about, a no drops it, and the
same words said again are taken as said (heard twice). Anything else is a new utterance, weighed afresh.
A correction that would cancel work in progress ("Actually, go to the Alpha desk." while the robot drives)
undoes something real if it was misheard, so it needs more confidence to be acted on without asking than a
new instruction, which waits its turn or can be cancelled. A stop (or a bare "No!", "Wait!" that halts) is
never asked about: halting is safe, and a stop that waits for a yes is no stop.

Typed text is never asked about; but a yes, a no or the words again typed while a question waits answer it.
"""
from __future__ import annotations

import re
from dataclasses import dataclass

from nlu.semantics import Cancel, Halt, Instruct, Negate, Reading, Sequence, Stop

# Below these confidences the robot asks before acting: a new instruction, and one that would cancel work in
# progress. The paper's six sentences in the eleven tuned voices (tests/audio/voices): at 0.15, 4 of the 10
# heard wrong are asked about, and 2 of the 56 heard right; at 0.25 also the main American voice's "go to
# the beta desk" (0.21) was asked about. `doinstead bench-speech` counts what is asked, and how needlessly.
ASK_BELOW = 0.15
ASK_CORRECTION_BELOW = 0.5
# A command heard while a task runs that would start something new (it corrects nothing): a correction
# misheard comes out so ("No, the blue block." as "now fetch blue block"), and the robot said "OK." and went
# for it. Heard at middling confidence it is asked about first, as a correction is.
ASK_NEW_WHILE_BUSY_BELOW = 0.5

# The answers to "Did you say ...?" (the speech grammar listens for them too).
YES = ("yes", "yeah", "yep", "yes please", "yes i did", "correct", "that's right", "right")
NO = ("no", "nope", "no i didn't", "wrong", "no that's wrong")


def _words(text: str) -> str:
    return " ".join(re.findall(r"[a-z0-9']+", text.lower()))


# How people answer "Did you say ...?" beyond YES and NO, understood (typed, mostly) but not listened for:
# with more answers in the speech grammar, short answers would take the sounds of short commands. An answer
# is a word that says yes or no ("yup", "nah", "negative", "yse" misspelt), or words that affirm or deny
# ("that's right", "I didn't say that", "definitely not"), with fillers, politeness and words of the
# question's own around it ("um yes", "no thanks", "yes, the Beta desk"). Anything else in it ("no, the Alpha
# desk", "yes, but then come back") makes it something other than an answer.
YES_WORDS = frozenset("yes yeah yep yup yea ya y aye sure correct right exactly affirmative indeed true "
                      "mhm ok okay".split())
NO_WORDS = frozenset("no nope nah nay n negative wrong incorrect".split())
NEGATIONS = frozenset("not didn't don't isn't wasn't never".split())
AFFIRMING = frozenset("right correct true exactly".split())  # a yes that a negation before it undoes
ANSWER_FILLERS = frozenset("um uh er erm hmm oh well so please thanks thank you definitely absolutely really "
                           "totally of course huh".split())
ANSWER_REST = frozenset("that's that is it what i said say did meant mean go ahead at all way".split())


def _answer_word(word: str) -> str | None:
    """'yes', 'no' or None for one word, repeated letters and one slip of a key forgiven ("yess", "noo",
    "yse", "nop")."""
    squeezed = "".join(c for i, c in enumerate(word) if i == 0 or c != word[i - 1])
    for w in (word, squeezed):
        if w in YES_WORDS:
            return "yes"
        if w in NO_WORDS:
            return "no"
    for head, answer in (("yes", "yes"), ("yeah", "yes"), ("yup", "yes"), ("no", "no"), ("nope", "no")):
        if len(squeezed) >= 3 and _one_slip(squeezed, head):  # ("on", "ye": words, or too short to tell)
            return answer
    return None


def _one_slip(a: str, b: str) -> bool:
    """One letter changed, added, dropped, or two swapped."""
    if a == b or abs(len(a) - len(b)) > 1:
        return False
    if len(a) == len(b):
        diff = [i for i in range(len(a)) if a[i] != b[i]]
        return len(diff) == 1 or (len(diff) == 2 and diff[1] == diff[0] + 1 and a[diff[0]] == b[diff[1]]
                                  and a[diff[1]] == b[diff[0]])
    short, long = sorted((a, b), key=len)
    return any(long[:i] + long[i + 1:] == short for i in range(len(long)))


def answer_of(text: str, asked: str | None = None) -> str | None:
    """'yes', 'no', or None when `text` is neither answer (`asked`: what the question asked about, whose
    words may be said again in the answer)."""
    w = _words(text)
    if w in YES:
        return "yes"
    if w in NO:
        return "no"
    own = set(_words(asked).split()) if asked else set()
    said: set[str] = set()
    negated = False
    for word in w.split():
        if word in ANSWER_FILLERS:
            continue
        if word in NEGATIONS:
            negated = True
            continue
        answer = _answer_word(word) if word not in ANSWER_REST and word not in own else None
        if answer is not None:
            # a negation turns what affirms into a no ("not right", "that's not correct"), not a plain yes
            if negated and answer == "yes" and word not in AFFIRMING:
                return None  # "not sure", "yes, not that": neither
            said.add("no" if negated and answer == "yes" else answer)
        elif word not in ANSWER_REST and word not in own:
            return None  # a word that is not an answer's: something else was said
    if negated and not said:
        return "no"  # "I didn't say that", "not at all"
    return said.pop() if len(said) == 1 else None


KINDS = ("stop", "correction", "new", "instruction")  # what an utterance heard would do, for its threshold


def kind_of(reading: Reading, busy: bool) -> str:
    """What acting on `reading` would do (`busy`: a task runs): "stop" (a stop, or a bare editing term that
    halts), "correction" (it cancels or changes work in progress: a correction of it, a cancel, a negation,
    a correction not understood that halts and asks), "new" (a command that starts something new while a
    task runs) or "instruction" (anything else)."""
    u = reading.utterance
    if isinstance(u, Stop) or (isinstance(u, Halt) and busy):
        return "stop"
    if busy and (reading.halt or reading.corrects is not None or (
            u is not None and (isinstance(u, (Cancel, Negate)) or bool(u.edit_terms)))):
        return "correction"
    if busy and isinstance(u, (Instruct, Sequence)) and reading.problem is None and not reading.question:
        return "new"
    return "instruction"


@dataclass(frozen=True)
class Decision:
    """What to do with an utterance heard: say `act` to the robot (None: nothing), after the robot says
    `reply` (None: nothing); `why` is for :why."""

    act: str | None
    reply: str | None
    why: str


@dataclass(frozen=True)
class Pending:
    text: str  # what was heard and asked about
    shown: str  # as the question shows it ("go to the Beta desk")
    confidence: float


class Confirmation:
    """The question waiting for its answer, if any, and the decision for each utterance heard."""

    def __init__(self) -> None:
        self.pending: Pending | None = None

    @staticmethod
    def threshold(kind: str) -> float:
        return {"stop": 0.0, "correction": ASK_CORRECTION_BELOW, "new": ASK_NEW_WHILE_BUSY_BELOW}.get(kind, ASK_BELOW)

    def typed(self, text: str) -> Decision | None:
        """A line typed while a question waits: a yes, a no or the same words again answer it, as heard ones
        would ("no" typed after "Did you say ...?" is not a correction of the task under way); anything else
        drops the question and is said as typed (None). None too when nothing was asked."""
        if self.pending is None:
            return None
        if answer_of(text, self.pending.text) is None and _words(text) != _words(self.pending.text):
            self.pending = None
            return None
        return self.heard(text, None)

    def heard(self, text: str, confidence: float | None, kind: str = "instruction", shown: str | None = None) -> Decision:
        """Decide on `text` heard with `confidence` (None: the engine gives none, so it is acted on); `kind`:
        what acting on it would do (kind_of); `shown`: the text as the question would show it."""
        pending, self.pending = self.pending, None
        if pending is not None:
            answer = answer_of(text, pending.text)
            if answer == "yes":
                return Decision(pending.text, None, f"'{pending.text}' confirmed by '{text}'")
            if answer == "no":
                return Decision(None, "OK, I won't. Please say it again.", f"'{pending.text}' denied by '{text}'")
            if _words(text) == _words(pending.text):
                return Decision(text, None, f"'{text}' heard again: taken as said")
        elif answer_of(text) == "yes":
            return Decision(text, None, "a yes with no question asked")
        if confidence is None:
            return Decision(text, None, "no confidence from the engine: acted on")
        limit = self.threshold(kind)
        kind = {"stop": "a stop", "correction": "a correction of work in progress",
                "new": "something new while a task runs"}.get(kind, "an instruction")
        if confidence >= limit:
            return Decision(text, None, f"confidence {confidence:.2f} ≥ {limit:.2f} for {kind}: acted on")
        self.pending = Pending(text, shown or text, confidence)
        return Decision(None, f"Did you say '{shown or text}'?",
                        f"confidence {confidence:.2f} < {limit:.2f} for {kind}: asked")
