"""Which of an utterance's n-best sentences to take, given what the session can understand now.

The sounds decide first: each sentence's alignment score (repl/speech/nbest.py). The dialogue adds to it:
a sentence that reads as something the robot can do now is likelier than one that reads as nothing (a
problem, talk), and while a task runs, a correction of it is likelier than anything else (people correct
what the robot is doing; paper §4). The decoder's own sentence is kept unless another beats it.
"""
from __future__ import annotations

from dataclasses import dataclass, replace
from typing import Callable, Sequence

from nlu.semantics import Cannot, Reading, label

# Added to a sentence's score (alignment log score per frame, in thousandths; a sentence heard right and
# one wrong differ by some 0.1 to 0.5): the decoder's own (the grammar's weights chose it; alignment has
# none), one that means something now, and while a task runs, one that corrects it.
DECODED = 0.1
MEANINGFUL = 0.15
CORRECTION_WHILE_BUSY = 0.1
# While a task runs, a sentence that would start something new loses to a near hearing that corrects the
# task, when the sounds fit the correction within this much: a correction misheard as a command ("No, the
# blue block." as "now fetch blue block") is the dangerous mishearing, a new command heard as a correction
# at worst changes the task the person is about to replace anyway (and is asked about when unsure).
CORRECTION_NEAR = 0.3


@dataclass(frozen=True)
class Ranked:
    text: str
    score: float  # the sounds' score
    total: float  # with what the dialogue adds
    why: str  # "decoded; means goTo(beta_desk)"


def means(reading: Reading) -> str | None:
    """What `reading` would have the robot do, shortly; None if nothing (a problem, talk, nothing parsed)."""
    if reading.problem is not None or reading.talk or reading.utterance is None or isinstance(reading.utterance, Cannot):
        return None
    if reading.steps:
        return " → ".join(map(str, reading.steps))
    if reading.resolved is not None:
        return str(reading.resolved)
    return label(reading.utterance)


def rank(candidates: Sequence[tuple[str, float, str]], read: Callable[[str], Reading], busy: bool) -> list[Ranked]:
    """The candidates (text, score, how made; the decoder's own first), best first. `read` reads a text
    against the session as it is now; `busy`: a task runs."""
    from nlu.confirm import kind_of

    out: list[Ranked] = []
    kinds: dict[str, str] = {}
    for i, (text, score, how) in enumerate(candidates):
        reading = read(text)
        meant = means(reading)
        total = score + (MEANINGFUL if meant is not None else 0.0) + (DECODED if i == 0 else 0.0)
        notes = [how, f"means {meant}" if meant else "means nothing now"]
        kinds[text] = kind_of(reading, busy) if meant is not None else "nothing"
        if busy and kinds[text] == "correction":
            total += CORRECTION_WHILE_BUSY
            notes.append("corrects the task under way")
        out.append(Ranked(text, score, total, "; ".join(notes)))
    first = out[0] if out else None
    # the decoder's own sentence wins ties: stable sort on the total, it coming first
    ordered = sorted(out, key=lambda r: -r.total)
    if first is not None and ordered[0].total <= first.total:
        ordered.remove(first)
        ordered.insert(0, first)
    if busy and ordered and kinds[ordered[0].text] == "new":
        near = [r for r in ordered if kinds[r.text] == "correction" and r.score >= ordered[0].score - CORRECTION_NEAR]
        if near:
            ordered.remove(near[0])
            ordered.insert(0, replace(near[0], why=f"{near[0].why}; preferred to starting something new"))
    return ordered
