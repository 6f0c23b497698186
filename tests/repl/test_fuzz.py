"""A bounded run of `doinstead fuzz` (issue 13): hostile and random input at random instants in every world
breaks no invariant. The long run (`doinstead fuzz --n 100000`) is a command, its figures in the README."""
from __future__ import annotations

from repl.fuzz import _mutate, run


def test_a_bounded_fuzz_run_breaks_no_invariant() -> None:
    figures = run(400, seed=12)
    assert figures.findings == []
    assert figures.utterances > 200 and figures.commands > 10 and figures.faults > 10 and figures.files > 5


def test_damaged_files_differ_from_the_original() -> None:
    import random

    rnd = random.Random(1)
    text = "# world: office\n> Go to the Beta desk.\n< OK.\n~ until idle\n"
    assert sum(_mutate(rnd, text) != text for _ in range(50)) >= 40


def test_a_lesson_opened_with_a_verb_and_no_things_is_answered_not_crashed() -> None:
    """Found by an outside fuzz (kitchen): 'to face maybe' opened a lesson of 'face' with no heading, and naming
    it ("face {0}") raised IndexError out of the session."""
    from repl.session import Session

    s = Session("kitchen")
    for line in ("you to with face after step are not tidy on", "the how scratch", "it's meal then"):
        s.say(line)
        s.run_until_idle(5)
    assert s.say("to face maybe")  # a reply, not an IndexError
    s.run_until_idle(5)
    s.say("Stop.")
    assert s.say("Put the milk on the plate.")[0].startswith("OK")
