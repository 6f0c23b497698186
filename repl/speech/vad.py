"""Cutting audio into utterances by voice activity: frame energy against an adaptive noise floor.

The same segmenter cuts a recording and the microphone's stream, fed a chunk at a time. A frame is voiced
when its energy is well above the noise floor; an utterance starts after a few voiced frames and ends
after a stretch of silence long enough not to split it at a comma. Each utterance keeps a little silence
either side, which the recognisers like.
"""
from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

FRAME = 0.01  # seconds per energy frame


@dataclass(frozen=True)
class Segment:
    """One utterance: int16 samples and where it lies in the audio (seconds from its start)."""

    samples: np.ndarray
    start: float
    end: float

    @property
    def seconds(self) -> float:
        return self.end - self.start


class Segmenter:
    """Feed samples (int16, mono), get back the utterances completed so far."""

    def __init__(
        self,
        rate: int,
        margin_db: float = 12.0,  # voiced: this much above the noise floor ...
        floor_db: float = -55.0,  # ... and above this, whatever the floor
        min_silence: float = 0.5,  # an utterance ends after this much silence (a comma's pause is shorter)
        pad: float = 0.25,  # silence kept either side
        min_speech: float = 0.15,  # shorter bursts are clicks, not words
        max_speech: float = 20.0,  # a longer utterance is cut here
        start_frames: int = 3,  # voiced frames in a row that start an utterance
    ) -> None:
        self.rate = rate
        self.frame = max(1, int(rate * FRAME))
        self.margin_db, self.floor_db = margin_db, floor_db
        self.min_silence = round(min_silence / FRAME)
        self.pad = round(pad / FRAME)
        self.min_speech = round(min_speech / FRAME)
        self.max_speech = round(max_speech / FRAME)
        self.start_frames = start_frames
        self.noise: float | None = None  # the noise floor's estimate, in dB
        self._rest = np.zeros(0, dtype=np.int16)  # samples not yet a whole frame
        self._before: deque[np.ndarray] = deque(maxlen=self.pad + start_frames)  # frames before speech starts
        self._speech: list[np.ndarray] | None = None  # frames of the utterance under way
        self._voiced_run = 0
        self._silent_run = 0
        self._voiced_total = 0
        self._frames_seen = 0  # frames fed so far: the clock
        self._start_frame = 0

    @property
    def in_speech(self) -> bool:
        return self._speech is not None

    def threshold(self) -> float:
        floor = self.noise if self.noise is not None else -90.0
        return max(floor + self.margin_db, self.floor_db)

    def feed(self, samples: np.ndarray) -> list[Segment]:
        samples = np.asarray(samples, dtype=np.int16).reshape(-1)
        data = np.concatenate([self._rest, samples]) if len(self._rest) else samples
        n = len(data) // self.frame
        self._rest = data[n * self.frame :].copy()
        out: list[Segment] = []
        if n == 0:
            return out
        frames = data[: n * self.frame].reshape(n, self.frame)
        energy = 10 * np.log10(np.mean((frames.astype(np.float64) / 32768.0) ** 2, axis=1) + 1e-12)
        for frame, e in zip(frames, energy):
            seg = self._frame(frame, float(e))
            if seg is not None:
                out.append(seg)
        return out

    def flush(self) -> list[Segment]:
        """The end of the audio: an utterance under way ends here."""
        if self._speech is None:
            return []
        seg = self._finish(trailing_silence=self._silent_run)
        return [seg] if seg is not None else []

    def _frame(self, frame: np.ndarray, e: float) -> Segment | None:
        self._frames_seen += 1
        voiced = e > self.threshold()
        if self._speech is None:
            self._before.append(frame)
            if voiced:
                self._voiced_run += 1
                if self._voiced_run >= self.start_frames:
                    self._speech = list(self._before)
                    self._start_frame = self._frames_seen - len(self._before)
                    self._silent_run = 0
                    self._voiced_total = self._voiced_run
                    self._before.clear()
            else:
                self._voiced_run = 0
                # The floor falls at once and rises slowly, so speech does not raise it much.
                self.noise = e if self.noise is None or e < self.noise else 0.98 * self.noise + 0.02 * e
            return None
        self._speech.append(frame)
        if voiced:
            self._silent_run = 0
            self._voiced_total += 1
        else:
            self._silent_run += 1
        if self._silent_run >= self.min_silence or len(self._speech) >= self.max_speech:
            return self._finish(trailing_silence=self._silent_run)
        return None

    def _finish(self, trailing_silence: int) -> Segment | None:
        assert self._speech is not None
        frames = self._speech
        keep = len(frames) - max(0, trailing_silence - self.pad)
        frames = frames[:keep]
        voiced = self._voiced_total
        start = self._start_frame
        self._speech = None
        self._voiced_run = self._silent_run = self._voiced_total = 0
        if voiced < self.min_speech:
            return None
        samples = np.concatenate(frames)
        return Segment(samples, start * FRAME, (start + len(frames)) * FRAME)


def split(samples: np.ndarray, rate: int, **options: float) -> list[Segment]:
    """A whole recording's utterances, in order."""
    seg = Segmenter(rate, **options)  # type: ignore[arg-type]
    return seg.feed(samples) + seg.flush()
