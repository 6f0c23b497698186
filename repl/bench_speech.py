"""`doinstead bench-speech`: word error rate and real-time factor per speech engine on recordings, and how
many sentences come back exactly as said in each voice.

The recordings are listed in `recordings.tsv` (file, world, voice, set, text; see tests/audio/make_recordings.py);
a `voices/` folder beside it (tests/audio/voices/make_voices.py: eleven espeak-ng voices, American and British,
male and female) adds the accent recordings, whose `group` column says which voices the decoder's settings
were tuned on and which were held out. Each file is cut into utterances by the segmenter and decoded with
the grammar of its world's session, exactly as `--wav` does. WER is the word-level edit distance from the
reference text (spoken form: digits as words, punctuation dropped) over the reference's length; RTF is
decoding time over audio time. A sentence is right when every word comes back as said; one heard wrong
that the robot would still understand, as something else, is "misheard as another valid command".
"""
from __future__ import annotations

import re
import time
from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Callable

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
    # "tuned": the decoder's settings were chosen on this voice; "held-out": kept aside while tuning;
    # "unseen": recorded only after the tuning was done (the paper's sentences); "real": flite's voices,
    # built from recordings of real people, never tuned on
    group: str = "tuned"


@dataclass
class Score:
    words: int = 0
    errors: int = 0
    audio: float = 0.0
    decoding: float = 0.0
    files: int = 0
    sentences: int = 0  # utterances
    right: int = 0  # utterances heard exactly as said
    paper: int = 0  # of them, the paper's scenario sentences (each once: not again in the scenario files)
    paper_right: int = 0
    as_other: int = 0  # utterances heard wrong as something else the robot understands
    acted: int = 0  # of those, how many the robot would act on without asking (nlu/confirm.py)
    asked: int = 0  # utterances the robot would ask about ("Did you say ...?")
    asked_right: int = 0  # of those, how many were heard right (asked needlessly)
    decoded_right: int = 0  # utterances the decoder's own best sentence had right (before re-ranking)
    decoded_as_other: int = 0  # utterances the decoder's own best sentence had as another valid command
    reranked: int = 0  # utterances where re-ranking the n-best took another sentence than the decoder's
    stops: int = 0  # utterances said with a stop word (nlu/words.py STOP_WORDS)
    stops_missed: int = 0  # of them, taken without one: the robot would not stop
    nonstops: int = 0  # utterances said without a stop word
    false_stops: int = 0  # of them, taken with one: the robot would stop unasked
    wrong: list[tuple[str, str, str]] = field(default_factory=list)  # file, reference, heard

    @property
    def wer(self) -> float:
        return self.errors / self.words if self.words else 0.0

    @property
    def rtf(self) -> float:
        return self.decoding / self.audio if self.audio else 0.0

    def add(self, other: "Score") -> None:
        for f in fields(self):
            setattr(self, f.name, getattr(self, f.name) + getattr(other, f.name))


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
                             tuple(t.strip() for t in row["text"].split(" | ")), row.get("group") or "tuned"))
    return out


def load_all(directory: str | Path) -> list[Recording]:
    """The recordings of `directory` and, when it has them, of its `voices/` folder (the accent recordings)
    and its `flite/` folder (voices built from real people's recordings, group `real`)."""
    out = load(directory)
    for folder in ("voices", "flite"):
        if (Path(directory) / folder / "recordings.tsv").is_file():
            out += load(Path(directory) / folder)
    return out


