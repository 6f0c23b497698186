"""Confidence and confirmation: what is heard unsurely is asked about before the robot acts ("Did you say
'go to the Beta desk'?"), and a yes, a no or the same words again answer. Real recordings (tests/audio,
tests/audio/voices) decoded by pocketsphinx, fed to real sessions."""
from __future__ import annotations

from pathlib import Path

import pytest

from nlu.confirm import ASK_BELOW, ASK_CORRECTION_BELOW, Confirmation, answer_of, kind_of
from repl.app import EventPrinter, handle
from repl.session import Session
from repl.speech.feed import preview, speech_for

ROOT = Path(__file__).resolve().parents[2]
AUDIO = ROOT / "tests" / "audio"
VOICES = AUDIO / "voices"


def hear(session: Session, path: Path, capsys: pytest.CaptureFixture[str]) -> str:
    printer = EventPrinter(session, color=False)
    handle(session, f":hear {path}", printer)
    printer.flush()
    return capsys.readouterr().out


# -- the decision, alone ---------------------------------------------------------------------------


def test_below_the_threshold_it_asks_and_a_yes_acts_on_what_was_asked_about() -> None:
    c = Confirmation()
    d = c.heard("go to the beta desk", 0.1, shown="go to the Beta desk")
    assert d.act is None and d.reply == "Did you say 'go to the Beta desk'?"
    d = c.heard("yeah", 0.9)
    assert d.act == "go to the beta desk" and d.reply is None and c.pending is None


def test_a_no_drops_it_the_same_words_again_act_anything_else_is_weighed_afresh() -> None:
    c = Confirmation()
    c.heard("go to the beta desk", 0.1)
    d = c.heard("no", 0.05)  # an answer is an answer, however unsure
    assert d.act is None and d.reply == "OK, I won't. Please say it again." and c.pending is None
    c.heard("go to the beta desk", 0.1)
    assert c.heard("Go to the Beta desk.", 0.1).act == "Go to the Beta desk."
    c.heard("go to the beta desk", 0.1)
    d = c.heard("go to the alpha desk", 0.9)
    assert d.act == "go to the alpha desk" and c.pending is None
    c.heard("go to the beta desk", 0.1)
    assert c.heard("go to the alpha desk", 0.1).reply == "Did you say 'go to the alpha desk'?"


def test_a_correction_of_work_in_progress_asks_on_lower_confidence_than_an_instruction_and_a_stop_never() -> None:
    assert ASK_BELOW < ASK_CORRECTION_BELOW
    between = (ASK_BELOW + ASK_CORRECTION_BELOW) / 2
    assert Confirmation().heard("go to the alpha desk", between, "instruction").act is not None
    assert Confirmation().heard("actually go to the alpha desk", between, "correction").act is None
    assert Confirmation().heard("stop", 0.01, "stop").act == "stop"
    assert Confirmation().heard("go to the alpha desk", None).act is not None  # no confidence: acted on
    assert answer_of("Yes.") == "yes" and answer_of("no") == "no" and answer_of("no the beta desk") is None


def test_what_an_utterance_would_do_is_read_from_the_session_now() -> None:
    s = Session("office")
    assert kind_of(preview(s, "actually go to the alpha desk"), busy=not s.idle()) == "instruction"
    s.say("Go to the Beta desk.")
    s.advance(1.0)
    busy = not s.idle()
    assert busy
    assert kind_of(preview(s, "actually go to the alpha desk"), busy) == "correction"
    # starts something new (queued after: cancels nothing), so asked about at middling confidence
    assert kind_of(preview(s, "go to the alpha desk"), busy) == "new"
    assert kind_of(preview(s, "where are you"), busy) == "instruction"  # a question starts nothing
    assert kind_of(preview(s, "stop"), busy) == "stop" and kind_of(preview(s, "wait"), busy) == "stop"
    assert s.context.last is not None and len(s.readings) == 1  # previewing read nothing into the session


# -- real recordings -------------------------------------------------------------------------------


def test_heard_unsurely_it_asks_and_a_recorded_yes_carries_it_out(capsys: pytest.CaptureFixture[str]) -> None:
    # The RP voice's "go to the beta desk" is heard right, but the sounds fit it poorly
    session = Session("office")
    out = hear(session, VOICES / "go_beta.en-gb-x-rp.wav", capsys)
    assert "you (heard)> go to the beta desk" in out
    assert "robot: Did you say 'go to the Beta desk'?" in out
    assert session.goals.current is None and session.idle()
    heard = speech_for(session).why
    assert "with confidence 0.0" in heard[0] and heard[-1].endswith("for an instruction: asked")
    out = hear(session, AUDIO / "yes.en-us.wav", capsys)
    assert "you (heard)> yes" in out and "robot: OK." in out
    session.run_until_idle(120)
    assert session.holds(("at", "robot", "beta_desk"))


