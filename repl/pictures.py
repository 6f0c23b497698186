"""Pictures of a session's world: `:snapshot FILE.png`, and the frames and GIF of a transcript replay.

The drawing is sim2d.picture's; this module only chooses what to draw when, captions it and writes files.
"""
from __future__ import annotations

import errno
import os
from dataclasses import dataclass, field
from functools import lru_cache
from pathlib import Path
from typing import Any, Sequence

import numpy as np
from PIL import Image

from sim2d.picture import Viewport, draw, gif_palette
from sim2d.render import describe

SNAPSHOT_SIZE = 640  # pixels along a snapshot's or frame's longer side
GIF_SIZE = 360  # a GIF is smaller: it is many pictures
GIF_EVERY = 0.2  # simulated seconds between GIF frames while something moves
GIF_FRAME_MS = 100  # each such frame shows this long: the run plays at twice its simulated speed
GIF_HOLD_MS = 1500  # what was said stays up this long, so it can be read
GIF_MAX_FRAMES = 120  # a longer run keeps every k-th moving frame (the caption frames always stay)
UNCHANGED = 255  # the GIF palette's transparent index: gif_palette() uses fewer colours than this
CAPTION_LINES = 3
MOVED = 0.01  # metres (or degrees / 100): less than this between samples is standing still


class PictureError(Exception):
    """A picture that cannot be written; str() is one line saying why."""


def why_not_written(path: Path, err: OSError) -> str:
    """One line for a file that could not be written, naming what a person can fix."""
    parent = path.parent if str(path.parent) else Path(".")
    if err.errno == errno.ENAMETOOLONG:
        return f"Cannot write {path}: the name is too long."
    if err.errno == errno.ENOTDIR or (_exists(parent) and not _is_dir(parent)):
        return f"Cannot write {path}: {parent} is a file, not a directory."
    if err.errno == errno.ENOENT or not _exists(parent):
        return f"Cannot write {path}: there is no directory {parent}."
    if err.errno in (errno.EACCES, errno.EPERM, errno.EROFS):
        return f"Cannot write {path}: not allowed to write in {parent}."
    if err.errno == errno.EISDIR or _is_dir(path):
        return f"Cannot write {path}: it is a directory."
    return f"Cannot write {path}: {err.strerror or err}."


def save(img: Image.Image, path: Path, **options: Any) -> None:
    try:
        img.save(path, **options)
    except OSError as err:
        raise PictureError(why_not_written(path, err)) from None
    except ValueError:  # a NUL in the name: no system takes it
        raise PictureError(f"Cannot write {str(path)!r}: that is not a file name.") from None


def _exists(path: Path) -> bool:
    try:
        return path.exists()
    except (OSError, ValueError):
        return False


def _is_dir(path: Path) -> bool:
    """Path.is_dir, but False for a name no system can look up (too long, a NUL in it)."""
    try:
        return path.is_dir()
    except (OSError, ValueError):
        return False


def snapshot(session: Any, arg: str) -> str:
    """`:snapshot FILE.png`: the world as it is now, captioned with where the robot is and what it does."""
    name = arg.strip().strip("'\"")
    if not name:
        return "Usage: :snapshot FILE.png"
    path = Path(os.path.expanduser(name))
    if _is_dir(path):
        return f"{path} is a directory: give a file name, e.g. :snapshot {path / 'world.png'}"
    if path.suffix.lower() != ".png":  # asked for by name, so a stray word never leaves a file behind
        return f"A snapshot is a PNG picture: name it {path.with_suffix('.png').name}, not {path.name}."
    world = session.world
    img = draw(world, caption=[f"{session.world_name}, {world.time:.1f} s", describe(world)], size=SNAPSHOT_SIZE)
    try:
        save(img, path, format="PNG", optimize=True)
    except PictureError as err:
        return str(err)
    return f"Wrote {path} ({img.width}×{img.height})."


def caption(said: str, replies: Sequence[str], session: Any, step: str = "") -> list[str]:
    """Three lines: what was last said, what the robot answered, then the clock, the robot's action and
    (in a step's frame) the transcript line just run when it was not the saying."""
    running = session.running()
    doing = running if running else "idle" if session.idle() else "busy"
    return [said, "< " + " ".join(replies) if replies else "",
            f"{session.time:.1f} s · {doing}" + (f"   (after {step})" if step else "")]


