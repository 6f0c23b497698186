"""Pictures of the world: `:snapshot`, `replay --frames/--gif`, and the `--window` mirror, read back from pixels.

Points of the world are found in a picture with the renderer's own Viewport.to_pixel, so a test checks that
the robot, a block and a desk are drawn where the physics says they are, not merely that a file appeared.
"""
from __future__ import annotations

import asyncio
import math
import sys
from pathlib import Path

import numpy as np
import pexpect
import pytest
from PIL import Image, ImageSequence

from repl.cli import main
from repl.commands import dispatch
from repl.pictures import GIF_SIZE, SNAPSHOT_SIZE, Recorder
from repl.replay import replay_file
from repl.session import Session
from repl.transcript import parse
from repl.window import NO_PYGAME, open_window, start_window
from sim2d.picture import FLOOR, ROBOT, ROBOT_EDGE, Viewport, colour_of, place_colour
from sim2d.world import ROBOT_RADIUS

ROOT = Path(__file__).resolve().parents[2]
SCENARIO_1 = ROOT / "transcripts/office/scenario1_correction_mid_drive.transcript"
SCENARIO_5 = ROOT / "transcripts/kitchen/scenario5_undo.transcript"


def near(a: tuple[int, ...], b: tuple[int, ...], by: int = 12) -> bool:
    return all(abs(x - y) <= by for x, y in zip(a[:3], b[:3]))


def at(img: Image.Image, vp: Viewport, x: float, y: float) -> tuple[int, int, int]:
    px, py = vp.to_pixel(x, y)
    return img.convert("RGB").getpixel((int(px), int(py)))  # type: ignore[return-value]


def driving_session() -> Session:
    """The office, the robot two seconds into its drive to the Beta desk: it is neither at its start nor there."""
    s = Session(world="office")
    s.say("Go to the Beta desk.")
    s.advance(2.0)
    assert s.running() == "goTo(beta_desk)"
    return s


# -- :snapshot ----------------------------------------------------------------------------------------


def test_snapshot_draws_robot_block_and_desk_where_the_state_says(tmp_path: Path) -> None:
    s = driving_session()
    out = tmp_path / "now.png"
    reply = str(dispatch(s, f":snapshot {out}"))
    assert reply.startswith(f"Wrote {out}")
    img = Image.open(out)
    vp = Viewport.fit(s.world, SNAPSHOT_SIZE)  # the snapshot's own mapping from metres to pixels
    assert img.width == vp.width and img.height > vp.height  # a caption strip below the map

    x, y, heading = s.world.robot_pose
    assert near(at(img, vp, x, y), ROBOT_EDGE) or near(at(img, vp, x, y), ROBOT)
    # the heading: the nose line runs ahead of the centre, the body's fill is behind it
    ahead = (x + 0.7 * ROBOT_RADIUS * math.cos(math.radians(heading)), y + 0.7 * ROBOT_RADIUS * math.sin(math.radians(heading)))
    behind = (x - 0.6 * ROBOT_RADIUS * math.cos(math.radians(heading)), y - 0.6 * ROBOT_RADIUS * math.sin(math.radians(heading)))
    assert near(at(img, vp, *ahead), ROBOT_EDGE)
    assert near(at(img, vp, *behind), ROBOT)
    start = s.world.spec.robot
    assert math.hypot(x - start.x, y - start.y) > 3 * ROBOT_RADIUS
    assert near(at(img, vp, start.x, start.y), FLOOR)  # it has left its start: floor is drawn there now

    bx, by = s.world.where("red_block")  # type: ignore[misc]
    red = colour_of("red")
    assert red is not None and near(at(img, vp, bx, by), red)
    desk = s.world.places["alpha_desk"]
    wood = place_colour(desk.kind, desk.label, desk.solid)
    # a point of the desk away from its block and its label
    assert near(at(img, vp, desk.x + desk.width / 2 - 0.1, desk.y + desk.depth / 2 - 0.1), wood)
    assert near(at(img, vp, desk.x + desk.width / 2 + 0.3, desk.y), FLOOR)  # and just beside it, floor


def test_snapshot_draws_what_the_robot_holds_where_it_holds_it(tmp_path: Path) -> None:
    s = Session(world="office")
    start = s.world.where("red_block")
    s.say("Pick up the red block.")
    assert s.run_until_idle(120)
    assert s.world.held == "red_block"
    out = tmp_path / "holding.png"
    dispatch(s, f":snapshot {out}")
    img = Image.open(out)
    vp = Viewport.fit(s.world, SNAPSHOT_SIZE)
    red = colour_of("red")
    assert red is not None
    hx, hy = s.world.where("red_block")  # type: ignore[misc]
    assert near(at(img, vp, hx, hy), red)
    assert not near(at(img, vp, *start), red)  # type: ignore[misc]  # no longer drawn on the desk


