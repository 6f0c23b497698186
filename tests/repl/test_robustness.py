"""Bad input never crashes and never loses state: random word salad from the robot's own vocabulary."""
from __future__ import annotations

import random

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from thorough import examples

from repl.session import Session
from repl.sentences import Sentences

WORLDS = ["office", "blocks", "tools", "map", "kitchen"]
_VOCAB = {w: Session(w).lexicon.vocabulary() for w in WORLDS}


# The daily run draws a sample each run (a different one each time off CI); the thorough run, 1000.
@settings(max_examples=examples(50, 1000), deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(WORLDS), st.data())
def test_any_words_get_a_reply_and_the_session_goes_on(world, data):
    words = st.sampled_from(_VOCAB[world] + [",", ".", "?", "flibber", "'", "-", "42"])
    s = Session(world)
    s.say("Go to the Beta desk." if world == "office" else "Stop.")
    for _ in range(3):
        text = " ".join(data.draw(st.lists(words, min_size=1, max_size=9)))
        replies = s.say(text)
        assert all(isinstance(r, str) and r for r in replies)
        s.advance(0.2)
    s.say("Stop.")
    s.advance(1.0)
    assert s.idle()


_SENTENCES = {w: Sentences(Session(w).lexicon) for w in WORLDS}


# With the fixes of bd8450e undone, 60 examples found a crash with each of 9 seeds tried: the thorough run draws
# 500; the daily run 30, and the crashes found are tests of their own (tests/planner/test_teaching.py).
@settings(max_examples=examples(30, 500), deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(WORLDS), st.integers(0, 2**32), st.lists(st.sampled_from([0.0, 0.3, 1.0, 4.0]), min_size=5, max_size=5))
def test_sentences_the_grammar_allows_get_a_reply_while_the_robot_acts(world, seed, pauses):
    # Grammatical but odd sentences reach further than word salad: "let me teach you how to stop",
    # "approach something", "retrieve the blue block" (no place), "forget how to wait for me" each crashed once.
    rnd = random.Random(seed)  # a seed, not st.randoms(): its draws lean to the first alternatives
    s = Session(world)
    for pause in pauses:
        text = _SENTENCES[world].sample(rnd)
        replies = s.say(text)
        assert replies and all(isinstance(r, str) and r for r in replies), text
        s.advance(pause)
    s.say("Stop.")
    s.advance(1.0)
    assert s.idle()


# With the fix of b9ddbe5 undone, 100 examples found the crash with 6 of 10 seeds, 150 with 9 of 10, 300 with
# all 10: the thorough run (CI) draws 1000; the daily run 100, and the crash found is a test of its own
# (tests/planner/test_teaching.py), so the daily run keeps looking for new ones.
@settings(max_examples=examples(100, 1000), deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.sampled_from(WORLDS), st.integers(0, 2**32), st.booleans(), st.integers(1, 3))
def test_lessons_made_of_sentences_the_grammar_allows_get_replies_and_leave_runnable_scripts(world, seed, shown, steps):
    # A step with a "something" the phrase does not name, or shown steps that could not be done, once made
    # scripts that crashed when run.
    rnd = random.Random(seed)
    s = Session(world)
    phrase = _SENTENCES[world].sample(rnd, rnd.choice(["approach", "retrieve"]))  # what can be taught
    lesson = [f"I will {'show' if shown else 'teach'} you how to {phrase}."]
    lesson += [_SENTENCES[world].sample(rnd, rnd.choice(["instruction", "instruction", "fragment"])) for _ in range(steps)]
    for text in [*lesson, f"That is how you {phrase}.", phrase]:
        replies = s.say(text)
        assert replies and all(isinstance(r, str) and r for r in replies), text
        s.advance(rnd.choice([0.0, 0.5, 2.0]))
    s.say("Stop.")
    s.advance(1.0)
    assert s.idle()

