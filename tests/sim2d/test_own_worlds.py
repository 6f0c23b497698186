"""People's own worlds: a transcript names a world file beside it, and things are called by names of several
words ("seven up", "energy drink", "Lost and Found desk"), said whole even where a word is the robot's own."""
from __future__ import annotations

import os
import subprocess
import sys
import tempfile
from pathlib import Path

import pytest

from repl.commands import dispatch
from repl.replay import replay_file, replay_main
from repl.session import Session
from repl.speech import grammar as G
from repl.transcript import TranscriptError, parse
from sim2d import WorldError, load_world_spec

ROOT = Path(__file__).resolve().parents[2]
SHOP = ROOT / "transcripts" / "own_world" / "shop.toml"
TRANSCRIPT = "# world: {world}\n> Pick up the seven up.\n~ until idle\n? (holding robot seven_up)\n"


def place(tmp_path: Path, world_text: str, world: str = "shop.toml", sub: str = "convos") -> Path:
    """A transcript in tmp_path/sub that names `world`, and the world file where that name leads."""
    folder = tmp_path / sub
    folder.mkdir(parents=True, exist_ok=True)
    target = Path(world) if Path(world).is_absolute() else folder / world
    target.parent.mkdir(parents=True, exist_ok=True)
    target.write_text(world_text)
    path = folder / "t.transcript"
    path.write_text(TRANSCRIPT.format(world=world))
    return path


# -- a transcript's own world --------------------------------------------------------------------------------

@pytest.mark.parametrize("world", ["shop.toml", "worlds/my shop.toml", "../shared/shop.toml"])
def test_a_relative_world_file_is_read_beside_the_transcript(tmp_path: Path, world: str,
                                                             monkeypatch: pytest.MonkeyPatch) -> None:
    path = place(tmp_path, SHOP.read_text(), world)
    monkeypatch.chdir(ROOT)  # not where the transcript is: the path is the transcript's, not the shell's
    result = replay_file(path)
    assert result.passed, result.messages


