"""`doinstead bench-speech`: word error rate and real-time factor per speech engine on recordings.

The recordings are listed in `recordings.tsv` (file, world, voice, set, text; see tests/audio/make_recordings.py).
Each file is cut into utterances by the segmenter and decoded with the grammar of its world's session,
exactly as `--wav` does. WER is the word-level edit distance from the reference text (spoken form:
digits as words, punctuation dropped) over the reference's length; RTF is decoding time over audio time.
"""
from __future__ import annotations

import re
import time
from dataclasses import dataclass, field
from pathlib import Path

from repl.speech import grammar as G
from repl.speech.audio import read_wav
from repl.speech.errors import SpeechError
from repl.speech.feed import has_grid
from repl.speech.vad import split
from sim2d import WorldError


@dataclass(frozen=True)
class Recording:
    file: Path
    world: str
    voice: str
    set: str
    utterances: tuple[str, ...]


@dataclass
class Score:
    words: int = 0
    errors: int = 0
    audio: float = 0.0
    decoding: float = 0.0
    files: int = 0
    wrong: list[tuple[str, str, str]] = field(default_factory=list)  # file, reference, heard

    @property
    def wer(self) -> float:
        return self.errors / self.words if self.words else 0.0

    @property
    def rtf(self) -> float:
        return self.decoding / self.audio if self.audio else 0.0

    def add(self, other: "Score") -> None:
        self.words += other.words
        self.errors += other.errors
        self.audio += other.audio
        self.decoding += other.decoding
        self.files += other.files
        self.wrong += other.wrong


def reference_words(text: str) -> list[str]:
    return list(G.spoken(tuple(re.findall(r"[a-z0-9']+", text.lower()))))


def edit_distance(ref: list[str], hyp: list[str]) -> int:
    row = list(range(len(hyp) + 1))
    for i, r in enumerate(ref, 1):
        prev, row[0] = row[0], i
        for j, h in enumerate(hyp, 1):
            prev, row[j] = row[j], min(row[j] + 1, row[j - 1] + 1, prev + (r != h))
    return row[-1]


def load(directory: str | Path) -> list[Recording]:
    directory = Path(directory)
    index = directory / "recordings.tsv"
    if not index.is_file():
        raise SpeechError(f"no recordings.tsv in {directory}")
    out = []
    lines = index.read_text().splitlines()
    header = lines[0].split("\t")
    for line in lines[1:]:
        if not line.strip():
            continue
        row = dict(zip(header, line.split("\t")))
        out.append(Recording(directory / row["file"], row["world"], row["voice"], row.get("set", ""),
                             tuple(t.strip() for t in row["text"].split(" | "))))
    return out


def measure(engine, recordings: list[Recording]) -> dict[str, Score]:  # type: ignore[no-untyped-def]
    """Scores per (set, voice), decoding each recording's utterances with its world's grammar."""
    from repl.session import Session

    by_world: dict[str, list[Recording]] = {}
    for r in recordings:
        by_world.setdefault(r.world, []).append(r)
    scores: dict[str, Score] = {}
    for world, recs in by_world.items():
        try:
            session = Session(world)
        except WorldError as err:  # a world not (yet) shipped: its recordings are skipped, and said so
            print(f"  (world {world} not available: {err}; {len(recs)} recordings skipped)")
            continue
        engine.update(session.lexicon, has_grid(session))
        for r in recs:
            audio = read_wav(r.file)
            heard: list[str] = []
            s = Score(files=1, audio=audio.seconds)
            for seg in split(audio.samples, audio.rate):
                t0 = time.perf_counter()
                h = engine.decode(seg.samples)
                s.decoding += time.perf_counter() - t0
                heard += h.words
            ref = [w for u in r.utterances for w in reference_words(u)]
            s.words, s.errors = len(ref), edit_distance(ref, heard)
            if s.errors:
                s.wrong.append((r.file.name, " ".join(ref), " ".join(heard)))
            for key in (f"{r.set}\t{r.voice}", f"{r.set}\tall", "all\tall"):
                scores.setdefault(key, Score()).add(s)
    return scores


def main(audio: str = "tests/audio", vosk_model: str | None = None, open_vocabulary: bool = False) -> int:
    from repl.speech.engines import PocketsphinxEngine, VoskEngine, vosk_model_dir

    try:
        recordings = load(audio)
    except SpeechError as err:
        print(f"doinstead bench-speech: {err}")
        return 2
    readable, seconds = [], 0.0
    for r in recordings:
        try:
            seconds += read_wav(r.file).seconds
            readable.append(r)
        except SpeechError as err:  # a recording listed but missing or damaged: named, and the run fails
            print(f"  ({err} Skipped.)")
    failed = len(readable) < len(recordings)
    recordings = readable
    print(f"{len(recordings)} recordings, {seconds:.0f} s, in {audio}")
    engines: list[tuple[str, object]] = [("pocketsphinx, grammar", lambda: PocketsphinxEngine())]
    if open_vocabulary:
        engines.append(("pocketsphinx, open vocabulary", lambda: PocketsphinxEngine(open_vocabulary=True)))
    model = vosk_model_dir(vosk_model)
    if model is not None:
        print(f"  (vosk: the model in {model})")
        engines.append(("vosk, grammar", lambda: VoskEngine(model)))
        if open_vocabulary:
            engines.append(("vosk, open vocabulary", lambda: VoskEngine(model, open_vocabulary=True)))
    else:
        print("  (vosk: no model given — --vosk-model DIR or VOSK_MODEL_PATH — so not measured)")
    for name, make in engines:
        try:
            engine = make()  # type: ignore[operator]
            scores = measure(engine, recordings)
        except SpeechError as err:
            print(f"{name}: {err}")
            failed = True
            continue
        print(f"\n{name}")
        print(f"  {'set':<6} {'voice':<14} {'files':>5} {'words':>6} {'WER':>7} {'RTF':>6}")
        for key in sorted(scores, key=lambda k: (k.startswith("all"), k)):
            s = scores[key]
            group, voice = key.split("\t")
            print(f"  {group:<6} {voice:<14} {s.files:>5} {s.words:>6} {s.wer:>7.1%} {s.rtf:>6.3f}")
        wrong = scores.get("all\tall", Score()).wrong
        if wrong:
            print("  misheard:")
            for file, ref, heard in wrong:
                print(f"    {file}: {ref!r} -> {heard!r}")
        measured = scores.get("all\tall", Score()).files
        if measured < len(recordings):
            print(f"  {len(recordings) - measured} of {len(recordings)} recordings not measured (see above)")
            failed = True
    return 1 if failed else 0
