"""Speech in a session: decoding recordings and the microphone's utterances, and feeding what was heard
to the session as if typed, in order, marked as heard.

A Speech belongs to one session (kept beside it, so the session itself needs no change). What is heard
carries the decoder's confidence; heard unsurely, it is asked about before the session acts on it
(nlu/confirm.py: "Did you say 'go to the Beta desk'?"), and a yes, a no or the same words again answer.
What is heard waits in a queue with the gap since the utterance before it: a scripted run advances simulated time by
that gap, the REPL waits for it on the wall clock, so a recording's timing is kept ("Go to the Beta
desk." … two seconds … "Actually, go to the Alpha desk.").
"""
from __future__ import annotations

import threading
import time
from collections import deque
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Callable
from weakref import WeakKeyDictionary

from repl.speech.audio import RATE, read_wav, resample, shown, to_int16
from repl.speech.errors import SpeechError

if TYPE_CHECKING:
    import numpy as np
# numpy and the segmenter are imported when audio first arrives: the REPL starts without them (0.15 s).

HEARD_PROMPT = "you (heard)> "

# A recording's decoding is stopped once it has taken longer than the audio lasts (and at least this long):
# the engines decode at about a fifth of real time, so only something gone wrong takes that long. It is
# checked between utterances (the segmenter cuts none longer than 20 s); what was heard by then is kept.
DECODE_TIMEOUT = 60.0


@dataclass(frozen=True)
class Item:
    """Something for the REPL to show or say: an utterance heard, or a message about speech."""

    kind: str  # "heard" or "message"
    text: str
    gap: float = 0.0  # seconds after the item before it (heard items of one recording)
    confidence: float | None = None  # the decoder's, of a heard item (None: the engine gives none)
    nbest: tuple[tuple[str, float, str], ...] = ()  # (text, score, how made), the decoded first (nbest.py)


