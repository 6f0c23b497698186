"""Hostile recordings and speech's error handling (issue 13): `:hear` and `--wav` refuse what is not a regular
file, bound the size and the duration and time out, each with one message naming the path; an exception
nobody expects is reported, not swallowed, nor taken for a world that is missing or a grammar being
edited; `--vosk-model` given before `bench-speech` reaches the bench.

Every test here runs under `bounded`: code that reads whatever it is given would block on a named pipe or
fill the memory from /dev/zero, so an alarm and an address-space limit turn either into a failure."""
from __future__ import annotations

import os
import resource
import signal
import struct
import sys
import types
from pathlib import Path
from typing import Callable, Iterator

import numpy as np
import pytest

from repl.app import EventPrinter, handle
from repl.session import Session
from repl.speech import SpeechError, speech_for
from repl.speech import feed as F
from repl.speech import grammar as G
from repl.speech.audio import read_wav

AUDIO = Path(__file__).resolve().parents[1] / "audio"
GiB = 1 << 30


@pytest.fixture(autouse=True)
def bounded() -> Iterator[None]:
    """At most 20 s (SIGALRM interrupts a blocking open) and 2 GiB more address space (a read of /dev/zero
    or of a 50 GB file is a MemoryError, not a machine out of memory)."""

    def hung(signum: int, frame: object) -> None:
        raise TimeoutError("still waiting after 20 s: the test hung")

    previous = signal.signal(signal.SIGALRM, hung)
    signal.alarm(20)
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    with open("/proc/self/status") as f:
        vm = next(int(line.split()[1]) * 1024 for line in f if line.startswith("VmSize:"))
    limit = vm + 2 * GiB
    if hard != resource.RLIM_INFINITY:
        limit = min(limit, hard)
    resource.setrlimit(resource.RLIMIT_AS, (limit, hard))
    try:
        yield
    finally:
        resource.setrlimit(resource.RLIMIT_AS, (soft, hard))
        signal.alarm(0)
        signal.signal(signal.SIGALRM, previous)


def wav_header(data_size: int, rate: int = 16000, channels: int = 1, bits: int = 16) -> bytes:
    block = channels * bits // 8
    fmt = struct.pack("<HHIIHH", 1, channels, rate, rate * block, block, bits)
    body = b"WAVE" + b"fmt " + struct.pack("<I", len(fmt)) + fmt + b"data" + struct.pack("<I", data_size)
    return b"RIFF" + struct.pack("<I", min(len(body) + data_size, 0xFFFFFFFF)) + body


# -- what is refused -------------------------------------------------------------------------------


def dev_zero(tmp: Path) -> str:
    return "/dev/zero"


def fifo(tmp: Path) -> str:
    os.mkfifo(tmp / "voice.wav")  # nobody writes to it: opening it to read would wait for ever
    return str(tmp / "voice.wav")


def nul(tmp: Path) -> str:
    return str(tmp / "go\0beta.wav")


def sparse(tmp: Path) -> str:
    path = tmp / "huge.wav"
    with open(path, "wb") as f:
        f.write(wav_header(0xFFFFFFFF))
        f.truncate(50 * 10**9)  # 50 GB that take no room on disk
    return str(path)


def directory(tmp: Path) -> str:
    (tmp / "recordings.wav").mkdir()
    return str(tmp / "recordings.wav")


def not_wav(tmp: Path) -> str:
    (tmp / "notes.wav").write_text("Go to the Beta desk.\n")
    return str(tmp / "notes.wav")


def claims_hours(tmp: Path) -> str:
    path = tmp / "claims.wav"  # a second of audio, its header claiming 37 hours
    path.write_bytes(wav_header(0xFFFFFF00) + b"\0" * 32000)
    return str(path)


def eleven_minutes(tmp: Path) -> str:
    path = tmp / "long.wav"  # really 11 minutes (8 kHz, 8-bit: 5 MB, within the size bound)
    path.write_bytes(wav_header(8000 * 660, rate=8000, bits=8) + b"\x80" * (8000 * 660))
    return str(path)