@dataclass
class Recorder:
    """Watches a replay (repl.replay.replay_file's `watch`) and keeps its pictures: a PNG per step in
    `frames`, and a GIF of the whole run in `gif` whose captions are what was said."""

    frames: Path | None = None
    gif: Path | None = None
    written: list[Path] = field(default_factory=list)
    captions: list[list[str]] = field(default_factory=list)  # each GIF frame's caption, in order
    _png_view: Viewport | None = None
    _gif_view: Viewport | None = None
    _gif: list[tuple[Image.Image, int, bool]] = field(default_factory=list)  # frame, ms, a caption frame
    _said: str = ""
    _replies: list[str] = field(default_factory=list)
    _next_sample: float = 0.0
    _last_poses: dict[str, tuple[float, float, float]] = field(default_factory=dict)
    _last_session: Any = None
    problem: str | None = None  # why a picture could not be written; the replay goes on without it

    def begin(self, transcript: Any, session: Any) -> None:
        # fitted once, over the world file and where things are now: every frame is one size and scale
        if self.frames is not None:
            self._png_view = Viewport.fit(session.world, SNAPSHOT_SIZE)
            self._write_frame(session, [f"{Path(transcript.path).name}: world {session.world_name}", "", "start"])
        if self.gif is not None:
            self._gif_view = Viewport.fit(session.world, GIF_SIZE)
            self._add_gif(session, GIF_HOLD_MS, keep=True)

    def tick(self, session: Any) -> None:
        if self.gif is None or session.time + 1e-9 < self._next_sample:
            return
        self._next_sample = session.time + GIF_EVERY
        poses = session.world.body_positions()
        if _moved(self._last_poses, poses):
            self._add_gif(session, GIF_FRAME_MS, keep=False)

    def after(self, line: Any, session: Any, events: Sequence[Any]) -> None:
        """One transcript step is over: a PNG of it; a caption frame when something was said."""
        replies = [e.text for e in events if e.kind == "reply"]
        if line.kind == "say":
            self._said, self._replies = "> " + line.text, replies
        elif line.kind == "fault":
            self._said, self._replies = line.raw.strip(), replies
        elif replies:
            self._replies = replies
        if self.frames is not None:
            step = "" if line.kind == "say" else line.raw.split("#", 1)[0].strip()
            self._write_frame(session, caption(self._said, self._replies, session, step))
        if self.gif is not None and line.kind in ("say", "fault"):
            self._add_gif(session, GIF_HOLD_MS, keep=True)

    def finish(self) -> list[Path]:
        """Write the GIF (the PNGs are written as they come); the files written, in order."""
        if self.gif is not None and self._gif:
            self._add_gif_last()
            frames = _thin(self._gif, GIF_MAX_FRAMES)
            first, *rest = _as_changes([f for f, _, _ in frames])
            try:
                save(first, self.gif, format="GIF", save_all=True, append_images=rest, loop=0,
                     duration=[ms for _, ms, _ in frames], transparency=UNCHANGED, disposal=1, optimize=False)
                self.written.append(self.gif)
            except PictureError as err:
                self.problem = self.problem or str(err)
            self._gif = []
        return self.written

    # -- the pictures --------------------------------------------------------------------------------

    def _write_frame(self, session: Any, lines: list[str]) -> None:
        assert self.frames is not None
        img = draw(session.world, self._png_view, caption=lines, caption_lines=CAPTION_LINES)
        path = self.frames / f"step-{len(self.written):03d}.png"
        try:
            save(img, path, format="PNG", optimize=True)
        except PictureError as err:  # e.g. the disk is full: no more frames, and the replay goes on
            self.problem, self.frames = str(err), None
            return
        self.written.append(path)

    def _add_gif(self, session: Any, ms: int, keep: bool) -> None:
        lines = caption(self._said, self._replies, session)
        self.captions.append(lines)
        img = draw(session.world, self._gif_view, caption=lines, caption_lines=CAPTION_LINES)
        self._last_poses = session.world.body_positions()
        # one palette for all frames: colours hold still from frame to frame, and the GIF stays small
        self._gif.append((img.quantize(palette=_gif_palette(), dither=Image.Dither.NONE), ms, keep))
        self._last_session = session

    def _add_gif_last(self) -> None:
        if self._last_session is not None:  # the end, held so a viewer sees how it came out
            self._add_gif(self._last_session, GIF_HOLD_MS * 2, keep=True)


