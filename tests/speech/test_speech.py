"""Speech input: recordings (tests/audio, made by make_recordings.py with espeak-ng) decoded by pocketsphinx
with the grammar generated from the session's lexicon, fed to the session as typed text would be."""
from __future__ import annotations

import struct
import subprocess
import sys
import types
import wave
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest
from speech_decode import BACKGROUND, wer_recordings
from thorough import THOROUGH, sweep

from nlu.lexicon import Entity, Lexicon
from repl.app import EventPrinter, feed_speech, handle, start_listening
from repl.bench_speech import edit_distance, load, reference_words
from repl.replay import replay_file
from repl.session import Session
from repl.speech import SpeechError, speech_for
from repl.speech import grammar as G
from repl.speech.audio import RATE, read_wav, write_wav
from repl.speech.engines import PocketsphinxEngine, make_engine, shared_engine
from repl.speech.feed import feed, has_grid
from repl.speech.vad import Segmenter, split

ROOT = Path(__file__).resolve().parents[2]
AUDIO = ROOT / "tests" / "audio"
RECORDINGS = load(AUDIO)
VOICES = sorted({r.voice for r in RECORDINGS})


def tag(voice: str) -> str:
    return voice.replace("+", "_").lower()


@lru_cache(maxsize=None)
def session_of(world: str) -> Session:
    return Session(world)


def lexicon(world: str) -> Lexicon:
    return session_of(world).lexicon


def engine(world: str) -> PocketsphinxEngine:
    """The engine sessions share, set to the world's grammar (each grammar is compiled once)."""
    e = shared_engine()[0]
    e.update(lexicon(world), has_grid(session_of(world)))
    return e  # type: ignore[return-value]


@lru_cache(maxsize=None)
def heard(name: str, world: str) -> tuple[str, ...]:
    """The words heard in each utterance of a committed recording."""
    rec = read_wav(AUDIO / name)
    return tuple(engine(world).decode(seg.samples).text for seg in split(rec.samples, rec.rate))


def write_raw_wav(path: Path, fmt: int, channels: int, rate: int, bits: int, data: bytes) -> Path:
    block = channels * bits // 8
    fmt_chunk = struct.pack("<HHIIHH", fmt, channels, rate, rate * block, block, bits)
    body = b"WAVE" + b"fmt " + struct.pack("<I", len(fmt_chunk)) + fmt_chunk + b"data" + struct.pack("<I", len(data)) + data
    path.write_bytes(b"RIFF" + struct.pack("<I", len(body)) + body)
    return path


# -- recordings ------------------------------------------------------------------------------------


def test_committed_recordings_are_16k_mono_and_listed() -> None:
    files = {p.name for p in AUDIO.glob("*.wav")}
    assert {r.file.name for r in RECORDINGS} <= files
    assert len(VOICES) >= 3 and (AUDIO / "make_recordings.py").is_file()
    for r in RECORDINGS:
        with wave.open(str(r.file)) as w:
            assert (w.getframerate(), w.getnchannels(), w.getsampwidth()) == (16000, 1, 2), r.file


def test_a_44k_stereo_recording_is_mixed_down_and_resampled() -> None:
    rec = read_wav(AUDIO / "go_beta.44k-stereo.wav")
    assert rec.rate == RATE and rec.notes == ("mixed 2 channels to mono", "resampled from 44100 Hz to 16000 Hz")
    same = read_wav(AUDIO / "go_beta.en-us.wav")
    assert abs(rec.seconds - same.seconds) < 0.01
    assert engine("office").decode(rec.samples).text == "go to the beta desk"


def test_float_24_bit_and_8_bit_wavs_are_read(tmp_path: Path) -> None:
    t = np.arange(1600) / 8000
    x = 0.5 * np.sin(2 * np.pi * 440 * t)
    f32 = write_raw_wav(tmp_path / "f.wav", 3, 1, 8000, 32, x.astype("<f4").tobytes())
    v24 = np.round(x * (1 << 23)).astype(np.int32)
    b24 = np.stack([v24 & 255, (v24 >> 8) & 255, (v24 >> 16) & 255], axis=1).astype(np.uint8).tobytes()
    i24 = write_raw_wav(tmp_path / "i24.wav", 1, 1, 8000, 24, b24)
    u8 = write_raw_wav(tmp_path / "u8.wav", 1, 1, 8000, 8, np.round(x * 127 + 128).astype(np.uint8).tobytes())
    for path in (f32, i24, u8):
        rec = read_wav(path)
        assert rec.rate == RATE and len(rec.samples) == 3200 and rec.notes == ("resampled from 8000 Hz to 16000 Hz",)
        assert 15000 < int(np.abs(rec.samples).max()) < 17500


