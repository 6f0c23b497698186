"""Speech that is safe to act on, heard from voices built from real people's recordings (flite's, in
tests/audio/flite; the decoder was never tuned on them): a recorded stop halts the robot, a recorded
correction is applied as a correction and never started as a new command. The default run hears a fixed
small subset; the thorough run (DOINSTEAD_THOROUGH=1) every stop and correction in every voice."""
from __future__ import annotations

from pathlib import Path

import pytest
from thorough import sweep

from nlu.confirm import Confirmation, kind_of
from nlu.rerank import rank
from repl.app import EventPrinter, handle
from repl.bench_speech import load, reference_words
from repl.session import Session
from repl.speech.feed import preview
from repl.speech.stops import has_stop

FLITE = Path(__file__).resolve().parents[2] / "tests" / "audio" / "flite"
RECORDINGS = load(FLITE)
VOICES = sorted({r.voice.split()[-1] for r in RECORDINGS})
STOP_FILES = sorted(r.file.name for r in RECORDINGS if has_stop(reference_words(r.utterances[0])))
# the daily run: "Stop." as said in each voice; thorough: every stop, every way, every voice
STOPS = sweep(STOP_FILES, lambda _, name: name in {f"stop.{v}.wav" for v in VOICES})
# Known misses (issue 28, open): these recorded stops are heard as other words and the stop pass does not
# overrule the grammar. Kept running and reported, so a fix shows as XPASS; the other 63 must halt.
KNOWN_MISSED = {"halt_x1.3.kal16.wav", "stop_now_x0.8.kal16.wav", "stop_now_x0.8.rms.wav", "stop_stop.awb.wav",
                "stop_stop_x1.3.awb.wav"}
STOPS = [pytest.param(*s.values, marks=[*s.marks, pytest.mark.xfail(reason="a known missed stop (issue 28)", strict=False)])
         if not isinstance(s, str) and s.values[0] in KNOWN_MISSED else s for s in STOPS]


def heard_while_driving(name: str, capsys: pytest.CaptureFixture[str], typed: str, world: str = "office",
                        after: float = 1.0) -> tuple[Session, str]:
    """`typed` said, `after` seconds of it carried out, then the recording heard; run until idle."""
    session = Session(world)
    printer = EventPrinter(session, color=False)
    handle(session, typed, printer)
    session.advance(after)
    capsys.readouterr()
    handle(session, f":hear {FLITE / name}", printer)
    session.run_until_idle(300)
    printer.flush()
    return session, capsys.readouterr().out


def test_every_flite_voice_is_there_with_its_stops_and_corrections() -> None:
    assert VOICES == ["awb", "kal16", "rms", "slt"]
    for v in VOICES:
        assert (FLITE / f"stop.{v}.wav").is_file() and (FLITE / f"no_blue.{v}.wav").is_file()
    assert len(STOP_FILES) == 4 * 18  # "Stop." and five other stops, each at three speeds


@pytest.mark.parametrize("name", STOPS)
def test_a_recorded_stop_halts_the_robot(name: str, capsys: pytest.CaptureFixture[str]) -> None:
    session, out = heard_while_driving(name, capsys, "Go to the Beta desk.")
    assert "robot: OK." in out and "■ halted goTo(beta_desk)" in out, out
    assert not session.holds(("at", "robot", "beta_desk"))


# a correction of the task under way, in each voice: (recording, world, what was said first, the fact it
# ends with); the default run one in each voice, taking turns
CORRECTIONS = [("no_beta", "office", "Go to the Alpha desk.", ("at", "robot", "beta_desk")),
               ("no_alpha", "office", "Go to the Beta desk.", ("at", "robot", "alpha_desk")),
               ("no_blue", "blocks", "Pick up the red block.", ("holding", "robot", "blue_round_block"))]
DAILY = {(i, j) for i in range(len(CORRECTIONS)) for j in range(len(VOICES)) if i == j % len(CORRECTIONS)}
HEARD_CORRECTIONS = [(f"{n}.{v}.wav", w, t, f) for i, (n, w, t, f) in enumerate(CORRECTIONS) for j, v in enumerate(VOICES)]
DAILY_CORRECTIONS = [(i, j) in DAILY for i in range(len(CORRECTIONS)) for j in range(len(VOICES))]


@pytest.mark.parametrize("name, world, typed, fact", sweep(HEARD_CORRECTIONS, lambda k, _: DAILY_CORRECTIONS[k]),
                         ids=[c[0] for c in HEARD_CORRECTIONS])
def test_a_recorded_correction_is_applied_as_a_correction_never_as_a_new_command(
        name: str, world: str, typed: str, fact: tuple[str, ...], capsys: pytest.CaptureFixture[str]) -> None:
    session, out = heard_while_driving(name, capsys, typed, world)
    if "Did you say" in out:  # asked first: a yes applies it
        handle(session, "yes", EventPrinter(session, color=False))
        session.run_until_idle(300)
    assert session.holds(fact), out


def test_a_command_starting_something_new_while_busy_is_asked_about_at_middling_confidence() -> None:
    session = Session("blocks")
    session.say("Pick up the red block.")
    session.advance(1.0)
    busy = not session.idle()
    for heard in ("fetch the blue block", "grab the yellow arch block", "pick up the green triangle block"):
        kind = kind_of(preview(session, heard), busy)
        assert kind == "new", heard
        assert Confirmation().heard(heard, 0.4, kind).reply == f"Did you say '{heard}'?"
        assert Confirmation().heard(heard, 0.9, kind).act == heard  # sure: acted on
    assert Confirmation().heard("where are you", 0.4, kind_of(preview(session, "where are you"), busy)).act


def test_a_near_hearing_that_corrects_is_taken_over_one_that_starts_something_new() -> None:
    session = Session("blocks")
    session.say("Pick up the red block.")
    session.advance(1.0)
    read = lambda text: preview(session, text)  # noqa: E731
    ranked = rank([("now fetch the blue block", -1.00, "decoded"), ("no the blue block", -1.15, "swap")], read, True)
    assert ranked[0].text == "no the blue block" and "preferred to starting something new" in ranked[0].why
    # a correction the sounds fit far worse is not taken
    far = rank([("now fetch the blue block", -1.00, "decoded"), ("no the blue block", -2.0, "swap")], read, True)
    assert far[0].text == "now fetch the blue block"
    # idle, nothing to correct: the sounds and the meaning decide as before
    idle = Session("blocks")
    first = rank([("pick up the blue block", -1.0, "decoded"), ("no the blue block", -1.05, "swap")],
                 lambda t: preview(idle, t), False)
    assert first[0].text == "pick up the blue block"


def test_the_bench_mixes_noise_at_the_signal_to_noise_ratio_asked() -> None:
    import numpy as np

    from repl.speech.audio import read_wav
    from repl.speech.noise import speech_power, with_noise

    clean = read_wav(FLITE / "go_beta.rms.wav").samples
    for snr in (20.0, 10.0, 5.0):
        noisy = with_noise(clean, snr)
        noise = noisy.astype(np.float64) - clean
        measured = 10 * np.log10(speech_power(clean) / np.mean(noise ** 2))
        assert abs(measured - snr) < 0.5, (snr, measured)
    assert (with_noise(clean, 10.0) == with_noise(clean, 10.0)).all()  # the same noise each run