class Reader:
    """How the robot reads what it hears in a world, as said while the world's first recorded instruction is
    under way ("Go to the Beta desk." in the office): corrections and fragments mean something there, as in
    the paper's scenarios. Each text is read on a copy of that conversation, never into it."""

    def __init__(self, session, first: str) -> None:  # type: ignore[no-untyped-def]
        session.say(first)
        self.session = session
        self.busy = not session.idle()

    def read(self, text: str):  # type: ignore[no-untyped-def]
        from repl.speech.feed import preview

        return preview(self.session, text)

    def meaning(self, text: str) -> str | None:
        """What the robot would do on hearing `text`: None when it would not take it as a command."""
        from nlu.rerank import means

        return means(self.read(text))

    def asked(self, text: str, confidence: float | None) -> bool:
        """Whether the robot would ask "Did you say ...?" before acting on `text` heard with `confidence`."""
        from nlu.confirm import Confirmation, kind_of

        return Confirmation().heard(text, confidence, kind_of(self.read(text), self.busy)).act is None

    def taken(self, h) -> list[str]:  # type: ignore[no-untyped-def]
        """What is taken of an utterance heard: its n-best re-ranked by what the robot understands now
        (nlu/rerank.py); the decoded words without an n-best."""
        from nlu.rerank import rank

        if len(h.nbest) < 2:
            return h.words
        return rank([(c.text, c.score, c.how) for c in h.nbest], self.read, self.busy)[0].text.split()


def measure(engine, recordings: list[Recording], noise: float | None = None) -> dict[str, Score]:  # type: ignore[no-untyped-def]
    """Scores per (set, voice), decoding each recording's utterances with its world's grammar; what is scored
    is what the session takes (the n-best re-ranked), beside what the decoder made of it first."""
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
        reader = Reader(session, recs[0].utterances[0])
        for r in recs:
            s = _score(r, _decoded(engine, reader, r, noise), reader)
            for key in (f"{r.set}\t{r.voice}", f"{r.set}\tall", "all\tall", f"voice\t{r.voice}",
                        f"group\t{r.group}"):
                scores.setdefault(key, Score()).add(s)
    return scores


@dataclass(frozen=True)
class _Decoded:
    """A recording's utterances as the segmenter cut them: what the session takes of each, what the decoder
    made of it first, and how sure the decoder was."""

    audio: float  # seconds of audio
    decoding: float  # seconds spent decoding
    heard: tuple[list[str], ...]
    decoded: tuple[list[str], ...]
    sure: tuple[float | None, ...]


def _decoded(engine, reader: Reader, r: Recording, noise: float | None = None) -> _Decoded:  # type: ignore[no-untyped-def]
    audio = read_wav(r.file)
    if noise is not None:  # mixed with room noise `noise` dB below the speech (repl/speech/noise.py)
        import zlib

        from repl.speech.noise import with_noise

        audio = replace(audio, samples=with_noise(audio.samples, noise, zlib.crc32(r.file.name.encode())))
    heard: list[list[str]] = []
    decoded: list[list[str]] = []
    sure: list[float | None] = []
    decoding = 0.0
    for seg in split(audio.samples, audio.rate):
        t0 = time.perf_counter()
        h = engine.decode(seg.samples)
        decoding += time.perf_counter() - t0
        decoded.append(h.words)
        heard.append(reader.taken(h))
        sure.append(h.confidence)
    return _Decoded(audio.seconds, decoding, tuple(heard), tuple(decoded), tuple(sure))


def _score(r: Recording, got: _Decoded, reader: Reader) -> Score:
    """One recording's score: its words, and sentence by sentence where the segmenter cut as many
    utterances as were said (else every sentence is wrong)."""
    s = Score(files=1, audio=got.audio, decoding=got.decoding)
    s.reranked = sum(h != d for h, d in zip(got.heard, got.decoded))
    said = [reference_words(u) for u in r.utterances]
    ref = [w for u in said for w in u]
    flat = [w for u in got.heard for w in u]
    s.words, s.errors = len(ref), edit_distance(ref, flat)
    if s.errors:
        s.wrong.append((r.file.name, " ".join(ref), " ".join(flat)))
    cut_right = len(got.heard) == len(said)
    pairs = list(zip(said, got.heard)) if cut_right else [(u, None) for u in said]
    s.sentences = len(said)
    s.right = sum(h == u for u, h in pairs)
    if len(got.decoded) == len(said):
        s.decoded_right = sum(h == u for u, h in zip(said, got.decoded))
        s.decoded_as_other = sum(h != u and (m := reader.meaning(" ".join(h))) is not None
                                 and m != reader.meaning(" ".join(u)) for u, h in zip(said, got.decoded) if h)
    _score_stops(s, pairs if cut_right else [(ref, flat)], reader)
    if r.set == "paper" and len(said) == 1:
        s.paper, s.paper_right = 1, s.right
    _score_asking(s, pairs, got.sure if cut_right else (None,) * len(said), reader)
    return s


