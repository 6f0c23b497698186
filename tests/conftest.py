"""Test settings: which tests run, how hard property tests try, and reproducible examples on CI.

The daily run (`python -m pytest`, as the README says) runs on every core (pytest-xdist) and leaves out the
tests marked `thorough`: the full sweeps (every voice, every transcript piped through the CLI, every instant),
the long fuzz runs and the slow duplicates of a behaviour that a representative case in the daily run already
guards. Property tests draw their quick count (the first argument of `thorough.examples(quick, thorough)`), and
the word-error-rate test decodes a fixed subset of the committed recordings (one voice per utterance, every set
and world).

The thorough run, which CI (.ci/run) runs after the daily one, runs what the daily run leaves out, and again,
at full strength, every property test (full counts) and every test marked `deeper` (all the recordings):

    DOINSTEAD_THOROUGH=1 python -m pytest

DOINSTEAD_THOROUGH=long adds what takes an hour (the soak of every world). `-m` on the command line picks
tests as usual (`python -m pytest -m thorough` runs the thorough tests at quick counts). On CI (CI set)
property tests draw the same examples every run, so a landing is reproducible. `python -m pytest -p cpu_times`
prints what each test costs in CPU seconds (tests/cpu_times.py), which a loaded machine does not blur.
"""
import os
import shutil
import tempfile

import pytest
from hypothesis import settings

from hypothesis import is_hypothesis_test
from thorough import THOROUGH

# The tests run with no config file of the person running them (repl/config.py); a test that wants one names it.
os.environ["DOINSTEAD_CONFIG"] = os.path.join(os.path.dirname(__file__), "no-such-config.toml")

settings.register_profile("ci", derandomize=True, print_blob=True)
# Property tests without a count of their own draw 10x Hypothesis's default of 100 in the thorough run.
settings.register_profile("thorough", max_examples=1000)
settings.register_profile("ci-thorough", parent=settings.get_profile("ci"), max_examples=1000)

if THOROUGH:
    settings.load_profile("ci-thorough" if os.environ.get("CI") else "thorough")
elif os.environ.get("CI"):
    settings.load_profile("ci")


_PARSES = "DOINSTEAD_PARSE_CACHE"


def pytest_configure(config: pytest.Config) -> None:
    """One directory of parse trees for the whole run (nlu/earley.py): the xdist workers and every REPL the
    tests start parse each sentence shape once between them, not once each. Made empty for every run, so a
    run from a fresh clone costs what it costs; set by the run's first process, which the others inherit."""
    if _PARSES not in os.environ:
        os.environ[_PARSES] = tempfile.mkdtemp(prefix="doinstead-parses-")
        config.stash[_MADE_PARSES] = os.environ[_PARSES]


def pytest_unconfigure(config: pytest.Config) -> None:
    made = config.stash.get(_MADE_PARSES, None)
    if made is not None:
        shutil.rmtree(made, ignore_errors=True)
        del os.environ[_PARSES]


_MADE_PARSES = pytest.StashKey[str]()


@pytest.hookimpl(trylast=True)
def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """The daily run leaves out the `thorough` tests; the thorough run keeps only them, the property tests and
    the `deeper` tests (the rest ran in the daily run, the same in both). A `-m` given picks instead."""
    if config.option.markexpr:
        return

    def thorough_only(item: pytest.Item) -> bool:
        return item.get_closest_marker("thorough") is not None

    def harder(item: pytest.Item) -> bool:
        return (item.get_closest_marker("deeper") is not None
                or isinstance(item, pytest.Function) and is_hypothesis_test(item.obj))

    keep = [i for i in items if thorough_only(i) or harder(i)] if THOROUGH else [i for i in items if not thorough_only(i)]
    if len(keep) < len(items):
        kept = set(map(id, keep))
        config.hook.pytest_deselected(items=[i for i in items if id(i) not in kept])
    # The longest tests first, so that on every core the short ones fill in after them instead of one long
    # test holding up the end of the run (the same order in every xdist worker: a stable sort)
    items[:] = sorted(keep, key=lambda i: not any(name in i.nodeid for name in LONGEST))


# The tests that cost the most CPU seconds (`python -m pytest -p cpu_times`), each 10 s or more
LONGEST = ("test_word_error_rate_on_the_committed_recordings", "test_every_paraphrase_and_negative_agrees",
           "test_lessons_made_of_sentences_the_grammar_allows", "test_any_words_get_a_reply_and_the_session_goes_on",
           "test_the_tolerant_parser_never_raises", "test_a_bounded_fuzz_run_breaks_no_invariant")


def pytest_collection_finish(session: pytest.Session) -> None:
    """When the word-error-rate test is to run, start decoding its recordings in a helper process at once
    (tests/speech_decode.py), so that the decoding overlaps the tests that run before it."""
    import speech_decode

    if session.config.option.collectonly or not any(item.nodeid.endswith(speech_decode.TEST) for item in session.items):
        return
    if os.environ.get("PYTEST_XDIST_WORKER"):
        # Under pytest-xdist every worker collects every test, so each would start its own decoder; and the
        # workers already keep the cores busy. The word-error-rate test's worker decodes as the test runs.
        return
    session.config.stash[speech_decode.BACKGROUND] = speech_decode.Background()


def pytest_sessionfinish(session: pytest.Session) -> None:
    import speech_decode

    background = session.config.stash.get(speech_decode.BACKGROUND, None)
    if background is not None:  # killed if the run ended before the test read it
        background.stop()