def test_misheard_and_denied_by_a_recorded_no_nothing_is_done(capsys: pytest.CaptureFixture[str]) -> None:
    # "Not the Beta desk, the Alpha desk." in a high American female voice is heard as "walk the beta desk",
    # the opposite of what was said, and unsurely: it is asked about, not done
    session = Session("office")
    out = hear(session, VOICES / "not_beta.en-us_f4.wav", capsys)
    assert "you (heard)> walk the beta desk" in out
    assert "robot: Did you say 'walk the Beta desk'?" in out
    assert session.goals.current is None and session.idle()
    out = hear(session, VOICES / "no_answer.en-gb.wav", capsys)
    assert "you (heard)> no" in out and "robot: OK, I won't. Please say it again." in out
    assert session.goals.current is None and session.idle()
    assert session.holds(("on", "red_block", "alpha_desk"))  # nothing moved
    # said again, in a voice heard surely: carried out at once
    out = hear(session, AUDIO / "go_beta.en-us_klatt4.wav", capsys)
    assert "Did you say" not in out and "robot: OK." in out and session.goals.current is not None


def test_the_n_best_puts_back_a_lost_noun_and_why_shows_the_choice(capsys: pytest.CaptureFixture[str]) -> None:
    # The high female voice's "go to the beta desk" is decoded "go to the beta then stop": the n-best's
    # "go to the beta desk" fits the sounds better and means something, so it is taken (and asked about)
    from repl.commands import dispatch

    session = Session("office")
    out = hear(session, VOICES / "go_beta.en-us_f4.wav", capsys)
    assert "you (heard)> go to the beta desk" in out and "Did you say 'go to the Beta desk'?" in out
    why = str(dispatch(session, ":why"))
    assert "n-best:" in why and "'go to the beta then stop': decoded" in why
    taken = next(line for line in why.splitlines() if line.startswith("taken"))
    assert "'go to the beta desk': 'desk' put back after 'beta'; means goTo(beta_desk)" in taken
    hear(session, AUDIO / "yes.en-us.wav", capsys)
    session.run_until_idle(120)
    assert session.holds(("at", "robot", "beta_desk"))


def test_re_ranking_prefers_what_means_something_and_while_a_task_runs_a_correction_of_it() -> None:
    from nlu.rerank import rank

    session = Session("office")
    session.say("Retrieve the block from the Alpha desk.")
    session.advance(1.0)
    read = lambda text: preview(session, text)  # noqa: E731
    # the decoder's "beta block" names nothing here; the "beta desk" that fits a little worse is taken
    ranked = rank([("actually use the beta block", -2.0, "decoded"), ("actually use the beta desk", -2.1, "'desk'")],
                  read, busy=True)
    assert ranked[0].text == "actually use the beta desk" and "means retrieveFrom(blue_block,beta_desk)" in ranked[0].why
    # a correction that fits the sounds a little better wins while the task runs, not when nothing runs
    candidates = [("go to the alpha desk", -2.0, "decoded"), ("no the alpha desk", -1.95, "'no' for 'go to'")]
    assert rank(candidates, read, busy=True)[0].text == "no the alpha desk"
    assert rank(candidates, read, busy=False)[0].text == "go to the alpha desk"
    # the decoder's own sentence wins a tie
    assert rank([("go to the alpha desk", -2.0, "decoded"), ("go to the alpha desk", -1.9, "again")], read, True)[0].why.startswith("decoded")


