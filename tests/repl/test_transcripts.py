"""Every transcripts/**/*.transcript replays cleanly against the real Session."""

from __future__ import annotations

from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
CASES = sorted(p.relative_to(ROOT).as_posix() for p in (ROOT / "transcripts").rglob("*.transcript"))


@pytest.mark.parametrize("rel", CASES, ids=CASES)
def test_transcript(rel: str, monkeypatch: pytest.MonkeyPatch) -> None:
    # Imported here so that, with no transcripts yet, collection never needs the session.
    from repl.replay import replay_file
    from repl.transcript import TranscriptError

    monkeypatch.chdir(ROOT)  # messages then read `transcripts/x.transcript:LINE: ...`
    try:
        result = replay_file(rel)
    except TranscriptError as e:
        pytest.fail(str(e), pytrace=False)
    if not result.passed:
        pytest.fail("\n".join(result.messages) + "\n\n" + result.diff, pytrace=False)
