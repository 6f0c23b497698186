"""The microphone: sounddevice's input stream, cut into utterances by the segmenter on a worker thread."""
from __future__ import annotations

import queue
import threading
from typing import Any, Callable

import numpy as np

from repl.guard import report
from repl.speech.audio import RATE
from repl.speech.errors import SpeechError
from repl.speech.vad import Segmenter

PORTAUDIO_HINT = "the PortAudio library is missing (Debian: apt-get install libportaudio2)"
NO_DEVICE_HINT = "use --wav FILE or :hear FILE to give a recording instead"

# What decoding an utterance can raise that is no bug: the engines' own SpeechError, pocketsphinx's
# RuntimeError and ValueError (a decoder that will not start or take the audio). Anything else is a bug.
DECODER_ERRORS = (SpeechError, RuntimeError, ValueError)


def sounddevice() -> Any:
    """The sounddevice module, or a SpeechError naming the Debian package that provides PortAudio."""
    try:
        import sounddevice as sd
    except OSError:  # sounddevice raises OSError when libportaudio cannot be loaded
        raise SpeechError(f"speech: cannot listen: {PORTAUDIO_HINT}.") from None
    except ImportError:
        raise SpeechError("speech: cannot listen: the sounddevice package is not installed (pip install sounddevice).") from None
    return sd


def input_device(sd: Any) -> tuple[str, int]:
    """The default input device's name and the rate to record at (16 kHz if it can, else its own)."""
    try:
        info = sd.query_devices(kind="input")
    except (sd.PortAudioError, ValueError) as err:
        raise SpeechError(f"speech: no audio input device ({err}); {NO_DEVICE_HINT}.") from None
    if not info or info.get("max_input_channels", 0) < 1:
        raise SpeechError(f"speech: no audio input device; {NO_DEVICE_HINT}.")
    try:
        sd.check_input_settings(samplerate=RATE, channels=1, dtype="int16")
        rate = RATE
    except (sd.PortAudioError, ValueError):
        rate = int(info.get("default_samplerate") or RATE)
    return str(info.get("name", "the default microphone")), rate


class Listener:
    """Records from the default microphone; each utterance goes to on_utterance(samples, rate) from a
    worker thread, and problems to on_message(text)."""

    def __init__(self, on_utterance: Callable[[np.ndarray, int], None], on_message: Callable[[str], None]) -> None:
        self.sd = sounddevice()
        self.device_name, self.rate = input_device(self.sd)
        self.on_utterance, self.on_message = on_utterance, on_message
        self._blocks: queue.Queue[np.ndarray | None] = queue.Queue()
        self._stream: Any = None
        self._worker: threading.Thread | None = None

    def start(self) -> None:
        sd = self.sd

        def callback(indata: np.ndarray, frames: int, time: Any, status: Any) -> None:
            self._blocks.put(indata[:, 0].copy())

        try:
            self._stream = sd.InputStream(samplerate=self.rate, channels=1, dtype="int16",
                                          blocksize=int(self.rate * 0.05), callback=callback)
            self._stream.start()
        except (sd.PortAudioError, ValueError) as err:
            self._stream = None
            raise SpeechError(f"speech: cannot open the microphone ({err}); {NO_DEVICE_HINT}.") from None
        self._worker = threading.Thread(target=self._run, name="doinstead-listener", daemon=True)
        self._worker.start()

    def _run(self) -> None:
        seg = Segmenter(self.rate)
        while True:
            block = self._blocks.get()
            if block is None:
                return
            try:
                utterances = seg.feed(block)
            except Exception as err:  # a bug in the segmenter: reported, and it starts afresh
                self._report(err)
                seg = Segmenter(self.rate)
                continue
            for utterance in utterances:
                try:
                    self.on_utterance(utterance.samples, self.rate)
                except DECODER_ERRORS as err:  # what a decoder raises on audio it cannot take: listening goes on
                    self.on_message(f"speech: could not decode an utterance ({type(err).__name__}: {err}).")
                except Exception as err:  # a bug: reported, not taken for a decoder's error; listening goes on
                    self._report(err)

    def _report(self, err: Exception) -> None:
        """An unexpected exception on the worker thread: one line (its traceback in a crash file)."""
        self.on_message(f"speech: {report('listening on the microphone', err)} Listening goes on.")

    def stop(self) -> None:
        try:
            if self._stream is not None:
                try:
                    self._stream.stop()
                    self._stream.close()
                except self.sd.PortAudioError:  # the device went away while listening: it is stopped all the same
                    pass
                self._stream = None
        finally:
            self._blocks.put(None)
            if self._worker is not None:
                self._worker.join(timeout=2)
                self._worker = None
