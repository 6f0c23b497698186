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