class Speech:
    """The engine (made when first needed), the queue of what was heard, and the microphone if listening."""

    def __init__(self, session: object, asr: str | None = None, vosk_model: str | None = None,
                 open_vocabulary: bool = False) -> None:
        self.session = session
        self.asr, self.vosk_model, self.open_vocabulary = asr, vosk_model, open_vocabulary
        self._engine = None
        self.queue: deque[Item] = deque()
        self.listener = None
        self._lock = threading.Lock()
        from nlu.confirm import Confirmation

        self.confirmation = Confirmation()
        self.why: list[str] = []  # how the last utterance heard was weighed, for :why
        self.why_at = -1  # how many readings the session had then
        self.ranked: list[str] = []  # the last utterance's n-best as chosen from, for :why

    # -- the engine --
    def engine(self):  # type: ignore[no-untyped-def]
        """The engine, following the session's current lexicon. Messages (a fallback, a word that cannot be
        heard) go into the queue. Raises SpeechError when no engine can be had."""
        from repl.speech.engines import shared_engine

        lexicon = self.session.lexicon  # type: ignore[attr-defined]
        grid = has_grid(self.session)
        with self._lock:
            if self._engine is None:
                self._engine, messages = shared_engine(self.asr, self.vosk_model, self.open_vocabulary)
                self.tell(*messages)
            try:
                self.tell(*self._engine.update(lexicon, grid))
            except SpeechError as err:
                if self._engine.name == "pocketsphinx":
                    raise
                # A Vosk model for another language knows none of the robot's words.
                self.tell(f"{err} Using pocketsphinx instead.")
                self._engine = shared_engine("pocketsphinx", None, self.open_vocabulary)[0]
                self.tell(*self._engine.update(lexicon, grid))
            return self._engine

    def tell(self, *messages: str) -> None:
        for m in messages:
            self.queue.append(Item("message", m))

    # -- hearing --
    def decode(self, samples: np.ndarray) -> str:
        """One utterance (16 kHz int16) as text for the parser."""
        return self.engine().decode(samples).text

    def hear_file(self, path: str | Path, announce: bool = False,
                  progress: Callable[[int, int], None] | None = None, stop: threading.Event | None = None) -> str:
        """Decode a recording's utterances into the queue; returns a line saying what was done (queued
        before the utterances too, if `announce`). A recording that cannot be read is a SpeechError. A
        decoding that runs longer than the recording (and DECODE_TIMEOUT) stops; what was heard is kept.
        `progress` is told (utterances decoded, of how many) as it goes; once `stop` is set (Ctrl-C) it stops, and
        nothing of the recording is queued."""
        rec = read_wav(path)
        engine = self.engine()
        from repl.speech import vad

        segments = vad.split(rec.samples, rec.rate)
        name = Path(path).name
        if not segments:
            line = f"speech: nothing heard in {name} ({rec.seconds:.1f} s of silence or noise)."
            if announce:
                self.tell(line)
            return line
        items: list[Item] = []
        last_end = None
        limit = max(DECODE_TIMEOUT, rec.seconds)
        started = time.monotonic()
        for done, seg in enumerate(segments):
            if progress is not None:
                progress(done, len(segments))
            if stop is not None and stop.is_set():
                return f"speech: stopped decoding {name} at Ctrl-C, after {done} of {len(segments)} utterances; none is said."
            took = time.monotonic() - started
            if done and took > limit:
                items.append(Item("message", f"speech: stopped decoding {shown(path)} after {took:.0f} s, longer "
                                  f"than it lasts: {done} of {len(segments)} utterances heard, the rest (from "
                                  f"{seg.start:.1f} s) left out."))
                break
            heard = engine.decode(seg.samples)
            text = heard.text
            gap = 0.0 if last_end is None else seg.end - last_end
            last_end = seg.end
            if text:
                items.append(Item("heard", text, gap, heard.confidence, _nbest(heard)))
            else:
                items.append(Item("message", f"speech: could not make out the utterance at {seg.start:.1f}–{seg.end:.1f} s."))
        notes = f" ({'; '.join(rec.notes)})" if rec.notes else ""
        n = len(segments)
        line = f"speech: {name}: {n} utterance{'s' if n != 1 else ''}, {rec.seconds:.1f} s{notes}."
        if stop is not None and stop.is_set():  # Ctrl-C during the last utterance
            return f"speech: stopped decoding {name} at Ctrl-C, after {n} of {n} utterances; none is said."
        if announce:
            self.tell(line)
        self.queue.extend(items)
        return line

    def heard_live(self, samples: np.ndarray, rate: int) -> None:
        """An utterance from the microphone (any rate): decode it and queue it to be said now."""
        if rate != RATE:
            import numpy as np

            samples = to_int16(resample(samples.astype(np.float64) / 32768.0, rate, RATE))
        try:
            heard = self.engine().decode(samples)
        except SpeechError as err:
            self.tell(str(err))
            return
        if heard.text:
            self.queue.append(Item("heard", heard.text, confidence=heard.confidence, nbest=_nbest(heard)))

    # -- listening --
    def listen(self) -> str:
        """Start the microphone; returns a line for the person. Raises SpeechError (no PortAudio, no device)."""
        from repl.speech.mic import Listener

        self.engine()  # load the engine first, so its errors come before listening starts
        if self.listener is None:
            self.listener = Listener(self.heard_live, self.tell)
            self.listener.start()
        return f"speech: listening on {self.listener.device_name} (speak, then pause; typing works too)."

    def stop(self) -> None:
        if self.listener is not None:
            self.listener.stop()
            self.listener = None


_SPEECH: WeakKeyDictionary[object, Speech] = WeakKeyDictionary()


def has_grid(session: object) -> bool:
    """Whether the session's world is moved about in grid steps (its spec has a grid): only then are moves
    by steps listened for."""
    spec = getattr(getattr(session, "world", None), "spec", None)
    return getattr(spec, "grid", None) is not None


def speech_for(session: object, **options: object) -> Speech:
    """The session's Speech, made (with `options`: asr, vosk_model, open_vocabulary) on first use."""
    speech = _SPEECH.get(session)
    if speech is None:
        speech = _SPEECH[session] = Speech(session, **options)  # type: ignore[arg-type]
    return speech


def has_speech(session: object) -> bool:
    return session in _SPEECH


def _nbest(heard) -> tuple[tuple[str, float, str], ...]:  # type: ignore[no-untyped-def]
    return tuple((c.text, c.score, c.how) for c in heard.nbest)