def _score_stops(s: Score, pairs: list[tuple[list[str], list[str] | None]], reader: Reader) -> None:
    """Utterances said with a stop word that the robot would not halt on as taken (missed: "stop, stop!"
    heard as "don't stop" is one), and utterances without one it would halt on (false stops)."""
    from nlu.confirm import kind_of
    from repl.speech.stops import has_stop

    for u, h in pairs:
        halts = bool(h) and kind_of(reader.read(" ".join(h or [])), True) == "stop"
        if has_stop(u):
            s.stops += 1
            s.stops_missed += not halts
        else:
            s.nonstops += 1
            s.false_stops += halts and not kind_of(reader.read(" ".join(u)), True) == "stop"


def _score_asking(s: Score, pairs: list[tuple[list[str], list[str] | None]], sure: tuple[float | None, ...],
                  reader: Reader) -> None:
    """Which sentences the robot would ask about, and which heard wrong it would act on as another command."""
    for (u, h), c in zip(pairs, sure):
        if h is None or not h:
            continue
        ask = reader.asked(" ".join(h), c)
        s.asked += ask
        s.asked_right += ask and h == u
        if h != u:
            m = reader.meaning(" ".join(h))
            other = m is not None and m != reader.meaning(" ".join(u))
            s.as_other += other
            s.acted += other and not ask


def voice_table(scores: dict[str, Score], recordings: list[Recording]) -> list[str]:
    """Per voice: the paper's scenario sentences right, all sentences right, WER, and sentences misheard as
    another valid command; the tuned voices, then the held-out ones, then the unseen ones, each group with
    its total."""
    group_of = {r.voice: r.group for r in recordings}
    lines = [f"  {'voice':<16} {'paper':>6} {'sentences':>10} {'WER':>7} {'as other':>9} {'asked 1st':>9} {'acted':>6} "
             f"{'asked':>6} {'needless':>9} {'stops missed':>12} {'false stops':>12}"]
    for group in ("tuned", "held-out", "unseen", "real"):
        voices = sorted(v for v, g in group_of.items() if g == group and f"voice\t{v}" in scores)
        if not voices:
            continue
        lines.append(f"  {group}:")
        for name in [*voices, "all"]:
            s = scores[f"voice\t{name}"] if name != "all" else scores[f"group\t{group}"]
            label = name if name != "all" else f"all {group}"
            lines.append(f"  {label:<16} {f'{s.paper_right}/{s.paper}':>6} {f'{s.right}/{s.sentences}':>10} "
                         f"{s.wer:>7.1%} {s.as_other:>9} {s.as_other - s.acted:>9} {s.acted:>6} {s.asked:>6} "
                         f"{s.asked_right:>9} {f'{s.stops_missed}/{s.stops}':>12} {f'{s.false_stops}/{s.nonstops}':>12}")
    return lines


