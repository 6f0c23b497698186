"""Recordings: reading WAV files (PCM or float, any rate, any channels) into 16 kHz mono samples.

Whatever path a person gives is checked before it is read: only a regular file is opened (never a device
such as /dev/zero, a named pipe, a directory or a socket), it may be at most MAX_BYTES long, and the
audio its header announces at most MAX_SECONDS. Each refusal is a SpeechError naming the path.
"""
from __future__ import annotations

import os
import stat
import struct
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

from repl.speech.errors import SpeechError

if TYPE_CHECKING:
    import numpy as np
else:
    class _Numpy:
        """numpy, imported at first use: the REPL starts without it (0.15 s) until audio arrives."""

        def __getattr__(self, name: str) -> Any:
            import numpy

            globals()["np"] = numpy
            return getattr(numpy, name)

    np = _Numpy()

RATE = 16000  # what both engines' models take

# The most a recording may hold: 100 MB of file (ten minutes of 16 kHz mono 16-bit audio is 19 MB) and ten
# minutes of audio as its header gives it (decoding takes about a fifth of that).
MAX_BYTES = 100_000_000
MAX_SECONDS = 600.0
SIZE_HINT = "convert it to 16 kHz mono (e.g. sox IN -r 16000 -c 1 -b 16 OUT.wav) or cut it shorter"
LENGTH_HINT = "cut it into shorter ones (e.g. sox IN OUT.wav trim 0 10:00)"

_PCM, _FLOAT, _EXTENSIBLE = 1, 3, 0xFFFE
_ENCODINGS = {2: "ADPCM", 6: "A-law", 7: "mu-law", 0x11: "IMA ADPCM", 0x55: "MP3"}
_UNKNOWN_SIZE = 0xFFFFFFFF  # what a writer that could not seek back puts in the data chunk's size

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
    data = read_recording_bytes(path)
    path = Path(path)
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


def shown(path: str | Path) -> str:
    """A path as given, for a message: as it is, unless it holds characters a terminal would not show."""
    text = os.fsdecode(path)
    return text if text.isprintable() else repr(text)