@pytest.mark.parametrize("given, said", [
    ("{tmp}/no/such/dir/x.png", "there is no directory"),
    ("{tmp}/a_file/x.png", "is a file, not a directory"),
    ("{tmp}", "is a directory"),
    ("{tmp}/x.jpg", "A snapshot is a PNG picture"),
    ("", "Usage: :snapshot FILE.png"),
    ("{tmp}/x\x00y.png", "not a file name"),  # found by `doinstead fuzz`
    ("{tmp}/" + "x" * 300 + ".png", "the name is too long"),
])
def test_snapshot_that_cannot_be_written_is_one_line_and_the_session_goes_on(tmp_path: Path, given: str, said: str) -> None:
    (tmp_path / "a_file").write_text("not a directory")
    s = driving_session()
    reply = str(dispatch(s, ":snapshot " + given.format(tmp=tmp_path)))
    assert said in reply and "\n" not in reply
    assert s.say("Actually, go to the Alpha desk.") == ["OK."]
    assert s.run_until_idle(60) and ("at", "robot", "alpha_desk") in s.facts()


def test_snapshot_is_written_only_to_a_name_ending_in_png(tmp_path: Path) -> None:
    """A stray word after :snapshot (or the fuzzer's "-1") leaves no file behind; a kitchen.png is written."""
    s = Session(world="kitchen")
    assert str(dispatch(s, f":snapshot {tmp_path / 'kitchen'}")) == "A snapshot is a PNG picture: name it kitchen.png, not kitchen."
    assert not list(tmp_path.iterdir())
    assert str(dispatch(s, f":snapshot {tmp_path / 'kitchen.PNG'}")).startswith("Wrote")
    assert Image.open(tmp_path / "kitchen.PNG").format == "PNG"


# -- replay --frames and --gif --------------------------------------------------------------------------


@pytest.mark.parametrize("transcript", [SCENARIO_1, SCENARIO_5], ids=["scenario1", "scenario5"])
def test_replay_frames_writes_a_png_per_step(tmp_path: Path, transcript: Path, capsys: pytest.CaptureFixture[str]) -> None:
    frames = tmp_path / "frames"
    assert main(["replay", "--frames", str(frames), str(transcript)]) == 0
    assert "1 passed, 0 failed" in capsys.readouterr().out
    steps = parse(transcript.read_text(), str(transcript)).steps
    pngs = sorted(frames.glob("*.png"))
    assert len(pngs) == len(steps) + 1  # the start, then one after each step
    images = [Image.open(p) for p in pngs]
    assert len({im.size for im in images}) == 1  # one scale throughout: the world does not jump about
    assert all(p.stat().st_size < 150_000 for p in pngs)
    # what happened is in the pictures: the first and last frames differ, as the robot moved
    assert images[0].convert("RGB").tobytes() != images[-1].convert("RGB").tobytes()


def robot_centre(frame: Image.Image) -> tuple[float, float] | None:
    """Where the robot's red is in a GIF frame (a mean of its pixels), or None when it is not there."""
    rgb = np.asarray(frame.convert("RGB")).astype(int)
    rows, cols = np.nonzero((np.abs(rgb - np.array(ROBOT)) <= 20).all(axis=2))
    return None if len(rows) == 0 else (float(cols.mean()), float(rows.mean()))


def test_replay_gif_of_scenario_1_shows_the_robot_drive_and_the_utterances(tmp_path: Path) -> None:
    gif = tmp_path / "s1.gif"
    assert main(["replay", "--gif", str(gif), str(SCENARIO_1)]) == 0
    im = Image.open(gif)
    assert im.n_frames > 10  # sampled through time, not only a frame per step
    assert max(im.size) == GIF_SIZE or im.width == GIF_SIZE
    assert gif.stat().st_size < 150_000
    frames = [f.copy() for f in ImageSequence.Iterator(im)]
    centres = [c for c in map(robot_centre, frames) if c is not None]
    assert len({(round(x), round(y)) for x, y in centres}) >= 8  # the robot is seen in many places: it drives
    # it ends at the Alpha desk's zone, where the transcript says it stops
    s = Session(world="office")
    vp = Viewport.fit(s.world, GIF_SIZE)
    zone = s.world.places["alpha_desk"].zone
    zx, zy = vp.to_pixel(zone.x, zone.y)
    assert math.hypot(centres[-1][0] - zx, centres[-1][1] - zy) <= vp.length(zone.radius)
    # the caption strip changes when something is said: the first frame's and the correction's differ
    strip = (0, vp.height + 1, vp.width, frames[0].height)
    strips = {f.convert("RGB").crop(strip).tobytes() for f in frames}
    assert len(strips) > 2


def test_replay_gif_of_scenario_5_is_small_and_captioned_with_what_was_said(tmp_path: Path) -> None:
    gif = tmp_path / "s5.gif"
    watch = Recorder(None, gif)
    result = replay_file(SCENARIO_5, watch=watch)
    assert result.passed
    assert watch.finish() == [gif]
    im = Image.open(gif)
    assert 10 < im.n_frames <= 130 and gif.stat().st_size < 150_000  # the frame cap keeps a long run small
    said = {c[0] for c in watch.captions}
    assert "> Deliver meal number three." in said and "> Deliver meal number one instead." in said
    assert any("First I'll put" in c[1] for c in watch.captions)