def main(audio: str = "tests/audio", vosk_model: str | None = None, open_vocabulary: bool = False,
         voices: list[str] | None = None, sets: list[str] | None = None, noise: list[float] | None = None,
         stops: bool = True) -> int:
    """`voices`, `sets`: only the recordings of these voices and sets (a subset, while tuning); `noise`: SNRs
    (dB) to measure at too; `stops`: the stop words' table too (repl/bench_stops.py)."""
    try:
        recordings = load_all(audio)
    except SpeechError as err:
        print(f"doinstead bench-speech: {err}")
        return 2
    recordings = [r for r in recordings if (not voices or r.voice in voices) and (not sets or r.set in sets)]
    readable, seconds = _readable(recordings)
    failed = len(readable) < len(recordings)
    recordings = readable
    print(f"{len(recordings)} recordings, {seconds:.0f} s, in {audio}")
    for name, make in _engines(vosk_model, open_vocabulary):
        try:
            engine = make()
            scores = measure(engine, recordings)
        except SpeechError as err:
            print(f"{name}: {err}")
            failed = True
            continue
        print(f"\n{name}")
        print("\n".join(_report(scores, recordings)))
        for level in noise or ():
            print(f"\n  {name}, mixed with room noise at {level:g} dB SNR:")
            print("\n".join(voice_table(measure(engine, recordings, level), recordings)))
        if stops:
            from repl.bench_stops import stop_table

            print("\n".join(stop_table(engine, recordings)))
        measured = scores.get("all\tall", Score()).files
        if measured < len(recordings):
            print(f"  {len(recordings) - measured} of {len(recordings)} recordings not measured (see above)")
            failed = True
    return 1 if failed else 0


def _readable(recordings: list[Recording]) -> tuple[list[Recording], float]:
    """The recordings that can be read, and their seconds of audio; one listed but missing or damaged is
    named (and the run fails)."""
    readable, seconds = [], 0.0
    for r in recordings:
        try:
            seconds += read_wav(r.file).seconds
            readable.append(r)
        except SpeechError as err:
            print(f"  ({err} Skipped.)")
    return readable, seconds


def _engines(vosk_model: str | None, open_vocabulary: bool) -> list[tuple[str, Callable[[], object]]]:
    """The engines to measure, by name, each made when its turn comes; Vosk only with a model."""
    # looked up here, when measuring: the tests put a fake engine in their place
    from repl.speech.engines import PocketsphinxEngine, VoskEngine, vosk_model_dir

    engines: list[tuple[str, Callable[[], object]]] = [("pocketsphinx, grammar", lambda: PocketsphinxEngine())]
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
    return engines


def _report(scores: dict[str, Score], recordings: list[Recording]) -> list[str]:
    """An engine's figures: per set and voice, per voice, the n-best's effect, and what was misheard."""
    lines = [f"  {'set':<6} {'voice':<14} {'files':>5} {'words':>6} {'WER':>7} {'RTF':>6}"]
    for key in sorted((k for k in scores if not k.startswith(("voice\t", "group\t"))),
                      key=lambda k: (k.startswith("all"), k)):
        s = scores[key]
        group, voice = key.split("\t")
        lines.append(f"  {group:<6} {voice:<14} {s.files:>5} {s.words:>6} {s.wer:>7.1%} {s.rtf:>6.3f}")
    lines += [
        "\n  per voice: the paper's scenario sentences right, all sentences right, word error rate, sentences",
        "  misheard as another command the robot would carry out (as other), of those the ones it would carry",
        "  out without asking (acted), sentences it would ask about first (asked), of those heard right (needless)",
        *voice_table(scores, recordings),
    ]
    total = scores.get("all\tall", Score())
    if total.sentences:
        lines.append(f"  the n-best re-ranked by what the robot understands (nlu/rerank.py): another sentence taken in "
                     f"{total.reranked}; sentences right {total.decoded_right} -> {total.right}, misheard as another "
                     f"valid command {total.decoded_as_other} -> {total.as_other}")
        lines.append(f"  misheard as another valid command: {total.as_other} of {total.sentences} sentences "
                     f"({total.as_other / total.sentences:.1%}); acted on without asking: {total.acted} "
                     f"({total.acted / total.sentences:.1%}); asked about: {total.asked}, {total.asked_right} of them heard right")
    if total.wrong:
        lines.append("  misheard:")
        lines += [f"    {file}: {ref!r} -> {heard!r}" for file, ref, heard in total.wrong]
    return lines