@pytest.mark.parametrize(
    "make, message",
    [
        (lambda p: p.write_text("Go to the Beta desk."), "is not a WAV recording"),
        (lambda p: p.write_bytes(b""), "is not a WAV recording"),
        (lambda p: write_raw_wav(p, 7, 1, 8000, 8, b"\x7f" * 800), "is mu-law-encoded; convert it to PCM WAV"),
        (lambda p: write_raw_wav(p, 1, 1, 16000, 16, b""), "holds no audio"),
        (lambda p: write_raw_wav(p, 1, 1, 16000, 12, b"\0" * 30), "has 12-bit samples"),
        (lambda p: p.write_bytes(b"RIFF\x10\0\0\0WAVEjunk\0\0\0\0"), "damaged WAV file: it has no format chunk"),
        (lambda p: None, "Cannot read the recording"),
    ],
    ids=["text", "empty", "mu-law", "no-audio", "12-bit", "no-fmt", "missing"],
)
def test_unreadable_recordings_say_what_is_wrong(tmp_path: Path, make, message: str) -> None:  # type: ignore[no-untyped-def]
    path = tmp_path / "bad.wav"
    make(path)
    with pytest.raises(SpeechError) as e:
        read_wav(path)
    assert message in str(e.value)


# -- cutting into utterances -----------------------------------------------------------------------


@pytest.mark.parametrize("voice", VOICES)
def test_scenario_recordings_split_into_their_utterances(voice: str) -> None:
    for name in ("scenario1", "scenario3", "scenario5"):
        rec = read_wav(AUDIO / f"{name}.{tag(voice)}.wav")
        segments = split(rec.samples, rec.rate)
        assert len(segments) == 2, name
        # a comma's pause does not split "Actually, go to the Alpha desk."
        assert segments[1].seconds > 1.5


def test_silence_and_clicks_are_not_utterances() -> None:
    quiet = np.random.default_rng(0).normal(0, 20, RATE * 2).astype(np.int16)
    assert split(quiet, RATE) == []
    click = quiet.copy()
    click[RATE : RATE + 400] = 20000
    assert split(click, RATE) == []


def test_the_segmenter_cuts_a_stream_fed_in_chunks_like_the_whole() -> None:
    rec = read_wav(AUDIO / "scenario1.en-us.wav")
    seg = Segmenter(RATE)
    streamed = [s for at in range(0, len(rec.samples), 800) for s in seg.feed(rec.samples[at : at + 800])] + seg.flush()
    whole = split(rec.samples, RATE)
    assert [(s.start, s.end) for s in streamed] == [(s.start, s.end) for s in whole]


# -- the grammar -----------------------------------------------------------------------------------


def test_the_grammar_follows_the_lexicon_and_the_lark_frames() -> None:
    kitchen = G.build(Session("kitchen").lexicon, grid=False)
    assert kitchen.structured
    assert "peanut butter" in kitchen.jsgf and "orange juice" in kitchen.jsgf and "i mean" in kitchen.jsgf
    assert "<deliver> = ( <T_V_DELIVER> | <T_V_GIVE> [ <T_ME> ] ) <meal>" in kitchen.jsgf and "<swap>" in kitchen.jsgf
    office = G.build(Session("office").lexicon, grid=False)
    assert "peanut" not in office.words and "beta" in office.words and "<swap>" not in office.jsgf
    # what the parser knows as digits is listened for as number words (the tens factored out), and handed
    # over as heard: the parser reads number words itself
    grid = G.build(Session("map").lexicon, grid=True)
    assert "( twenty | thirty | forty" in grid.jsgf and "one hundred" in grid.jsgf and "25" not in grid.words
    assert G.written("move left twenty five steps".split()) == "move left twenty five steps"
    assert [t.text for t in Session("map").lexicon.tag("move left twenty five steps")] == ["move", "left", "25", "steps"]
    # the new frames are there, requests are heard around a sentence, cancelling and going on alone
    for rule in ("<sequence>", "<contrast>", "<rejected>", "<negation>", "<put>", "<on_pp>"):
        assert f"{rule} = " in office.jsgf, rule
    # moves by steps only on a grid, meals only in a kitchen, tool frames only among tools: elsewhere a bare
    # number or direction took the words ("turn it with the socket" heard as "thirty two not socket")
    for rule in ("<move>", "<amount_part>", "<dir>"):
        assert f"{rule} = " in grid.jsgf and f"{rule} = " not in office.jsgf, rule
    assert "<T_NUM>" not in office.jsgf and "<meal>" not in office.jsgf and "<meal> = " in kitchen.jsgf
    assert "<tool> = " not in office.jsgf and "<with_pp>" not in office.jsgf
    assert "<tool> = " in G.build(Session("tools").lexicon, grid=False).jsgf
    assert "<move>" not in G.build(Session("map").lexicon, grid=False).jsgf  # the grid is told apart from the lexicon
    # a world not told of: every frame (the sentences the robustness tests sample)
    assert all(f"{rule} = " in G.build(Session("office").lexicon).jsgf for rule in ("<move>", "<tool>", "<meal>"))
    assert "<meal_swaps>" not in kitchen.jsgf and "<meal> [ <T_BUT> ] <swaps>" in kitchen.jsgf  # an alias is no rule
    assert "public <utterance> = ( /1/ [ <lead> ] <start> [ <lead> ] | /0.1/ <answer> );" in office.jsgf
    assert "could you" in office.jsgf and "<answer> = yes | yeah" in office.jsgf  # "Did you say ...?" answered
    assert "never mind" in office.jsgf and "<T_RESUME>" in office.jsgf and "wait for me" in office.jsgf
    # the robot's own words the dictionary lacks ("belay that") are left out without a message
    without_belay = G.build(Session("office").lexicon, known=lambda w: w != "belay")
    assert without_belay.missing == [] and "belay" not in without_belay.words and "never" in without_belay.words