@lru_cache(maxsize=1)
def _gif_palette() -> Image.Image:
    return gif_palette()


def _as_changes(frames: list[Image.Image]) -> list[Image.Image]:
    """Every frame after the first keeps only the pixels that changed; the rest are transparent, so the
    frame before shows through (disposal 1). Mostly one colour, they compress to a third of the size."""
    out = frames[:1]
    palette = frames[0].getpalette() if frames else None
    for before, now in zip(frames, frames[1:]):
        a, b = np.asarray(before), np.array(now)
        b[a == b] = UNCHANGED
        img = Image.fromarray(b, "P")
        img.putpalette(palette or [])
        out.append(img)
    return out


def _moved(before: dict[str, tuple[float, float, float]], now: dict[str, tuple[float, float, float]]) -> bool:
    if before.keys() != now.keys():
        return True
    return any(abs(a[0] - b[0]) > MOVED or abs(a[1] - b[1]) > MOVED or abs(a[2] - b[2]) > MOVED * 100
               for a, b in ((before[k], now[k]) for k in now))


def _thin(frames: list[tuple[Image.Image, int, bool]], cap: int) -> list[tuple[Image.Image, int, bool]]:
    """At most `cap` frames: caption frames all stay, moving ones are kept every k-th; a dropped frame's
    time goes to the frame before it, so the run lasts as long as before."""
    moving = sum(1 for _, _, keep in frames if not keep)
    room = max(1, cap - (len(frames) - moving))
    if moving <= room:
        return frames
    every = -(-moving // room)  # ceiling division
    out: list[tuple[Image.Image, int, bool]] = []
    seen = 0
    for img, ms, keep in frames:
        if not keep:
            seen += 1
            if (seen - 1) % every and out:
                prev = out[-1]
                out[-1] = (prev[0], prev[1] + ms, prev[2])
                continue
        out.append((img, ms, keep))
    return out


def check_outputs(frames: str | None, gif: str | None, count: int) -> str | None:
    """Check `--frames DIR` and `--gif FILE` before a replay runs (making DIR): None, or one line saying
    what is wrong, so a long replay does not end in a file that cannot be written."""
    if gif is not None:
        if count != 1:
            return f"--gif draws one run: give one transcript, not {count}."
        g = Path(gif)
        if g.suffix.lower() != ".gif":
            return f"--gif writes a GIF: name it {g.with_suffix('.gif').name}, not {g.name}."
        parent = g.parent if str(g.parent) else Path(".")
        if _is_dir(g):
            return f"--gif needs a file name: {g} is a directory."
        if _exists(parent) and not _is_dir(parent):
            return f"Cannot write {g}: {parent} is a file, not a directory."
        if not _is_dir(parent):
            return f"Cannot write {g}: there is no directory {parent}."
        if not os.access(parent, os.W_OK):
            return f"Cannot write {g}: not allowed to write in {parent}."
    if frames is not None:
        d = Path(frames)
        if _exists(d) and not _is_dir(d):
            return f"Cannot write frames in {d}: it is a file, not a directory."
        try:
            d.mkdir(parents=True, exist_ok=True)
        except OSError as err:
            return f"Cannot write frames in {d}: {err.strerror or err}."
        if not os.access(d, os.W_OK):
            return f"Cannot write frames in {d}: not allowed to write there."
    return None


def recorder_for(path: str, frames: str | None, gif: str | None, count: int) -> Recorder | None:
    """The recorder of one transcript's replay: its PNGs in DIR, or in DIR/<name> when several are replayed."""
    if frames is None and gif is None:
        return None
    d = None if frames is None else Path(frames) if count == 1 else Path(frames) / Path(path).stem
    if d is not None:
        d.mkdir(parents=True, exist_ok=True)
    return Recorder(d, Path(gif) if gif else None)
