"""`:hear FILE.wav` decodes off the prompt's loop: the world and the prompt go on meanwhile, the toolbar shows how
far it got, and Ctrl-C stops it (nothing of the recording is then said).

Before: `:hear` decoded on the loop, so a 60-second recording froze the prompt and the world for 35 s."""
from __future__ import annotations

import asyncio
import wave
from pathlib import Path

from repl.hearing import Hearing
from repl.session import Session
from repl.speech.feed import speech_for

AUDIO = Path(__file__).resolve().parents[1] / "audio"


def _long_recording(tmp_path: Path, times: int = 6) -> Path:
    """Several utterances one after another, with a second of silence between."""
    parts = [AUDIO / f"{n}.en-us.wav" for n in ("go_beta", "actually_alpha", "pick_red")] * (times // 3)
    out = tmp_path / "long.wav"
    with wave.open(str(parts[0]), "rb") as first:
        params = first.getparams()
    silence = b"\0" * params.sampwidth * params.framerate
    with wave.open(str(out), "wb") as w:
        w.setparams(params)
        for p in parts:
            with wave.open(str(p), "rb") as r:
                w.writeframes(r.readframes(r.getnframes()) + silence)
    return out


def test_the_world_and_the_loop_go_on_while_a_recording_is_decoded(tmp_path):
    session, hearing = Session("office"), Hearing()
    session.say("Go to the Beta desk.")
    path = _long_recording(tmp_path)
    seen: list[str] = []

    async def main() -> str:
        task = asyncio.create_task(hearing.run(session, str(path)))
        start, ticks = session.time, 0
        while not task.done():  # the prompt's loop: it ticks the world while the decoding runs
            session.advance(0.05)
            ticks += 1
            if (p := hearing.progress()) is not None:
                seen.append(p)
            await asyncio.sleep(0.01)
        assert ticks > 3 and session.time > start
        return await task

    said = asyncio.run(main())
    assert "6 utterances" in said, said
    assert any("decoding long.wav" in p and "of 6" in p for p in seen), seen[:3]
    assert len([i for i in speech_for(session).queue if i.kind == "heard"]) == 6
    assert not hearing.busy


def test_ctrl_c_stops_the_decoding_and_nothing_of_it_is_said(tmp_path):
    session, hearing = Session("office"), Hearing()
    path = _long_recording(tmp_path, times=9)

    async def main() -> str:
        task = asyncio.create_task(hearing.run(session, str(path)))
        while hearing.progress() is None or " 0 of " in hearing.progress():
            await asyncio.sleep(0.01)
        task.cancel()  # what Ctrl-C at the prompt does to the task
        return await task

    said = asyncio.run(main())
    assert "stopped" in said and "Ctrl-C" in said, said
    assert not [i for i in speech_for(session).queue if i.kind == "heard"]
    assert not hearing.busy


def test_a_recording_that_cannot_be_read_is_said_and_the_session_goes_on(tmp_path):
    bad = tmp_path / "bad.wav"
    bad.write_bytes(b"RIFF nonsense")
    said = asyncio.run(Hearing().run(Session("office"), str(bad)))
    assert said and "bad.wav" in said


def test_the_prompt_hands_hear_with_a_file_to_the_thread_and_keeps_the_rest():
    from repl.worker import hear_argument

    assert hear_argument(":hear tests/audio/go_beta.en-us.wav") == "tests/audio/go_beta.en-us.wav"
    assert hear_argument(":HEAR 'my file.wav'") == "my file.wav"
    assert hear_argument(":hear") is None and hear_argument("hear me") is None and hear_argument(":help") is None