REFUSED: list[tuple[Callable[[Path], str], str]] = [
    (dev_zero, "it is a device, not a file"),
    (fifo, "it is a named pipe, not a file"),
    (nul, "a path cannot hold a NUL character"),
    (sparse, "it is 50.0 GB, and recordings of at most 100 MB are read"),
    (directory, "it is a directory, not a file"),
    (not_wav, "is not a WAV recording (it has no RIFF/WAVE header)"),
    (claims_hours, "its header says it holds 37 h 16 min of audio, and recordings of at most 10 min are heard"),
    (eleven_minutes, "its header says it holds 11 min of audio, and recordings of at most 10 min are heard"),
]
IDS = [make.__name__ for make, _ in REFUSED]


def shown(path: str) -> str:
    return repr(path) if "\0" in path else path


@pytest.mark.parametrize("make, reason", REFUSED, ids=IDS)
def test_read_wav_refuses_naming_the_path(tmp_path: Path, make: Callable[[Path], str], reason: str) -> None:
    path = make(tmp_path)
    with pytest.raises(SpeechError) as e:
        read_wav(path)
    assert shown(path) in str(e.value) and reason in str(e.value)


@pytest.mark.parametrize("make, reason", REFUSED, ids=IDS)
def test_hear_refuses_in_one_message_and_the_session_goes_on(tmp_path: Path, make: Callable[[Path], str], reason: str,
                                                             capsys: pytest.CaptureFixture[str]) -> None:
    path = make(tmp_path)
    session = Session("office")
    printer = EventPrinter(session, color=False)
    handle(session, f":hear {path}", printer)
    said = capsys.readouterr().out
    message = " ".join(said.split())  # long messages wrap at the terminal's width
    assert reason in message and shown(path) in message, said
    assert "Traceback" not in said and "\0" not in said
    assert message.startswith("Cannot read the recording") or message.startswith(path)
    assert not speech_for(session).queue  # nothing heard, nothing waiting
    handle(session, "Go to the Beta desk.", printer)
    assert "robot: OK." in capsys.readouterr().out


@pytest.mark.parametrize("make, reason", REFUSED, ids=IDS)
def test_wav_on_the_command_line_refuses_without_a_traceback(tmp_path: Path, make: Callable[[Path], str], reason: str,
                                                             capsys: pytest.CaptureFixture[str]) -> None:
    from repl.cli import main

    path = make(tmp_path)
    assert main(["--store", str(tmp_path / "store.json"), "--wav", path]) == 2
    out = capsys.readouterr()
    message = " ".join(out.err.split())
    assert message.startswith("doinstead: ") and reason in message and shown(path) in message, out.err
    assert "Traceback" not in out.err and out.out == ""


def test_a_named_pipe_put_in_place_after_the_check_is_refused_without_waiting(tmp_path: Path,
                                                                              monkeypatch: pytest.MonkeyPatch) -> None:
    """The file checked was regular; by the time it is opened a named pipe stands there: the open does not
    wait for a writer (O_NONBLOCK), and the open file is checked again."""
    regular = tmp_path / "regular.wav"
    regular.write_bytes(b"RIFF")
    pipe = fifo(tmp_path)
    real_stat = os.stat
    monkeypatch.setattr(os, "stat", lambda p, *a, **k: real_stat(regular) if str(p) == pipe else real_stat(p, *a, **k))
    with pytest.raises(SpeechError, match="it is a named pipe, not a file"):
        read_wav(pipe)


def test_recordings_within_the_bounds_are_still_read(tmp_path: Path) -> None:
    ten = tmp_path / "ten.wav"  # ten minutes exactly
    ten.write_bytes(wav_header(8000 * 600, rate=8000, bits=8) + b"\x80" * (8000 * 600))
    assert read_wav(ten).seconds == 600.0
    # a writer that could not seek back leaves the data size unknown (0xFFFFFFFF): the file's bytes count
    original = (AUDIO / "go_beta.en-us.wav").read_bytes()
    streamed = tmp_path / "streamed.wav"
    at = original.index(b"data") + 4
    streamed.write_bytes(original[:at] + struct.pack("<I", 0xFFFFFFFF) + original[at + 4 :])
    assert read_wav(streamed).samples.tolist() == read_wav(AUDIO / "go_beta.en-us.wav").samples.tolist()