def test_a_recorded_correction_heard_with_middling_confidence_is_asked_about_only_while_work_runs(
        capsys: pytest.CaptureFixture[str]) -> None:
    # Scenario 3's correction in a tuned American voice: confident enough for an instruction, not for a
    # correction (Scenario 5's in the RP voice was, until the high-voice pronunciations made it sure)
    said = VOICES / "sorry_alpha.en-us_m3.wav"
    idle = Session("office")
    out = hear(idle, said, capsys)
    # with nothing to correct it is taken as said, without asking ("What should I do with the alpha desk?")
    assert "Did you say" not in out and speech_for(idle).why[-1].endswith("for an instruction: acted on")
    busy = Session("office")
    busy.say("Go to the Beta desk.")
    busy.advance(2.0)
    out = hear(busy, said, capsys)
    assert "robot: Did you say 'sorry use the Alpha desk'?" in out
    assert "for a correction of work in progress: asked" in speech_for(busy).why[-1]
    out = hear(busy, AUDIO / "yes.en-us_linda.wav", capsys)
    assert "robot: OK." in out
    busy.run_until_idle(300)
    typed = Session("office")  # the same said by typing: the robot at the Alpha desk, not the Beta one
    typed.say("Go to the Beta desk.")
    typed.advance(2.0)
    typed.say("Sorry, use the Alpha desk.")
    typed.run_until_idle(300)
    at = {f for f in busy.facts() if f[0] == "at" and f[1] == "robot"}
    assert at == {f for f in typed.facts() if f[0] == "at" and f[1] == "robot"} and at


def test_why_shows_the_confidence_and_whether_it_was_asked_about(capsys: pytest.CaptureFixture[str]) -> None:
    from repl.commands import dispatch

    session = Session("office")
    hear(session, VOICES / "go_beta.en-gb-x-rp.wav", capsys)
    why = str(dispatch(session, ":why"))
    assert why.startswith("heard:     'go to the beta desk' with confidence 0.0") and "asked" in why
    session.say("Go to the Alpha desk.")  # typed after: :why is of the typed line alone
    assert "heard:" not in str(dispatch(session, ":why"))


def test_a_typed_answer_answers_the_question_and_anything_else_typed_drops_it() -> None:
    c = Confirmation()
    assert c.typed("no") is None  # nothing asked: said as typed
    c.heard("go to the beta desk", 0.05, shown="go to the Beta desk")
    d = c.typed("No.")
    assert d is not None and d.act is None and d.reply == "OK, I won't. Please say it again." and c.pending is None
    c.heard("go to the beta desk", 0.05)
    d = c.typed("yes please")
    assert d is not None and d.act == "go to the beta desk"
    c.heard("go to the beta desk", 0.05)
    d = c.typed("Go to the Beta desk!")  # the words again
    assert d is not None and d.act == "Go to the Beta desk!"
    c.heard("go to the beta desk", 0.05)
    assert c.typed("pick up the red block") is None and c.pending is None  # a new instruction: the question dropped


# Typed answers to "Did you say 'go to the Beta desk'?", written by someone who had not read the parser. Of
# these 60, the word lists the answers were first read with got 25 wrong ("um yes", "yse", "no no", "I didn't
# say that"). "ni" (for "no") is left out: two letters are too short to tell a slip from another word.
TYPED_YES = [
    'yes',
    'Yes.',
    'yeah',
    'yep',
    'y',
    'YES',
    'yes please',
    'um yes',
    'uh yeah',
    'yup!',
    'correct',
    "that's right",
    "Yes, that's what I said",
    'yea',
    'yse',
    'yess',
    'sure',
    'affirmative',
    'ok yes',
    'yes!!',
    'right',
    'exactly',
    'yeah go ahead',
    'mhm yes',
    'Yes, the Beta desk',
]
TYPED_NO = [
    'no',
    'No.',
    'nope',
    'n',
    'NO',
    'no no',
    'nah',
    "that's wrong",
    "No, that's not what I said",
    'nop',
    'noo',
    'not at all',
    'negative',
    'wrong',
    'incorrect',
    'no thanks',
    'um no',
    'nope, not that',
    "that's not right",
    "I didn't say that",
    'No!!',
    'no way',
    'definitely not',
    'no, wrong',
]
TYPED_OTHER = [
    'no, the Alpha desk',
    'go to the kitchen instead',
    'what did you hear exactly?',
    'wait, which desk is Beta?',
    'no I said go to the Gamma desk',
    'stop',
    'actually, pick up the red cup',
    'can you repeat the question?',
    'yes, but then come back to the charger',
    'not sure, let me think',
]


@pytest.mark.parametrize("typed", TYPED_YES + TYPED_NO + TYPED_OTHER)
def test_the_everyday_answers_typed_answer_the_question_and_anything_else_drops_it(typed: str) -> None:
    c = Confirmation()
    c.heard("go to the beta desk", 0.05)
    d = c.typed(typed)
    assert c.pending is None
    if typed in TYPED_OTHER:
        assert d is None  # said as typed
    else:
        assert d is not None and d.act == ("go to the beta desk" if typed in TYPED_YES else None)
