"""`:hear FILE.wav` in the real REPL: decoded off the prompt's loop, so the robot keeps driving meanwhile and what
was heard is then said as speech. Before: the prompt and the world froze while it decoded."""
from __future__ import annotations

import pytest

import pexpect
from test_repl_terminal import repl  # noqa: F401  the REPL in a pseudo-terminal

AUDIO = "tests/audio"


# Seen once in the merged suite under load (2026-12-21): the decoded utterance was never said within 60 s, the
# prompt only redrawing; alone it passes. Kept running and reported, as the heard-line fault of
# tests/speech/test_speech.py is, until it is found (issues 27/28).
@pytest.mark.xfail(strict=False, reason="a heard utterance sometimes never comes out under load (REPL input fault)")
def test_hear_decodes_while_the_robot_drives_and_then_says_what_was_heard(repl):  # noqa: F811
    repl.sendline("Go to the Beta desk.")
    repl.expect(r"started goTo\(beta_desk\)")
    repl.sendline(f":hear {AUDIO}/actually_alpha.en-us.wav")
    repl.expect(r"speech: actually_alpha.en-us.wav: 1 utterance", timeout=60)
    repl.expect(r"actually go to the alpha desk", timeout=60)
    repl.expect(r"finished goTo\(alpha_desk\)", timeout=60)
    repl.sendline(":facts")
    repl.expect(r"\(at robot alpha_desk\)")
    repl.sendline(":quit")
    repl.expect(pexpect.EOF)
    repl.close()
    assert (repl.exitstatus, repl.signalstatus) == (0, None)
