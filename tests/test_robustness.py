"""Bad input never crashes and never loses state: random word salad from the robot's own vocabulary."""
from __future__ import annotations

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from repl.session import Session

WORLDS = ["office", "blocks", "tools", "map", "kitchen"]
_VOCAB = {w: Session(w).lexicon.vocabulary() for w in WORLDS}


@settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.too_slow])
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