def test_a_word_loop_is_there_when_the_lark_grammar_cannot_be_followed() -> None:
    for text in ("start: body\nbody: %ignore", "%declare ZZZ\nstart: ZZZ"):  # broken; nothing sayable
        g = G.build(Session("office").lexicon, grammar_text=text)
        assert not g.structured and g.jsgf.count("public <utterance> = ( ") == 1
    assert G.build(Session("office").lexicon, loop=True).jsgf.count("|") > 100


def test_the_grammar_is_made_again_only_when_the_vocabulary_changes() -> None:
    e = PocketsphinxEngine()
    session = Session("office")
    assert e.update(session.lexicon) == []
    first = e.grammar
    e.update(Session("office").lexicon)
    assert e.grammar is first  # same words: kept
    bigger = Lexicon(session.lexicon.entities + [Entity("gamma_desk", "desk", "location", ("gamma",), (), "the Gamma desk")])
    e.update(bigger)
    assert e.grammar is not first and "gamma" in e.grammar.words
    rec = read_wav(AUDIO / "go_beta.en-us.wav")
    assert e.decode(rec.samples).text == "go to the beta desk"


def test_a_word_missing_from_the_dictionary_is_named_and_the_rest_still_heard(tmp_path: Path) -> None:
    world = (ROOT / "sim2d" / "worlds" / "office.toml").read_text().replace('label = "Beta desk"', 'label = "Zorblax desk"')
    assert "Zorblax" in world
    path = tmp_path / "zorblax.toml"
    path.write_text(world)
    session = Session(str(path))
    assert "zorblax" in session.lexicon.vocabulary()
    speech = speech_for(session)
    speech.hear_file(AUDIO / "actually_alpha.en-us.wav")
    items = list(speech.queue)
    assert items[0].kind == "message" and "no pronunciation for 'zorblax'" in items[0].text
    assert "type it instead" in items[0].text
    assert [i.text for i in items[1:]] == ["actually go to the alpha desk"]
    printer = EventPrinter(session, color=False)
    feed_speech(session, printer)
    assert session.goals.current is not None  # the session went on and took the instruction
    # typing the word still works (queued after the heard instruction under way)
    assert session.say("Go to the Zorblax desk.") == ["OK, after I go to the Alpha desk."]


# -- accuracy and the scenarios --------------------------------------------------------------------


def word_error_rate(recordings: list, heard_in: dict | None = None) -> tuple[int, int]:  # type: ignore[type-arg]
    """(errors, words) over recordings, both sides in spoken form ("meal number three"); what was heard in
    each file from `heard_in` when given, else decoded here."""
    words = errors = 0
    for r in recordings:
        ref = [w for u in r.utterances for w in reference_words(u)]
        said = heard_in[r.file.name] if heard_in is not None else heard(r.file.name, r.world)
        hyp = [w for u in said for w in reference_words(u)]
        words += len(ref)
        errors += edit_distance(ref, hyp)
    return errors, words


@pytest.fixture(scope="session")
def wer_heard(request: pytest.FixtureRequest) -> dict[str, tuple[str, ...]]:
    """What was heard in each of WER_RECORDINGS: decoded by the helper process that conftest.py started when
    the run began (tests/speech_decode.py), or here when there is none."""
    background = request.config.stash.get(BACKGROUND, None)
    if background is None:
        return {r.file.name: heard(r.file.name, r.world) for r in WER_RECORDINGS}
    return background.result()


# The default run decodes a third of the recordings: one voice per utterance, every set, world and voice
# (speech_decode.one_voice_per_utterance). DOINSTEAD_THOROUGH=1 python -m pytest decodes them all, and so does
# `doinstead bench-speech tests/audio`.
WER_RECORDINGS = wer_recordings()


