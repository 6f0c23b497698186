"""Recordings: reading WAV files (PCM or float, any rate, any channels) into 16 kHz mono samples."""
from __future__ import annotations

import struct
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from repl.speech.errors import SpeechError

RATE = 16000  # what both engines' models take

_PCM, _FLOAT, _EXTENSIBLE = 1, 3, 0xFFFE
_ENCODINGS = {2: "ADPCM", 6: "A-law", 7: "mu-law", 0x11: "IMA ADPCM", 0x55: "MP3"}


@dataclass(frozen=True)
class Recording:
    """Mono samples as int16 at `rate`, and what was done to get them."""

    samples: np.ndarray
    rate: int
    notes: tuple[str, ...] = ()

    @property
    def seconds(self) -> float:
        return len(self.samples) / self.rate


def read_wav(path: str | Path) -> Recording:
    """A WAV file as 16 kHz mono int16; other rates are resampled and channels mixed down (noted).
    Anything else is a SpeechError saying what is wrong with the file."""
    path = Path(path)
    try:
        data = path.read_bytes()
    except OSError as err:
        raise SpeechError(f"Cannot read the recording {path}: {err.strerror or err}.") from None
    fmt, channels, rate, bits, pcm = _parse(data, path)
    samples = _decode(pcm, fmt, bits, channels, path)
    notes = []
    if channels > 1:
        samples = samples.mean(axis=1)
        notes.append(f"mixed {channels} channels to mono")
    else:
        samples = samples[:, 0]
    if rate != RATE:
        samples = resample(samples, rate, RATE)
        notes.append(f"resampled from {rate} Hz to {RATE} Hz")
    return Recording(to_int16(samples), RATE, tuple(notes))


def to_int16(samples: np.ndarray) -> np.ndarray:
    """Float samples in [-1, 1] to int16."""
    return np.clip(np.round(samples * 32767.0), -32768, 32767).astype(np.int16)


def resample(samples: np.ndarray, rate: int, to: int) -> np.ndarray:
    """Band-limited resampling through the spectrum (what is above the new Nyquist frequency is dropped)."""
    if rate == to or len(samples) == 0:
        return samples.astype(np.float64)
    n = len(samples)
    m = max(1, round(n * to / rate))
    spectrum = np.fft.rfft(samples.astype(np.float64))
    keep = m // 2 + 1
    out = np.zeros(keep, dtype=complex)
    k = min(keep, len(spectrum))
    out[:k] = spectrum[:k]
    return np.fft.irfft(out, m) * (m / n)


def write_wav(path: str | Path, samples: np.ndarray, rate: int = RATE) -> None:
    """int16 mono samples to a WAV file (for tests and saving what the microphone heard)."""
    import wave

    with wave.open(str(path), "wb") as w:
        w.setnchannels(1)
        w.setsampwidth(2)
        w.setframerate(rate)
        w.writeframes(np.asarray(samples, dtype="<i2").tobytes())


def _parse(data: bytes, path: Path) -> tuple[int, int, int, int, bytes]:
    if len(data) < 12 or data[:4] not in (b"RIFF", b"RIFX") or data[8:12] != b"WAVE":
        raise SpeechError(f"{path.name} is not a WAV recording (it has no RIFF/WAVE header).")
    if data[:4] == b"RIFX":
        raise SpeechError(f"{path.name} is a big-endian (RIFX) WAV file; only little-endian WAV is read.")
    fmt_chunk = None
    pcm = None
    at = 12
    while at + 8 <= len(data):
        cid, size = data[at : at + 4], struct.unpack("<I", data[at + 4 : at + 8])[0]
        body = data[at + 8 : at + 8 + size]
        if cid == b"fmt ":
            fmt_chunk = body
        elif cid == b"data":
            pcm = body
            if fmt_chunk is not None:
                break
        at += 8 + size + (size & 1)
    if fmt_chunk is None or len(fmt_chunk) < 16:
        raise SpeechError(f"{path.name} is a damaged WAV file: it has no format chunk.")
    if pcm is None:
        raise SpeechError(f"{path.name} is a damaged WAV file: it has no audio data.")
    fmt, channels, rate, _, _, bits = struct.unpack("<HHIIHH", fmt_chunk[:16])
    if fmt == _EXTENSIBLE and len(fmt_chunk) >= 26:
        fmt = struct.unpack("<H", fmt_chunk[24:26])[0]
    if fmt not in (_PCM, _FLOAT):
        name = _ENCODINGS.get(fmt, f"format {fmt}")
        raise SpeechError(f"{path.name} is {name}-encoded; convert it to PCM WAV (e.g. sox IN -b 16 OUT.wav).")
    if channels < 1 or rate < 1000:
        raise SpeechError(f"{path.name} is a damaged WAV file: {channels} channels at {rate} Hz.")
    if (fmt == _PCM and bits not in (8, 16, 24, 32)) or (fmt == _FLOAT and bits not in (32, 64)):
        raise SpeechError(f"{path.name} has {bits}-bit samples, which cannot be read.")
    return fmt, channels, rate, bits, pcm


def _decode(pcm: bytes, fmt: int, bits: int, channels: int, path: Path) -> np.ndarray:
    """Samples as float in [-1, 1], shaped (frames, channels)."""
    width = bits // 8
    usable = len(pcm) - len(pcm) % (width * channels)
    if usable == 0:
        raise SpeechError(f"{path.name} holds no audio.")
    raw = pcm[:usable]
    if fmt == _FLOAT:
        x = np.frombuffer(raw, dtype="<f4" if bits == 32 else "<f8").astype(np.float64)
    elif bits == 8:
        x = (np.frombuffer(raw, dtype=np.uint8).astype(np.float64) - 128.0) / 128.0
    elif bits == 16:
        x = np.frombuffer(raw, dtype="<i2") / 32768.0
    elif bits == 24:
        b = np.frombuffer(raw, dtype=np.uint8).reshape(-1, 3).astype(np.int32)
        v = b[:, 0] | (b[:, 1] << 8) | (b[:, 2] << 16)
        x = np.where(v >= 1 << 23, v - (1 << 24), v) / float(1 << 23)
    else:
        x = np.frombuffer(raw, dtype="<i4") / 2147483648.0
    return np.clip(np.nan_to_num(x), -1.0, 1.0).reshape(-1, channels)