def heard_text(session: object, item: Item) -> str:
    """What is taken of an utterance heard: its n-best re-ranked by what the session understands now
    (nlu/rerank.py: a sentence that means something, while a task runs one that corrects it); the decoded
    text when there is no n-best."""
    from nlu.rerank import rank

    speech = speech_for(session)
    speech.ranked = []
    if len(item.nbest) < 2:
        return item.text
    ranked = rank(item.nbest, lambda text: preview(session, text), not session.idle())  # type: ignore[attr-defined]
    speech.ranked = [f"{'taken' if i == 0 else '':<10} {r.total:+.2f} ({r.score:+.2f} sounds) {r.text!r}: {r.why}"
                     for i, r in enumerate(ranked)]
    return ranked[0].text


def say_heard_text(session: object, text: str, confidence: float | None) -> None:
    """Something heard, said to the session: at once when the decoder is sure enough, else asked about
    first ("Did you say ...?"), the answer coming as the next utterance heard (nlu/confirm.py)."""
    from nlu.confirm import kind_of

    speech = speech_for(session)
    busy = not session.idle()  # type: ignore[attr-defined]
    decision = speech.confirmation.heard(text, confidence, kind_of(preview(session, text), busy),
                                         shown=as_asked(session, text))
    speech.why = [f"heard:     {text!r}" + ("" if confidence is None else f" with confidence {confidence:.2f}"),
                  *(["n-best:    (by the sounds' fit, and what the robot understands now)", *speech.ranked]
                    if speech.ranked else []),
                  f"decided:   {decision.why}"]
    speech.ranked = []
    _carry_out(session, speech, decision)


def say_typed(session: object, line: str) -> None:
    """A line typed, said to the session; but while the robot waits for the answer to "Did you say ...?", a
    yes, a no or the same words again typed answer it (nlu/confirm.py)."""
    speech = _SPEECH.get(session)
    decision = speech.confirmation.typed(line) if speech is not None else None
    if speech is None or decision is None:
        session.say(line)  # type: ignore[attr-defined]
        return
    speech.why = [f"typed:     {line!r}", f"decided:   {decision.why}"]
    _carry_out(session, speech, decision)


def _carry_out(session: object, speech: Speech, decision) -> None:  # type: ignore[no-untyped-def]
    if decision.reply is not None:
        session.reply(decision.reply)  # type: ignore[attr-defined]
    if decision.act is not None:
        session.say(decision.act)  # type: ignore[attr-defined]
    speech.why_at = len(session.readings)  # type: ignore[attr-defined]


def heard_lines(session: object) -> list[str]:
    """For :why: how the last utterance was heard and weighed, while nothing was said since (typed or heard)."""
    speech = _SPEECH.get(session)
    if speech is None or not speech.why or speech.why_at != len(session.readings):  # type: ignore[attr-defined]
        return []
    return speech.why


def preview(session: object, text: str):  # type: ignore[no-untyped-def]
    """How the session would read `text` now, without reading it: on a copy of what it understands against."""
    import copy
    from dataclasses import replace

    from nlu.understand import understand

    ctx = session.context  # type: ignore[attr-defined]
    return understand(text, session.lexicon, replace(ctx, discourse=copy.deepcopy(ctx.discourse),  # type: ignore[attr-defined]
                                                     told=set(ctx.told)))


def as_asked(session: object, text: str) -> str:
    """Heard text as the robot repeats it in a question: the world's names capitalised ("the Beta desk")."""
    phrases = session.lexicon.phrases  # type: ignore[attr-defined]
    return " ".join(w.capitalize() if phrases.get((w,)) == "NAME" else w for w in text.split())


def waiting_speech(session: object) -> list[Item]:
    """The utterances heard and not yet said, in order (left queued)."""
    speech = _SPEECH.get(session)
    return [i for i in list(speech.queue) if i.kind == "heard"] if speech is not None else []  # (the microphone's thread adds to it)


def feed(session: object, say: Callable[[Item], None], advance: Callable[[float], None] | None = None,
         due: Callable[[Item], bool] | None = None) -> int:
    """Hand queued items to `say` in order. With `advance`, the gap before each heard item is passed to it
    first (simulated time); with `due`, items are handed over only while due(item) says so (wall time)."""
    speech = _SPEECH.get(session)
    if speech is None:
        return 0
    n = 0
    while speech.queue:
        item = speech.queue[0]
        if due is not None and not due(item):
            break
        speech.queue.popleft()
        if advance is not None and item.kind == "heard" and item.gap > 0:
            advance(item.gap)
        say(item)
        n += 1
    return n