def test_a_decode_that_runs_too_long_stops_and_keeps_what_was_heard(monkeypatch: pytest.MonkeyPatch) -> None:
    clock = iter(range(0, 10_000, 100))  # each look at the clock: 100 s later (once before each utterance)
    monkeypatch.setattr(F, "time", types.SimpleNamespace(monotonic=lambda: float(next(clock))))
    speech = speech_for(Session("office"))
    path = AUDIO / "scenario1.en-us.wav"
    line = speech.hear_file(path)
    assert line.startswith("speech: scenario1.en-us.wav: 2 utterances")
    items = list(speech.queue)
    assert [(i.kind, i.text) for i in items[:1]] == [("heard", "go to the beta desk")]
    assert len(items) == 2 and items[1].kind == "message"
    assert items[1].text.startswith(f"speech: stopped decoding {path} after 200 s, longer than it lasts: "
                                    f"1 of 2 utterances heard, the rest (from ")


# -- errors expected, and errors that are bugs -----------------------------------------------------


class FakeSd(types.ModuleType):
    class PortAudioError(Exception):
        pass

    def __init__(self) -> None:
        super().__init__("sounddevice")

    def query_devices(self, kind: str | None = None) -> dict[str, object]:
        return {"name": "Fake mic", "max_input_channels": 1, "default_samplerate": 16000.0}

    def check_input_settings(self, **kw: object) -> None:
        return None


def test_the_microphone_goes_on_after_decoder_errors_and_reports_a_bug(monkeypatch: pytest.MonkeyPatch,
                                                                      tmp_path: Path) -> None:
    from repl.speech.mic import Listener

    monkeypatch.setenv("DOINSTEAD_DATA_DIR", str(tmp_path))
    monkeypatch.setitem(sys.modules, "sounddevice", FakeSd())
    speech = read_wav(AUDIO / "scenario1.en-us.wav").samples  # two utterances
    problems = iter([TypeError("a bug"), RuntimeError("Failed to process data"), None, None])
    messages: list[str] = []
    decoded: list[int] = []

    def on_utterance(samples: np.ndarray, rate: int) -> None:
        problem = next(problems)
        if problem is not None:
            raise problem
        decoded.append(len(samples))

    listener = Listener(on_utterance, messages.append)
    for _ in range(2):
        for at in range(0, len(speech), 800):
            listener._blocks.put(speech[at : at + 800])
        listener._blocks.put(np.zeros(16000, np.int16))
    listener._blocks.put(None)
    listener._run()  # the worker's loop, here on this thread
    assert len(decoded) == 2  # the two utterances after the errors were still decoded
    assert len(messages) == 2 and all("\n" not in m for m in messages)
    assert messages[0].startswith("speech: internal error in listening on the microphone: TypeError: a bug.")
    assert "Details: " in messages[0] and messages[0].endswith("Listening goes on.")
    crash = Path(messages[0].split("Details: ")[1].split(" Listening")[0])
    assert crash.is_file() and "TypeError: a bug" in crash.read_text()
    assert messages[1] == "speech: could not decode an utterance (RuntimeError: Failed to process data)."


def test_stopping_the_microphone_lets_a_bug_through_but_not_a_device_gone(monkeypatch: pytest.MonkeyPatch) -> None:
    from repl.speech.mic import Listener

    sd = FakeSd()
    monkeypatch.setitem(sys.modules, "sounddevice", sd)

    class Stream:
        def __init__(self, error: Exception) -> None:
            self.error = error

        def stop(self) -> None:
            raise self.error

    listener = Listener(lambda s, r: None, lambda m: None)
    listener._stream = Stream(sd.PortAudioError("device unplugged"))
    listener.stop()  # a device gone: stopped all the same
    assert listener._stream is None and listener._blocks.get_nowait() is None
    listener._stream = Stream(TypeError("a bug"))
    with pytest.raises(TypeError, match="a bug"):
        listener.stop()
    assert listener._blocks.get_nowait() is None  # the worker is told to end even so


