"""The committed recordings that the word-error-rate test decodes (tests/speech/test_speech.py), and a helper process
that decodes them while the rest of the suite runs.

tests/conftest.py starts this file as a process when the run begins and the word-error-rate test is in it;
the test reads what it wrote. On a machine with a core to spare, the decoding (about 20 s for the default
subset, a minute for every recording) then overlaps the other tests instead of adding to them. It decodes
exactly as the test module's `heard` does: each file cut by the segmenter, each utterance decoded by the
shared pocketsphinx engine with the grammar of its world's session.

    python tests/speech_decode.py OUT.json      writes {file name: [utterance heard, ...]} to OUT.json
"""
from __future__ import annotations

import json
import subprocess
import sys
import tempfile
from functools import lru_cache
from pathlib import Path
from typing import TYPE_CHECKING

ROOT = Path(__file__).resolve().parents[1]
AUDIO = ROOT / "tests" / "audio"
if str(ROOT) not in sys.path:  # run as a script, from tests/
    sys.path.insert(0, str(ROOT))

import pytest  # noqa: E402
from thorough import THOROUGH  # noqa: E402

if TYPE_CHECKING:
    from repl.bench_speech import Recording

TEST = "test_speech.py::test_word_error_rate_on_the_committed_recordings_is_at_most_5_percent"


def one_voice_per_utterance(recordings: list[Recording]) -> list[Recording]:
    """A fixed subset: each recorded text once, in the voices in turn (the i-th text of recordings.tsv in the
    i-th voice modulo their number), so that every set, world and voice is in it."""
    voices = sorted({r.voice for r in recordings})
    texts = list(dict.fromkeys((r.set, r.world, r.utterances) for r in recordings))
    voice = {text: voices[i % len(voices)] for i, text in enumerate(texts)}
    return [r for r in recordings if voice[(r.set, r.world, r.utterances)] == r.voice]


def wer_recordings() -> list[Recording]:
    """What the word-error-rate test decodes: a third of the recordings in the default run, every one with
    DOINSTEAD_THOROUGH=1 (`doinstead bench-speech tests/audio` decodes them all too)."""
    from repl.bench_speech import load

    recordings = load(AUDIO)
    return recordings if THOROUGH else one_voice_per_utterance(recordings)


class Background:
    """This file running as a process; result() waits for what it heard."""

    def __init__(self) -> None:
        self.dir = tempfile.TemporaryDirectory(prefix="doinstead-decode-")
        self.out = Path(self.dir.name) / "heard.json"
        self.log = (Path(self.dir.name) / "output.txt").open("w+")
        self.proc = subprocess.Popen([sys.executable, str(Path(__file__).resolve()), str(self.out)], cwd=str(ROOT),
                                     stdin=subprocess.DEVNULL, stdout=self.log, stderr=subprocess.STDOUT)

    def result(self, timeout: float = 900) -> dict[str, tuple[str, ...]]:
        code = self.proc.wait(timeout)
        if code != 0:
            self.log.seek(0)
            raise RuntimeError(f"tests/speech_decode.py exited with {code}:\n{self.log.read()}")
        return {name: tuple(texts) for name, texts in json.loads(self.out.read_text()).items()}

    def stop(self) -> None:
        if self.proc.poll() is None:
            self.proc.kill()
            self.proc.wait()
        self.log.close()
        self.dir.cleanup()


BACKGROUND = pytest.StashKey[Background]()


@lru_cache(maxsize=None)
def _session(world: str):  # type: ignore[no-untyped-def]
    from repl.session import Session

    return Session(world)


def decode(recording: Recording) -> list[str]:
    from repl.speech.audio import read_wav
    from repl.speech.engines import shared_engine
    from repl.speech.feed import has_grid
    from repl.speech.vad import split

    engine = shared_engine()[0]
    engine.update(_session(recording.world).lexicon, has_grid(_session(recording.world)))
    rec = read_wav(recording.file)
    return [engine.decode(seg.samples).text for seg in split(rec.samples, rec.rate)]


def main(out: str) -> int:
    heard = {r.file.name: decode(r) for r in wer_recordings()}
    Path(out).write_text(json.dumps(heard))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