_KINDS = ((stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a named pipe"), (stat.S_ISCHR, "a device"),
          (stat.S_ISBLK, "a device"), (stat.S_ISSOCK, "a socket"))


def _not_a_file(mode: int) -> str | None:
    """What a file of this mode is, when it is not a regular file."""
    if stat.S_ISREG(mode):
        return None
    return next((kind for test, kind in _KINDS if test(mode)), "not a regular file")


def _size(size: int) -> str:
    return f"{size / 1e9:.1f} GB" if size >= 1e9 else f"{size / 1e6:.0f} MB"


def read_recording_bytes(path: str | Path) -> bytes:
    """The bytes of a recording, or a SpeechError naming the path: the path must name a regular file
    (checked before opening, so a named pipe cannot block and /dev/zero cannot fill the memory) of at
    most MAX_BYTES."""
    name = shown(path)
    try:
        st = os.stat(path)
    except ValueError:  # os.stat's answer to a NUL character
        raise SpeechError(f"Cannot read the recording {name}: a path cannot hold a NUL character.") from None
    except OSError as err:
        raise SpeechError(f"Cannot read the recording {name}: {err.strerror or err}.") from None
    kind = _not_a_file(st.st_mode)
    if kind is not None:
        raise SpeechError(f"Cannot read the recording {name}: it is {kind}, not a file.")
    if st.st_size > MAX_BYTES:
        raise SpeechError(f"Cannot read the recording {name}: it is {_size(st.st_size)}, and recordings of at "
                          f"most {_size(MAX_BYTES)} are read; {SIZE_HINT}.")
    try:
        # O_NONBLOCK: should a named pipe have taken the file's place since the check, opening it does not wait
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_NOCTTY", 0) | getattr(os, "O_CLOEXEC", 0))
    except OSError as err:
        raise SpeechError(f"Cannot read the recording {name}: {err.strerror or err}.") from None
    with os.fdopen(fd, "rb") as f:
        kind = _not_a_file(os.fstat(f.fileno()).st_mode)
        if kind is not None:
            raise SpeechError(f"Cannot read the recording {name}: it is {kind}, not a file.")
        try:
            data = f.read(MAX_BYTES + 1)  # a file still growing stops here
        except OSError as err:
            raise SpeechError(f"Cannot read the recording {name}: {err.strerror or err}.") from None
    if len(data) > MAX_BYTES:
        raise SpeechError(f"Cannot read the recording {name}: it is more than {_size(MAX_BYTES)}, and recordings "
                          f"of at most {_size(MAX_BYTES)} are read; {SIZE_HINT}.")
    return data


def _duration(seconds: float) -> str:
    """3 h 12 min, 10 min, 10 min 30 s"""
    if seconds >= 3600:
        return f"{seconds // 3600:.0f} h {seconds % 3600 // 60:.0f} min"
    whole = round(seconds)
    return f"{whole // 60} min" + (f" {whole % 60} s" if whole % 60 else "")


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
    """The format and the audio's bytes; a SpeechError when they cannot be read, or when the header says
    the audio lasts longer than MAX_SECONDS (told before anything is decoded)."""
    name = shown(path)
    if len(data) < 12 or data[:4] not in (b"RIFF", b"RIFX") or data[8:12] != b"WAVE":
        raise SpeechError(f"{name} is not a WAV recording (it has no RIFF/WAVE header).")
    if data[:4] == b"RIFX":
        raise SpeechError(f"{name} is a big-endian (RIFX) WAV file; only little-endian WAV is read.")
    fmt_chunk = None
    pcm = None
    declared = 0  # the data chunk's size as its header gives it
    at = 12
    while at + 8 <= len(data):
        cid, size = data[at : at + 4], struct.unpack("<I", data[at + 4 : at + 8])[0]
        body = data[at + 8 : at + 8 + size]
        if cid == b"fmt ":
            fmt_chunk = body
        elif cid == b"data":
            pcm = body
            declared = len(body) if size == _UNKNOWN_SIZE else size
            if fmt_chunk is not None:
                break
        at += 8 + size + (size & 1)
    if fmt_chunk is None or len(fmt_chunk) < 16:
        raise SpeechError(f"{name} is a damaged WAV file: it has no format chunk.")
    if pcm is None:
        raise SpeechError(f"{name} is a damaged WAV file: it has no audio data.")
    fmt, channels, rate, _, _, bits = struct.unpack("<HHIIHH", fmt_chunk[:16])
    if fmt == _EXTENSIBLE and len(fmt_chunk) >= 26:
        fmt = struct.unpack("<H", fmt_chunk[24:26])[0]
    if fmt not in (_PCM, _FLOAT):
        encoding = _ENCODINGS.get(fmt, f"format {fmt}")
        raise SpeechError(f"{name} is {encoding}-encoded; convert it to PCM WAV (e.g. sox IN -b 16 OUT.wav).")
    if channels < 1 or rate < 1000:
        raise SpeechError(f"{name} is a damaged WAV file: {channels} channels at {rate} Hz.")
    if (fmt == _PCM and bits not in (8, 16, 24, 32)) or (fmt == _FLOAT and bits not in (32, 64)):
        raise SpeechError(f"{name} has {bits}-bit samples, which cannot be read.")
    seconds = declared / (channels * bits // 8) / rate
    if seconds > MAX_SECONDS:
        raise SpeechError(f"Cannot read the recording {name}: its header says it holds {_duration(seconds)} of "
                          f"audio, and recordings of at most {_duration(MAX_SECONDS)} are heard; {LENGTH_HINT}.")
    return fmt, channels, rate, bits, pcm


def _decode(pcm: bytes, fmt: int, bits: int, channels: int, path: Path) -> np.ndarray:
    """Samples as float in [-1, 1], shaped (frames, channels)."""
    width = bits // 8
    usable = len(pcm) - len(pcm) % (width * channels)
    if usable == 0:
        raise SpeechError(f"{shown(path)} holds no audio.")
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
