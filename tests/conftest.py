"""Test settings: how hard property tests try, and reproducible examples on CI.

The default run (`python -m pytest`, as the README and .ci/run say) runs on every core (pytest-xdist) and took
6 min 30 s on a 2-core machine on 2026-12-21 (the aim, issue 29, is under 3 minutes): property tests draw fewer examples (each test's quick count is the first argument of
`thorough.examples(quick, thorough)`), and the word-error-rate test decodes a fixed subset of the committed
recordings (one voice per utterance, every set and world).

The thorough run draws every property test's full count and decodes all the recordings:

    DOINSTEAD_THOROUGH=1 python -m pytest

On CI (CI set) property tests draw the same examples every run, so a landing is reproducible; the thorough run
does too when both are set. `doinstead bench-speech` measures word error rate on all the recordings as well.
"""
import os

import pytest
from hypothesis import settings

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