def test_an_absolute_world_file_is_read_where_it_says(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    path = place(tmp_path, SHOP.read_text(), str(tmp_path / "elsewhere" / "shop.toml"))
    monkeypatch.chdir(ROOT)
    assert replay_file(path).passed


def test_a_missing_world_file_is_named_at_the_header(tmp_path: Path) -> None:
    path = tmp_path / "t.transcript"
    path.write_text("# a comment first\n" + TRANSCRIPT.format(world="nope.toml"))
    with pytest.raises(TranscriptError) as err:
        replay_file(path)
    assert str(err.value) == f"{path}:2: cannot open world 'nope.toml': {tmp_path / 'nope.toml'}: no such file"


@pytest.mark.parametrize("old, new, message", [
    ('colour = "green"', "colour = 3", "'colour' must be a string"),
    ('label = "seven up"', "label = seven up", "syntax error"),
    ('label = "seven up"', 'label = "7 up"', "label '7 up' must be words of letters"),
    ('label = "seven up"', 'label = "Shelf"', "label 'Shelf' is already the kind of 'shelf'"),
    ('label = "energy drink"', 'label = "Seven Up"', "label 'Seven Up' is already the label of 'seven_up'"),
])
def test_a_malformed_world_file_is_reported_at_its_own_line(tmp_path: Path, old: str, new: str, message: str) -> None:
    text = SHOP.read_text().replace(old, new)
    bad = text.splitlines().index(new) + 1
    path = place(tmp_path, text)
    with pytest.raises(TranscriptError) as err:
        replay_file(path)
    assert str(err.value).startswith(f"{path}:1: cannot open world 'shop.toml': {path.parent / 'shop.toml'}:{bad}: ")
    assert message in str(err.value)


def test_a_world_file_that_is_not_text_is_a_message(tmp_path: Path) -> None:
    (tmp_path / "shop.toml").write_bytes(b"name = \"\xff\xfe\"\n")
    path = tmp_path / "t.transcript"
    path.write_text(TRANSCRIPT.format(world="shop.toml"))
    with pytest.raises(TranscriptError, match=r"t.transcript:1: cannot open world 'shop.toml': .*shop.toml: cannot read"):
        replay_file(path)


def test_replay_of_a_bad_world_file_prints_file_and_line_without_a_traceback(tmp_path: Path) -> None:
    path = place(tmp_path, SHOP.read_text().replace("size = 0.1", "size = -0.1", 1))
    env = {**os.environ, "XDG_DATA_HOME": tempfile.mkdtemp(prefix="doinstead-test-")}
    out = subprocess.run([sys.executable, "-m", "repl", "replay", str(path)], capture_output=True, text=True,
                         cwd=ROOT, timeout=120, env=env)
    assert out.returncode == 1
    assert f"{path}:1: cannot open world 'shop.toml': {path.parent / 'shop.toml'}:" in out.stdout
    assert "Traceback" not in out.stdout + out.stderr


@pytest.mark.parametrize("value", ["my world", "shop.json", "shop.toml # a note", "/"])
def test_a_world_header_that_is_neither_a_name_nor_a_toml_file_says_both_forms(value: str) -> None:
    with pytest.raises(TranscriptError) as err:
        parse(f"# world: {value}\n> hi\n", "t.transcript")
    assert "expected like `# world: office` or `# world: my_world.toml`" in str(err.value)


def test_a_failing_replay_in_an_own_world_still_passes_the_others(tmp_path: Path,
                                                                  capsys: pytest.CaptureFixture[str]) -> None:
    good = place(tmp_path, SHOP.read_text(), sub="good")
    bad = place(tmp_path, "name = ", sub="bad")
    assert replay_main([str(bad), str(good)]) == 1
    out = capsys.readouterr().out
    assert f"PASS {good}" in out and f"FAIL {bad}" in out and "1 passed, 1 failed" in out


# -- names of several words ----------------------------------------------------------------------------------

# Said to a fresh session in the shop world, one after another (a second is a correction two seconds in);
# then what holds when the robot is idle.
PARAPHRASES = [
    (["Pick up the seven up."], [("holding", "robot", "seven_up")]),
    (["Pick the seven up up."], [("holding", "robot", "seven_up")]),
    (["Bring me the energy drink."], [("holding", "robot", "energy_drink")]),
    (["Grab the Seven Up from the shelf."], [("holding", "robot", "seven_up")]),
    (["Put the seven up on the counter."], [("on", "seven_up", "counter")]),
    (["Could you please pick up the energy drink?"], [("holding", "robot", "energy_drink")]),
    (["Take the seven up to the Lost and Found desk."], [("on", "seven_up", "lost_and_found")]),
    (["Go to the lost and found desk."], [("at", "robot", "lost_and_found")]),
    (["Pick up the sevn up."], [("holding", "robot", "seven_up")]),  # a typo in a name still reads
    (["Pick up the green can."], [("holding", "robot", "seven_up")]),  # and its colour and kind still name it
    # corrections
    (["Pick up the seven up.", "Actually, the energy drink."],
     [("holding", "robot", "energy_drink"), ("on", "seven_up", "shelf")]),
    (["Bring me the energy drink.", "No, the seven up."], [("holding", "robot", "seven_up")]),
    (["Pick up the energy drink.", "Sorry, I mean the seven up."], [("holding", "robot", "seven_up")]),
    (["Put the energy drink on the counter.", "No wait, the seven up."],
     [("on", "seven_up", "counter"), ("on", "energy_drink", "shelf")]),
    (["Pick up the seven up, I mean the energy drink."], [("holding", "robot", "energy_drink")]),
    (["Pick up the seven up.", "Not the seven up, the energy drink."], [("holding", "robot", "energy_drink")]),
    (["Pick up the energy drink.", "The seven up instead."], [("holding", "robot", "seven_up")]),
    (["Put the seven up on the counter.", "Actually, on the Lost and Found desk."],
     [("on", "seven_up", "lost_and_found")]),
]


@pytest.mark.parametrize("said, facts", PARAPHRASES, ids=[" / ".join(s) for s, _ in PARAPHRASES])
def test_names_of_several_words_are_understood_and_corrected(said: list[str], facts: list[tuple[str, ...]]) -> None:
    session = Session(str(SHOP))
    for text in said:
        replies = session.say(text)
        assert replies and replies[0] == "OK.", (text, replies)
        session.advance(2.0)
    assert session.run_until_idle(120)
    for fact in facts:
        assert fact in session.facts(), (fact, sorted(session.facts()))


def test_a_name_of_several_words_is_one_token_before_the_robot_s_own_words() -> None:
    lexicon = Session(str(SHOP)).lexicon
    tagged = [(t.kind, t.text) for t in lexicon.tag("pick up the seven up and put the seven up up")]
    assert tagged == [("V_PICK", "pick"), ("UP", "up"), ("DET", "the"), ("NAME", "seven up"), ("AND", "and"),
                      ("V_PUT", "put"), ("DET", "the"), ("NAME", "seven up"), ("UP", "up")]
    assert [t.text for t in lexicon.tag("the lost and found desk")] == ["the", "lost and found", "desk"]
    # out of the name its words are what they always were: a number, a direction
    assert [(t.kind, t.text) for t in lexicon.tag("move seven steps up")][1:] == [("NUM", "7"), ("STEP", "steps"),
                                                                               ("UP", "up")]


def test_the_robot_calls_a_labelled_thing_by_its_label() -> None:
    session = Session(str(SHOP))
    assert "Which can do you mean: the seven up or the energy drink?" in session.say("Pick up the can.")
    assert "the seven up" in str(dispatch(session, ":world"))


def test_the_speech_grammar_listens_for_names_of_several_words() -> None:
    g = G.build(Session(str(SHOP)).lexicon, grid=False)
    np = next(line for line in g.jsgf.splitlines() if line.startswith("<np> = "))
    assert "( seven up |" in np and "( energy drink |" in np and "lost and found" in np
    assert {"seven", "up", "energy", "drink", "lost", "found"} <= set(g.words)


def test_shipped_worlds_keep_their_names() -> None:
    # a world without labels reads as before: no object has a name of its own
    assert all(o.label == "" for o in load_world_spec("office").objects)
    with pytest.raises(WorldError, match="must be words of letters"):
        from sim2d.world_file import parse_world

        parse_world(SHOP.read_text().replace('label = "seven up"', 'label = "seven  up"'))