def test_a_grammar_that_cannot_be_followed_is_said_once_and_a_bug_is_not_hidden(monkeypatch: pytest.MonkeyPatch) -> None:
    import functools

    from repl.speech.engines import PocketsphinxEngine

    lexicon = Session("office").lexicon
    broken = G.build(lexicon, grammar_text="start: body\nbody: %ignore")
    assert not broken.structured and broken.fallback == "Expecting a value, at line 2 column 7"
    assert G.build(lexicon).fallback == "" and G.build(lexicon, loop=True).fallback_message() is None
    engine = PocketsphinxEngine()
    monkeypatch.setattr(G, "build", functools.partial(G.build, grammar_text="start: body\nbody: %ignore"))
    messages = engine.update(lexicon)
    assert len(messages) == 1 and messages[0].startswith("speech: the parser's grammar could not be turned into a speech grammar (")
    assert "any string of the robot's words is listened for instead" in messages[0]
    assert engine.update(lexicon) == []  # said once
    # and listened for: pocketsphinx compiles the word loop itself (the compiler here took '+' for a word)
    assert "go" in engine.decode(read_wav(AUDIO / "go_beta.en-us.wav").samples).words
    monkeypatch.undo()

    class Buggy:
        def load_grammar(self, text: str, name: str) -> None:
            raise TypeError("a bug in the converter")

    monkeypatch.setattr(G, "GrammarBuilder", Buggy)
    with pytest.raises(TypeError, match="a bug in the converter"):
        G.build(Session("kitchen").lexicon)


class FakeEngine:
    name = "fake"

    def update(self, lexicon: object, grid: object = None) -> list[str]:
        return []

    def decode(self, samples: np.ndarray) -> object:
        from repl.speech.engines import Heard

        return Heard("go to the beta desk", "go to the beta desk".split())


def recordings(tmp_path: Path, *rows: str) -> Path:
    lines = ["file\tworld\tvoice\tset\ttext", *rows]
    for row in rows:
        name = row.split("\t")[0]
        if (AUDIO / name).is_file():
            (tmp_path / name).write_bytes((AUDIO / name).read_bytes())
    (tmp_path / "recordings.tsv").write_text("\n".join(lines) + "\n")
    return tmp_path


def test_bench_speech_says_what_it_skips_and_a_bug_is_not_a_missing_world(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                                                           capsys: pytest.CaptureFixture[str]) -> None:
    import repl.session
    from repl import bench_speech
    from repl.speech import engines

    monkeypatch.delenv("VOSK_MODEL_PATH", raising=False)
    monkeypatch.setattr(engines, "PocketsphinxEngine", FakeEngine)
    audio = recordings(tmp_path, "go_beta.en-us.wav\toffice\ten-us\tpaper\tGo to the Beta desk.",
                       "go_beta.en-us.wav\tatlantis\ten-us\tpaper\tGo to the Beta desk.",
                       "gone.wav\toffice\ten-us\tpaper\tStop.")
    assert bench_speech.main(str(audio)) == 1
    out = capsys.readouterr().out
    assert f"Cannot read the recording {audio / 'gone.wav'}: No such file or directory. Skipped." in out
    assert "(world atlantis not available: no world named 'atlantis'" in out and "1 recordings skipped" in out
    assert "1 of 2 recordings not measured" in out
    assert any(line.split()[:5] == ["all", "all", "1", "5", "0.0%"] for line in out.splitlines()), out

    def buggy_session(world: str) -> None:
        raise TypeError("a bug in the session")

    monkeypatch.setattr(repl.session, "Session", buggy_session)
    with pytest.raises(TypeError, match="a bug in the session"):
        bench_speech.measure(FakeEngine(), bench_speech.load(audio)[:1])


@pytest.mark.parametrize("where", ["before", "after"])
def test_vosk_model_given_before_or_after_bench_speech_reaches_the_bench(where: str, tmp_path: Path,
                                                                        monkeypatch: pytest.MonkeyPatch,
                                                                        capsys: pytest.CaptureFixture[str]) -> None:
    from repl.cli import main
    from repl.speech import engines

    monkeypatch.delenv("VOSK_MODEL_PATH", raising=False)
    monkeypatch.setattr(engines, "PocketsphinxEngine", FakeEngine)
    (tmp_path / "audio").mkdir()
    audio = recordings(tmp_path / "audio")  # no recordings: only the engines are made
    model = tmp_path / "vosk-model"
    option = ["--vosk-model", str(model)]
    argv = [*option, "bench-speech", "--audio", str(audio)] if where == "before" else ["bench-speech", "--audio", str(audio), *option]
    assert main(argv) == 1  # there is no model in that folder: said, and the run fails
    out = capsys.readouterr().out
    assert f"(vosk: the model in {model})" in out and f"vosk, grammar: speech: no Vosk model in {model}." in out
    assert "no model given" not in out