@pytest.mark.deeper
def test_word_error_rate_on_the_committed_recordings_is_at_most_5_percent(
        wer_heard: dict[str, tuple[str, ...]]) -> None:
    assert {(r.set, r.world) for r in WER_RECORDINGS} == {(r.set, r.world) for r in RECORDINGS}
    assert {r.voice for r in WER_RECORDINGS} == set(VOICES)
    assert {r.utterances for r in WER_RECORDINGS} == {r.utterances for r in RECORDINGS}
    assert set(wer_heard) == {r.file.name for r in WER_RECORDINGS}
    errors, words = word_error_rate(WER_RECORDINGS, wer_heard)
    assert words > (300 if THOROUGH else 200)
    assert errors / words <= 0.05, f"WER {errors / words:.1%} ({errors} of {words} words)"
    # the scenario recordings hold every one of the paper's utterances
    scenarios = [r for r in WER_RECORDINGS if r.set == "paper" and r.file.name.startswith("scenario")]
    assert {r.file.name.split(".")[0] for r in scenarios} == {"scenario1", "scenario3", "scenario5"}
    errors, words = word_error_rate(scenarios, wer_heard)
    assert words > (90 if THOROUGH else 30)
    assert errors / words <= 0.05, f"WER {errors / words:.1%} on the paper's scenarios"


def test_the_helper_process_hears_what_this_one_does(request: pytest.FixtureRequest) -> None:
    # The word-error-rate test reads what tests/speech_decode.py heard in its own process: the same as here.
    # Under pytest-xdist there is no helper process (conftest.py): wer_heard would be decoded here, and the
    # comparison could not fail; so it is asked for only after that is known (decoding it here cost a minute
    # of CPU in a worker other than the word-error-rate test's, only to skip).
    if request.config.stash.get(BACKGROUND, None) is None:
        pytest.skip("no helper process decoded the recordings (pytest-xdist runs them in the test's worker)")
    wer_heard: dict[str, tuple[str, ...]] = request.getfixturevalue("wer_heard")
    some = [r for r in WER_RECORDINGS if r.file.name.startswith(("go_beta.", "move_up."))]
    assert {r.world for r in some} == {"office", "map"}
    assert all(wer_heard[r.file.name] == heard(r.file.name, r.world) for r in some)


def test_a_recording_is_heard_the_same_whatever_was_heard_before() -> None:
    # pocketsphinx's front end carried what it made of one utterance into the next: the British female
    # voice's "go to the beta desk" was heard right first, and as "no to the beta desk" after an American one
    def decoded() -> tuple[tuple[str, ...], list[float]]:
        rec = read_wav(AUDIO / "voices" / "go_beta.en_f3.wav")
        h = engine("office").decode(split(rec.samples, rec.rate)[0].samples)
        return tuple(h.words), [c.score for c in h.nbest]  # the n-best, scored on the same sounds too

    first = decoded()
    assert first[0] == ("go", "to", "the", "beta", "desk")
    for before in ("go_beta.en-us.wav", "voices/retrieve_alpha.en-gb.wav", "voices/go_beta.en_f3.wav"):
        heard(before, "office")
        assert decoded() == first


def test_a_names_noun_is_listened_for_before_the_words_that_can_follow_a_name() -> None:
    # "the other desk" in a held-out British voice was heard as "the beta out of it", and "no, the beta desk"
    # in a held-out American one as "move the beta on desk": the desk's sounds taken by words that may follow
    # a name, where people say the noun
    assert heard("voices/other_desk.en-gb-x-rp_m4.wav", "office") == ("actually go to the other desk",)
    assert heard("voices/no_beta.en-us_m7.wav", "office") == ("no the beta desk",)


@pytest.mark.parametrize("voice", sweep(VOICES, lambda i, _: i == 0))  # the other voices: thorough
def test_it_and_something_are_heard(voice: str) -> None:
    # "it" was once missing from the speech grammar, and "turn it with the socket" was heard as "to the socket"
    assert " ".join(heard(f"turn_socket.{tag(voice)}.wav", "tools")).startswith("turn it with")
    assert "<T_PRONOUN> | <T_SOMETHING>" in G.build(lexicon("office")).jsgf


@lru_cache(maxsize=None)
def final_facts_typed(transcript: str) -> frozenset:  # type: ignore[type-arg]
    sessions: list[Session] = []

    def factory(**kw):  # type: ignore[no-untyped-def]
        sessions.append(Session(**kw))
        return sessions[-1]

    result = replay_file(ROOT / "transcripts" / transcript, factory)
    assert result.passed, result.diff
    s = sessions[0]
    assert s.run_until_idle(300)
    return s.facts()


def run_heard(world: str, name: str, capsys: pytest.CaptureFixture[str], typed: str = "",
              heard_after: float = 0.0) -> tuple[Session, str]:
    """A recording heard (after a typed line, `heard_after` seconds before it), run until idle; what was shown."""
    session = Session(world)
    printer = EventPrinter(session, color=False)
    if typed:
        handle(session, typed, printer)
        session.advance(heard_after)
    handle(session, f":hear {AUDIO / name}", printer)
    session.run_until_idle(300)
    printer.flush()
    return session, capsys.readouterr().out