def test_pictures_do_not_change_what_passes_or_fails(tmp_path: Path) -> None:
    plain = replay_file(SCENARIO_1)
    watched = replay_file(SCENARIO_1, watch=Recorder(tmp_path / "f", tmp_path / "x.gif"))
    assert (plain.passed, plain.actual) == (watched.passed, watched.actual)
    wrong = tmp_path / "wrong.transcript"
    wrong.write_text(SCENARIO_1.read_text().replace("? (at robot alpha_desk)", "? (at robot beta_desk)"))
    assert main(["replay", "--gif", str(tmp_path / "w.gif"), str(wrong)]) == 1
    assert Image.open(tmp_path / "w.gif").n_frames > 1  # the failing run is drawn too, for the bug report


@pytest.mark.parametrize("args, said", [
    (["--gif", "{tmp}/none/x.gif"], "there is no directory"),
    (["--gif", "{tmp}/x.png"], "--gif writes a GIF"),
    (["--frames", "{tmp}/a_file"], "it is a file, not a directory"),
])
def test_replay_pictures_that_cannot_be_written_are_one_line(tmp_path: Path, args: list[str], said: str,
                                                            capsys: pytest.CaptureFixture[str]) -> None:
    (tmp_path / "a_file").write_text("x")
    assert main(["replay", *[a.format(tmp=tmp_path) for a in args], str(SCENARIO_1)]) == 2
    err = capsys.readouterr().err.strip()
    assert said in err and "\n" not in err


def test_replay_gif_takes_one_transcript(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["replay", "--gif", str(tmp_path / "x.gif"), str(SCENARIO_1), str(SCENARIO_5)]) == 2
    assert "give one transcript" in capsys.readouterr().err


def test_replay_frames_of_several_transcripts_go_in_a_folder_each(tmp_path: Path) -> None:
    assert main(["replay", "--frames", str(tmp_path), str(SCENARIO_1), str(SCENARIO_5)]) == 0
    assert {p.name for p in tmp_path.iterdir()} == {SCENARIO_1.stem, SCENARIO_5.stem}


# -- --window ------------------------------------------------------------------------------------------


def test_window_shows_the_robot_where_it_is(monkeypatch: pytest.MonkeyPatch) -> None:
    pytest.importorskip("pygame")
    monkeypatch.setenv("SDL_VIDEODRIVER", "dummy")  # a window without a screen, as on CI
    s = Session(world="office")
    window, problem = open_window(s)
    assert problem is None and window is not None
    try:
        x, y, _ = s.world.robot_pose
        assert near(window.pixel(x, y), ROBOT) or near(window.pixel(x, y), ROBOT_EDGE)
        s.say("Go to the Beta desk.")
        assert s.run_until_idle(60)
        assert window.update()
        nx, ny, _ = s.world.robot_pose
        assert near(window.pixel(nx, ny), ROBOT) or near(window.pixel(nx, ny), ROBOT_EDGE)
        assert near(window.pixel(x, y), FLOOR)  # the mirror follows the robot
    finally:
        window.close()
    assert not window.update()


def test_without_pygame_the_window_is_one_line_and_nothing_else(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setitem(sys.modules, "pygame", None)  # what `import pygame` meets when it is not installed
    s = Session(world="office")
    assert open_window(s) == (None, NO_PYGAME)
    told: list[str] = []

    async def repl_starts() -> None:
        start_window(s, told.append)()

    asyncio.run(repl_starts())
    assert told == [NO_PYGAME] and "pip install" in NO_PYGAME


def test_repl_with_window_takes_instructions(tmp_path: Path) -> None:
    """`doinstead --window` in a terminal: the window is announced (or its absence said), and the REPL works."""
    child = pexpect.spawn(
        sys.executable, [str(ROOT / "tests/fast_repl.py"), "4", "--window", "--history", str(tmp_path / "h")],
        env={"TERM": "xterm", "PATH": "/usr/bin:/bin", "HOME": str(tmp_path), "NO_COLOR": "1",
             "PROMPT_TOOLKIT_NO_CPR": "1", "SDL_VIDEODRIVER": "dummy"},
        encoding="utf-8", dimensions=(40, 120), timeout=30, cwd=str(ROOT),
    )
    try:
        child.expect(["The world is shown in a window", "No window: --window needs pygame"])
        child.sendline("Go to the Beta desk.")
        child.expect("robot: OK.")
        child.expect(r"done: go to the Beta desk")
        child.sendline(":quit")
        child.expect(pexpect.EOF)
    finally:
        child.terminate(force=True)


def test_readme_shows_committed_frames_of_scenarios_1_and_5_and_they_are_small() -> None:
    readme = (ROOT / "README.md").read_text()
    for name in ("scenario1.png", "scenario5.png", "scenario1.gif"):
        path = ROOT / "transcripts/pictures" / name
        assert f"transcripts/pictures/{name}" in readme
        assert path.stat().st_size < 150_000
        assert Image.open(path).size[0] in (SNAPSHOT_SIZE, GIF_SIZE)
