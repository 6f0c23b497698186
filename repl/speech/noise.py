"""Room noise and speaking speed for measuring (doinstead bench-speech): a recording mixed with noise at a
given signal-to-noise ratio, and a recording played faster or slower.

The noise is pink (power falling 3 dB an octave, as the hum and rumble of a room does, unlike white hiss),
made with numpy from a fixed seed, so a measurement is the same each run. The SNR is the speech's power
over the noise's, the speech's measured over its loud part (frames within 30 dB of the loudest), so the
pauses a recording has around its words do not make it seem quieter than it is.
"""
from __future__ import annotations

import numpy as np

from repl.speech.audio import resample, to_int16

NOISE_LEVELS = (20.0, 10.0, 5.0)  # dB SNR, as the issue asks
SPEEDS = (0.85, 1.15)  # played this much faster (>1) or slower (<1): pitch moves with it, as a tape's


def pink(n: int, seed: int = 0) -> np.ndarray:
    """`n` samples of unit-power pink noise: white noise shaped by 1/sqrt(f) in the frequency domain."""
    rng = np.random.default_rng(seed)
    spectrum = np.fft.rfft(rng.standard_normal(n))
    f = np.arange(len(spectrum), dtype=np.float64)
    f[0] = 1.0
    out = np.fft.irfft(spectrum / np.sqrt(f), n)
    return out / (np.sqrt(np.mean(out ** 2)) or 1.0)


def speech_power(samples: np.ndarray, frame: int = 400) -> float:
    x = samples.astype(np.float64)
    n = len(x) // frame
    if n == 0:
        return float(np.mean(x ** 2)) if len(x) else 0.0
    powers = np.mean(x[: n * frame].reshape(n, frame) ** 2, axis=1)
    loud = powers[powers >= powers.max() * 1e-3]
    return float(np.mean(loud))


def with_noise(samples: np.ndarray, snr_db: float, seed: int = 0) -> np.ndarray:
    """`samples` (int16) mixed with pink noise `snr_db` below the speech."""
    power = speech_power(samples)
    noise = pink(len(samples), seed) * np.sqrt(power / 10 ** (snr_db / 10))
    return np.clip(samples.astype(np.float64) + noise, -32768, 32767).astype(np.int16)


def at_speed(samples: np.ndarray, speed: float, rate: int = 16000) -> np.ndarray:
    """`samples` played `speed` times as fast (resampled: shorter and higher above 1)."""
    return to_int16(resample(samples.astype(np.float64) / 32768.0, int(round(rate * speed)), rate))