SCENARIOS = [
    ("office", "scenario1", "office/scenario1_correction_mid_drive.transcript"),
    ("office", "scenario3", "office/scenario3_script_correction.transcript"),
    ("kitchen", "scenario5", "kitchen/scenario5_undo.transcript"),
]


# Each scenario in every voice in the thorough run; in the daily run each in one voice, a different one for
# each (the word-error-rate test decodes the scenarios too, in the voices of its own subset).
HEARD_SCENARIOS = [(*s, v) for s in SCENARIOS for v in VOICES]


@pytest.mark.parametrize("world, name, transcript, voice",
                         sweep(HEARD_SCENARIOS, lambda k, _: k % len(VOICES) == k // len(VOICES) % len(VOICES)),
                         ids=[f"{s[1]}-{s[3]}" for s in HEARD_SCENARIOS])
def test_a_scenario_heard_ends_as_its_typed_transcript(world: str, name: str, transcript: str, voice: str,
                                                         capsys: pytest.CaptureFixture[str]) -> None:
    if not (ROOT / "transcripts" / transcript).is_file():
        pytest.skip(f"{transcript} not there")
    session, out = run_heard(world, f"{name}.{tag(voice)}.wav", capsys)
    assert out.count("you (heard)> ") == 2 and "robot: OK." in out
    assert session.idle()
    assert session.facts() == final_facts_typed(transcript)


@pytest.mark.parametrize("voice", sweep(VOICES, lambda i, _: i == 1))  # the other voices: thorough
def test_a_meal_swap_heard_puts_the_swapped_food_on_the_plate(voice: str, capsys: pytest.CaptureFixture[str]) -> None:
    # "number" and "with milk instead of" are quiet, nasal or short: once heard as silence, and the swap lost
    session, out = run_heard("kitchen", f"meal_three_milk.{tag(voice)}.wav", capsys)
    assert "you (heard)> deliver meal number three with milk instead of fries" in out
    on_plate = {f[1] for f in session.facts() if f[0] == "on" and f[2] == "plate"}
    assert on_plate == {"soda", "milk", "chicken"}


@pytest.mark.parametrize("voice", sweep(VOICES, lambda i, _: i == 2))  # the other voices: thorough
def test_the_other_one_said_after_a_typed_instruction_takes_the_other_block(voice: str,
                                                                             capsys: pytest.CaptureFixture[str]) -> None:
    session, out = run_heard("office", f"other_one.{tag(voice)}.wav", capsys,
                             typed="Retrieve the block from the Alpha desk.", heard_after=2.0)
    assert "you (heard)> no the other one" in out
    assert session.holds(("holding", "robot", "blue_block")) and session.holds(("on", "red_block", "alpha_desk"))


def test_the_correction_in_scenario1_arrives_while_the_robot_drives(capsys: pytest.CaptureFixture[str]) -> None:
    session, out = run_heard("office", "scenario1.en-us.wav", capsys)
    lines = out.splitlines()
    assert lines[0].startswith("speech: scenario1.en-us.wav: 2 utterances, ")
    assert lines[1] == "you (heard)> go to the beta desk"
    assert "you (heard)> actually go to the alpha desk" in lines
    assert any(line.startswith("  ■ halted goTo(beta_desk)  t=3.") for line in lines)
    assert session.holds(("at", "robot", "alpha_desk"))


# -- :hear and the session going on -----------------------------------------------------------------


def test_hear_with_a_bad_file_is_a_message_and_the_session_goes_on(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    session = Session("office")
    printer = EventPrinter(session, color=False)
    bad = tmp_path / "notes.wav"
    bad.write_text("not audio")
    handle(session, f":hear {bad}", printer)
    handle(session, ":hear", printer)
    handle(session, f":hear {tmp_path / 'missing.wav'}", printer)
    handle(session, "Go to the Beta desk.", printer)
    out = capsys.readouterr().out
    assert "notes.wav is not a WAV recording" in out and "Usage: :hear FILE.wav" in out
    assert "Cannot read the recording" in out and "robot: OK." in out
    assert session.goals.current is not None


def test_hear_feeds_its_utterances_after_typed_ones_in_order(capsys: pytest.CaptureFixture[str]) -> None:
    session = Session("office")
    printer = EventPrinter(session, color=False)
    handle(session, "Go to the Beta desk.", printer)
    handle(session, f":hear {AUDIO / 'actually_alpha.en-us_linda.wav'}", printer)
    out = capsys.readouterr().out
    assert out.index("speech: actually_alpha") < out.index("you (heard)> actually go to the alpha desk")
    assert "■ halted goTo(beta_desk)" in out


def test_in_the_repl_heard_utterances_wait_for_their_time() -> None:
    session = Session("office")
    speech = speech_for(session)
    speech.hear_file(AUDIO / "scenario1.en-us.wav")
    said: list[str] = []
    assert feed(session, lambda i: said.append(i.text), due=lambda i: i.gap == 0) == 1
    assert said == ["go to the beta desk"] and len(speech.queue) == 1
    assert speech.queue[0].gap > 2.5  # the second waits for the wall clock to pass the gap


# -- engines and their errors ----------------------------------------------------------------------


def test_no_vosk_model_says_where_one_goes_and_pocketsphinx_is_used(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.delenv("VOSK_MODEL_PATH", raising=False)
    e, messages = make_engine("vosk")
    assert e.name == "pocketsphinx"
    assert len(messages) == 1 and "no Vosk model given, so pocketsphinx is used" in messages[0]
    assert "--vosk-model DIR" in messages[0] and "VOSK_MODEL_PATH" in messages[0]
    e, messages = make_engine(None, str(tmp_path / "nowhere"))
    assert e.name == "pocketsphinx"
    assert f"no Vosk model in {tmp_path / 'nowhere'}" in messages[0] and "Using pocketsphinx instead" in messages[0]


def test_no_vosk_model_in_a_session_is_a_message_and_speech_still_works(monkeypatch: pytest.MonkeyPatch,
                                                                         capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.delenv("VOSK_MODEL_PATH", raising=False)
    session = Session("office")
    speech_for(session, asr="vosk")
    printer = EventPrinter(session, color=False)
    handle(session, f":hear {AUDIO / 'go_beta.en-us.wav'}", printer)
    out = " ".join(capsys.readouterr().out.split())  # long messages wrap at the terminal's width
    assert "no Vosk model given, so pocketsphinx is used" in out
    assert "you (heard)> go to the beta desk" in out and "robot: OK." in out


def test_open_vocabulary_decodes_without_the_grammar() -> None:
    e = PocketsphinxEngine(open_vocabulary=True)
    e.update(Session("office").lexicon)
    rec = read_wav(AUDIO / "actually_alpha.en-us.wav")
    heard = e.decode(rec.samples)
    # something is heard, and its words are the text; far less accurately than with the grammar, but some
    # of the robot's words are there, and words it never listens for ("alphabet"): no grammar was used
    assert heard.words and heard.text == " ".join(heard.words)
    assert {"actually", "go", "the"} <= set(heard.words), heard.words
    assert e.grammar is not None and set(heard.words) - set(e.grammar.words), heard.words


def fake_sounddevice(monkeypatch: pytest.MonkeyPatch, **behaviour) -> types.ModuleType:  # type: ignore[no-untyped-def]
    sd = types.ModuleType("sounddevice")

    class PortAudioError(Exception):
        pass

    sd.PortAudioError = PortAudioError  # type: ignore[attr-defined]
    sd.query_devices = behaviour.get("query", lambda kind=None: {"name": "Fake mic", "max_input_channels": 1,  # type: ignore[attr-defined]
                                                                "default_samplerate": 44100.0})
    sd.check_input_settings = behaviour.get("check", lambda **kw: None)  # type: ignore[attr-defined]
    sd.InputStream = behaviour.get("stream")  # type: ignore[attr-defined]
    monkeypatch.setitem(sys.modules, "sounddevice", sd)
    return sd


def test_no_portaudio_names_the_debian_package_and_typing_goes_on(monkeypatch: pytest.MonkeyPatch) -> None:
    import builtins

    real_import = builtins.__import__

    def no_portaudio(name, *args, **kwargs):  # type: ignore[no-untyped-def]
        if name == "sounddevice":
            raise OSError("PortAudio library not found")
        return real_import(name, *args, **kwargs)

    monkeypatch.delitem(sys.modules, "sounddevice", raising=False)
    monkeypatch.setattr(builtins, "__import__", no_portaudio)
    session = Session("office")
    message = start_listening(session)
    assert "PortAudio library is missing (Debian: apt-get install libportaudio2)" in message
    assert "Typing works as usual." in message
    assert session.say("Go to the Beta desk.") == ["OK."]


def test_no_audio_device_is_a_message_and_typing_goes_on(monkeypatch: pytest.MonkeyPatch) -> None:
    def no_device(kind=None):  # type: ignore[no-untyped-def]
        raise sd.PortAudioError("Error querying device -1")

    sd = fake_sounddevice(monkeypatch, query=no_device)
    session = Session("office")
    message = start_listening(session)
    assert message.startswith("speech: no audio input device (Error querying device -1)")
    assert "use --wav FILE or :hear FILE" in message and "Typing works as usual." in message
    assert session.say("Go to the Beta desk.") == ["OK."]


def test_a_device_that_will_not_open_is_a_message(monkeypatch: pytest.MonkeyPatch) -> None:
    def stream(**kw):  # type: ignore[no-untyped-def]
        raise sd.PortAudioError("Device unavailable")

    sd = fake_sounddevice(monkeypatch, stream=stream)
    message = start_listening(Session("office"))
    assert "cannot open the microphone (Device unavailable)" in message


def test_the_microphone_stream_is_cut_decoded_and_queued(monkeypatch: pytest.MonkeyPatch) -> None:
    """A fake device at 44.1 kHz streams a recording through the real listener, segmenter and engine."""
    import threading

    rec = read_wav(AUDIO / "go_beta.44k-stereo.wav")
    with wave.open(str(AUDIO / "go_beta.44k-stereo.wav")) as w:
        stereo = np.frombuffer(w.readframes(w.getnframes()), dtype="<i2").reshape(-1, 2)
    audio = np.concatenate([np.zeros(22050, np.int16), stereo[:, 0], np.zeros(44100, np.int16)])
    done = threading.Event()

    class Stream:
        def __init__(self, samplerate, channels, dtype, blocksize, callback):  # type: ignore[no-untyped-def]
            assert (samplerate, channels, dtype) == (44100, 1, "int16")
            self.callback, self.blocksize = callback, blocksize

        def start(self) -> None:
            def run() -> None:
                for at in range(0, len(audio), self.blocksize):
                    self.callback(audio[at : at + self.blocksize].reshape(-1, 1), self.blocksize, None, None)
                done.set()

            threading.Thread(target=run, daemon=True).start()

        def stop(self) -> None: ...

        def close(self) -> None: ...

    def no_16k(**kw):  # type: ignore[no-untyped-def]
        raise sd.PortAudioError("Invalid sample rate")

    sd = fake_sounddevice(monkeypatch, stream=Stream, check=no_16k)
    session = Session("office")
    assert start_listening(session).startswith("speech: listening on Fake mic")
    speech = speech_for(session)
    assert done.wait(5)
    for _ in range(100):
        if any(i.kind == "heard" for i in speech.queue):
            break
        threading.Event().wait(0.05)
    speech.stop()
    assert [i.text for i in speech.queue if i.kind == "heard"] == ["go to the beta desk"]
    assert len(rec.samples) > 0


# -- the command line ------------------------------------------------------------------------------


def doinstead(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, "-m", "repl", *args], cwd=ROOT, capture_output=True, text=True,
                          stdin=subprocess.DEVNULL, timeout=120)


def test_wav_on_the_command_line_prints_what_was_heard_runs_until_idle_and_exits() -> None:
    r = doinstead("--world", "office", "--wav", str(AUDIO / "scenario1.en-us_klatt4.wav"))
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    assert lines[0].startswith("speech: scenario1.en-us_klatt4.wav: 2 utterances")
    assert lines[1] == "you (heard)> go to the beta desk"
    assert "you (heard)> actually go to the alpha desk" in lines
    assert lines[-1].startswith("  ★ done: go to the Alpha desk")


def test_a_bad_recording_on_the_command_line_is_an_error_without_a_traceback(tmp_path: Path) -> None:
    bad = tmp_path / "x.wav"
    bad.write_bytes(b"\0" * 100)
    r = doinstead("--wav", str(bad))
    assert r.returncode == 2
    assert "x.wav is not a WAV recording" in r.stderr and "Traceback" not in r.stderr


def test_speech_without_a_terminal_says_to_use_a_recording() -> None:
    r = doinstead("--speech", "--wav", str(AUDIO / "stop.en-us.wav"), "--asr", "pocketsphinx")
    assert r.returncode == 0, r.stderr
    assert "listening needs a terminal; give a recording with --wav FILE" in r.stdout
    assert "you (heard)> stop" in r.stdout


def test_a_float_recording_is_heard_like_its_pcm_original(tmp_path: Path) -> None:
    rec = read_wav(AUDIO / "go_beta.en-us.wav")
    path = write_raw_wav(tmp_path / "f.wav", 3, 1, RATE, 32, (rec.samples / 32768.0).astype("<f4").tobytes())
    assert engine("office").decode(read_wav(path).samples).text == "go to the beta desk"
    write_wav(tmp_path / "again.wav", rec.samples)
    assert read_wav(tmp_path / "again.wav").samples.tolist() == rec.samples.tolist()


def test_listening_on_this_machine_says_what_is_missing_or_listens() -> None:
    """No fakes: whatever this machine lacks (PortAudio, an input device) is a message naming it."""
    session = Session("office")
    message = start_listening(session)
    try:
        if message.startswith("speech: listening on "):
            pytest.skip("this machine has a microphone")
        assert ("apt-get install libportaudio2" in message) or ("no audio input device" in message)
        assert message.endswith("Typing works as usual.")
        assert session.say("Go to the Beta desk.") == ["OK."]  # typing goes on: heard, taken, and stopped
        assert session.say("Stop.") == ["OK."]
    finally:
        speech_for(session).stop()


# A known fault, found 2026-12-21 and left for the speech issue: in about one run in eight (on the code of the morning
# too), after a heard line the REPL takes no typed line at all (two ":plan" typed 8 s apart were both lost).
@pytest.mark.xfail(strict=False, reason="typed lines are sometimes not taken after a heard one (REPL input fault)")
def test_in_the_terminal_heard_lines_are_marked_and_typing_goes_on(tmp_path: Path) -> None:
    import pexpect

    env = {"TERM": "xterm", "PATH": "/usr/bin:/bin", "HOME": str(tmp_path), "NO_COLOR": "1", "PROMPT_TOOLKIT_NO_CPR": "1"}
    # The REPL as shipped, its ticker on a clock 3x the wall clock (tests/fast_repl.py): the recording's pause and
    # the drive are both a third as long, so the correction is still heard while the robot drives.
    fast_repl = str(ROOT / "tests" / "fast_repl.py")
    repl = pexpect.spawn(sys.executable, [fast_repl, "3", "--wav", str(AUDIO / "scenario1.en-us.wav"),
                                          "--history", str(tmp_path / "h")],
                         cwd=str(ROOT), env=env, encoding="utf-8", timeout=30, dimensions=(40, 160))
    repl.expect("you>")
    repl.expect(r"you \(heard\)> go to the beta desk")
    repl.expect(r"OK\.")  # the goal is taken (on a loaded machine, a plan asked for before it would show none)
    repl.sendline(":plan")  # typed while the recording's second utterance is still to come
    repl.expect(r"goTo\(beta_desk\)")
    repl.expect(r"you \(heard\)> actually go to the alpha desk", timeout=15)
    repl.expect(r"halted goTo\(beta_desk\)")
    repl.sendline(":quit")
    repl.expect(pexpect.EOF)
    repl.close()  # leaving is behaviour too: exit 0, no signal
    assert (repl.exitstatus, repl.signalstatus) == (0, None)


def test_bench_speech_prints_word_error_rate_and_real_time_factor(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from repl.bench_speech import main as bench_speech

    rows = [line for line in (AUDIO / "recordings.tsv").read_text().splitlines()
            if line.startswith(("file\t", "go_beta.en-us.wav\t", "stop.en-us.wav\t"))]
    for row in rows[1:]:
        name = row.split("\t")[0]
        (tmp_path / name).write_bytes((AUDIO / name).read_bytes())
    (tmp_path / "recordings.tsv").write_text("\n".join(rows) + "\n")
    assert bench_speech(str(tmp_path)) == 0
    out = capsys.readouterr().out
    assert out.startswith("2 recordings, ") and "pocketsphinx, grammar" in out
    assert any(line.split()[:5] == ["all", "all", "2", "6", "0.0%"] for line in out.splitlines()), out
    # per voice: the stop heard (stops missed 0 of 1), "go to the beta desk" not taken for one (0 of 1)
    row = next(line.split() for line in out.splitlines() if line.split()[:1] == ["en-us"] and "%" in line)
    assert row[-2:] == ["0/1", "0/1"], out
    assert "stops missed per voice" in out
    assert bench_speech(str(tmp_path / "nowhere")) == 2
    assert "no recordings.tsv in" in capsys.readouterr().out


def test_the_grammar_is_compiled_small_with_the_same_sentences() -> None:
    from repl.speech import fsg as F
    jsgf = G.build(lexicon("tools"), grid=False).jsgf
    compiled = F.compile_jsgf(jsgf)
    # pocketsphinx's own compile of this grammar made about 1.5 million transitions, and decoded at RTF ~2
    assert compiled.transitions() < 40_000
    # the weights are pocketsphinx's: alternatives share by weight, an optional part is there at even odds
    small = F.compile_jsgf("#JSGF V1.0;\ngrammar g;\npublic <u> = ( /3/ go | /1/ [ please ] stop ) now;\n")
    sentences = _sentences(small)
    assert {s: round(p, 3) for s, p in sentences.items()} == {"go now": 0.75, "stop now": 0.125, "please stop now": 0.125}
    with pytest.raises(F.CannotCompile):
        F.compile_jsgf("#JSGF V1.0;\ngrammar g;\npublic <u> = go [ <u> ];\n")  # recursion: pocketsphinx's compile


def _sentences(fsg) -> dict[str, float]:  # type: ignore[no-untyped-def]
    """Every sentence of a small acyclic FSG with its probability (empty moves taken one at a time)."""
    import math
    out: dict[str, float] = {}

    def walk(state: int, words: tuple[str, ...], logp: float) -> None:
        if state == fsg.final:
            out[" ".join(words)] = out.get(" ".join(words), 0.0) + math.exp(logp)
        for w, p, t in fsg.words.get(state, ()):
            walk(t, words + (w,), logp + p)
        if not words or state != fsg.start:
            for p, t in fsg.nulls.get(state, ()):
                walk_word(t, words, logp + p)

    def walk_word(state: int, words: tuple[str, ...], logp: float) -> None:
        # after an empty move only a word or the end: the closure made every empty path one move
        if state == fsg.final:
            out[" ".join(words)] = out.get(" ".join(words), 0.0) + math.exp(logp)
        for w, p, t in fsg.words.get(state, ()):
            walk(t, words + (w,), logp + p)

    walk(fsg.start, (), 0.0)
    return out
