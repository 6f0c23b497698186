"""The .transcript file format: parse a file into lines and steps, and render lines back to text."""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable

from repl.waiting import ACTION as _ACTION
from repl.waiting import DEFAULT_LIMIT, MAX_WAIT, WaitError, WaitTooLong, norm_action, parse_wait
from sim2d.faults import FaultError, parse_fault

__all__ = ["DEFAULT_LIMIT", "MAX_WAIT", "norm_action"]  # kept here too: the format's names

_HEADER = re.compile(r"#\s*(world|seed|limit|store)\s*:\s*(.*?)\s*$")
_IDENT = r"(?:[a-z_][a-z0-9_\-]*|-?\d+)"  # names, or the integers of a grid cell: (cell robot 0 -1)
_FACT = re.compile(rf"(not\s+)?\(\s*({_IDENT}(?:\s+{_IDENT})*)\s*\)")
_SEED = re.compile(r"\d{1,18}")  # fits a 64-bit integer
_LIMIT = re.compile(r"(\d+(?:\.\d+)?)s")
_WORLD = re.compile(r"[A-Za-z0-9_\-]+")  # a shipped world's name
_WORLD_FILE = re.compile(r"[^\x00-\x1f#]*[^\x00-\x1f#/\\]\.toml")  # or a world file: "shop.toml", "../worlds/shop.toml"
_STORE = re.compile(r"[^\x00-\x1f#]*[^\x00-\x1f#/\\]\.json")  # a store file beside the transcript: "old.json"
_HEARD_LIKE = re.compile(r"\(\s*heard\b", re.I)  # what starts like a heard-line
_HEARD = re.compile(r"\(heard\s+(0(?:\.\d+)?|1(?:\.0+)?|\.\d+)\)\s*(.*)")

STEP_KINDS = ("say", "wait", "until", "fault")


class TranscriptError(Exception):
    """A transcript that cannot be run; str() is `FILE:LINE: message` (or `FILE: message`)."""

    def __init__(self, path: str, line: int | None, message: str) -> None:
        self.path, self.line, self.message = path, line, message
        where = f"{path}:{line}" if line is not None else path
        super().__init__(f"{where}: {message}")


@dataclass(frozen=True)
class Line:
    """One physical line; `raw` and `eol` together reproduce it byte for byte."""

    number: int
    kind: str  # blank comment header say wait until fault reply action check
    raw: str
    eol: str
    text: str = ""  # say/reply/action text, header value, or the action of `until doing/done`
    seconds: float = 0.0  # wait
    until: str = ""  # idle | doing | done
    fact: tuple[str, ...] = ()
    negated: bool = False
    confidence: float | None = None  # say: heard by speech with this confidence, `> (heard 0.42) text`


@dataclass
class Step:
    """A `>` or `~` line and the lines under it up to the next step."""

    line: Line
    body: list[Line] = field(default_factory=list)

    def of_kind(self, kind: str) -> list[Line]:
        return [ln for ln in self.body if ln.kind == kind]


@dataclass
class Transcript:
    path: str
    lines: list[Line]
    prelude: list[Line]
    steps: list[Step]
    world: str
    world_line: int
    seed: int = 0
    limit: float = DEFAULT_LIMIT
    store: str | None = None  # `# store: FILE.json`: a copy of it is the robot's store
    store_line: int = 0
    startup: list[Line] = field(default_factory=list)  # `<` lines before the first step: said at start-up

    def render(self) -> str:
        return render((ln.raw, ln.eol) for ln in self.lines)

    def world_source(self) -> str:
        """What to load: a shipped world's name as written, or a world file's path; a relative path is read
        from the transcript's own directory, so a transcript and its world file travel together."""
        if not _WORLD_FILE.fullmatch(self.world):
            return self.world
        return str(Path(self.path).parent / self.world)  # an absolute path stays as it is

    def store_source(self) -> str | None:
        """The store file to start from (read from the transcript's own directory when relative), or None."""
        return None if self.store is None else str(Path(self.path).parent / self.store)


def norm_reply(text: str) -> str:
    """Replies compare ignoring case, spacing and final punctuation."""
    # Collapsing inner whitespace too lets a multi-line reply match its one-line rendering.
    return " ".join(text.split()).rstrip(".!? ").lower()


def split_lines(text: str) -> list[tuple[str, str]]:
    """Split into (content, line ending); str.splitlines would also split on \\f, \\u2028 etc."""
    parts = text.split("\n")
    out: list[tuple[str, str]] = []
    for i, part in enumerate(parts):
        if i == len(parts) - 1:
            if part:
                out.append((part, ""))
        elif part.endswith("\r"):
            out.append((part[:-1], "\r\n"))
        else:
            out.append((part, "\n"))
    return out


def render(lines: Iterable[tuple[str, str]]) -> str:
    """Join (content, eol) pairs; a line that had no ending (old last line) gets one if more follow."""
    pairs = list(lines)
    return "".join(
        raw + (eol or ("\n" if i < len(pairs) - 1 else "")) for i, (raw, eol) in enumerate(pairs)
    )


def reply_line(text: str) -> str:
    # A reply must stay on one line to remain a `<` line.
    return f"< {' '.join(text.split())}"


def action_line(text: str) -> str:
    return f"+ {text.strip()}"


def annotate(raw: str, message: str) -> str:
    """Append `  # FAILED: message`, replacing an earlier FAILED note so they don't pile up."""
    head = raw.split("  # FAILED:", 1)[0].rstrip()
    return f"{head}  # FAILED: {message}"


def _strip_note(body: str) -> str:
    # `?` and `~` lines may carry a trailing `# ...` note (replay adds `# FAILED: ...`).
    return body.split("#", 1)[0].strip()


def _parse_line(path: str, number: int, raw: str, eol: str) -> Line:
    s = raw.strip()
    mk = lambda kind, **kw: Line(number, kind, raw, eol, **kw)  # noqa: E731
    if not s:
        return mk("blank")
    prefix, rest = s[0], s[1:].strip()
    if prefix == "#":
        m = _HEADER.fullmatch(s)
        return mk("header", text=m.group(1) + ":" + m.group(2)) if m else mk("comment")
    if prefix == ">":
        if m := _HEARD.match(rest):  # heard, not typed: what was heard passes the confirmation first
            if not m.group(2).strip():
                raise TranscriptError(path, number, "a `(heard N)` line needs the words heard after it")
            return mk("say", text=m.group(2).strip(), confidence=float(m.group(1)))
        if _HEARD_LIKE.match(rest):  # "(heard 1.5)", "(heard)": meant as heard, but no confidence from 0 to 1
            raise TranscriptError(path, number, "bad `(heard N)`: N is the confidence, a number from 0 to 1, "
                                                "as in `> (heard 0.42) go to the Beta desk`")
        return mk("say", text=rest)
    if prefix == "<":
        return mk("reply", text=rest)
    if prefix == "!":
        body = _strip_note(rest)
        try:
            parse_fault(body)
        except FaultError as err:
            raise TranscriptError(path, number, f"bad ! line: {err}") from None
        return mk("fault", text=body)
    if prefix == "+":
        if rest and not _ACTION.fullmatch(rest):
            raise TranscriptError(path, number, f"bad action {rest!r}; expected like goTo(beta_desk)")
        return mk("action", text=rest)
    if prefix == "~":
        body = _strip_note(rest)
        try:
            wait = parse_wait(body)
        except WaitTooLong as err:
            raise TranscriptError(path, number, str(err)) from None
        except WaitError:
            raise TranscriptError(
                path, number,
                f"bad ~ line {body!r}; expected `~ 2s`, `~ until idle`, "
                "`~ until doing ACTION(ARGS)` or `~ until done ACTION(ARGS)`",
            ) from None
        if not wait.until:
            return mk("wait", seconds=wait.seconds)
        return mk("until", until=wait.until, text=wait.action)
    if prefix == "?":
        body = _strip_note(rest)
        m = _FACT.fullmatch(body)
        if not m:
            raise TranscriptError(
                path, number,
                f"bad fact {body!r}; expected `(pred arg ...)` of lowercase names or integers, optionally after `not`",
            )
        return mk("check", fact=tuple(m.group(2).split()), negated=bool(m.group(1)))
    raise TranscriptError(path, number, f"unknown line prefix {prefix!r}; lines start with > < ~ ! + ? or #")


def parse(text: str, path: str = "<transcript>") -> Transcript:
    """Parse transcript text; raises TranscriptError (`FILE:LINE: message`) if malformed."""
    lines = [_parse_line(path, i, raw, eol) for i, (raw, eol) in enumerate(split_lines(text), 1)]
    prelude: list[Line] = []
    steps: list[Step] = []
    headers: dict[str, Line] = {}
    startup: list[Line] = []
    for ln in lines:
        if ln.kind == "header":
            key, value = ln.text.split(":", 1)
            if steps:
                raise TranscriptError(path, ln.number, f"`# {key}:` must come before the first step")
            if key in headers:
                raise TranscriptError(
                    path, ln.number, f"repeated `# {key}:` header (first on line {headers[key].number})"
                )
            _check_header(path, ln.number, key, value)
            headers[key] = ln
        if ln.kind in STEP_KINDS:
            steps.append(Step(ln))
        elif steps:
            steps[-1].body.append(ln)
        elif ln.kind == "reply" and "store" in headers:  # what the robot says at start-up of the store given
            prelude.append(ln)
            startup.append(ln)
        elif ln.kind in ("reply", "action"):
            raise TranscriptError(
                path, ln.number, f"a `{ln.raw.strip()[0]}` line must follow a `>` or `~` step"
            )
        else:
            prelude.append(ln)
    if "world" not in headers:
        raise TranscriptError(path, 1, "missing `# world: NAME` (or `# world: FILE.toml`) header")

    def header(key: str) -> str:
        return headers[key].text.split(":", 1)[1]

    return Transcript(
        path=path,
        lines=lines,
        prelude=prelude,
        steps=steps,
        world=header("world"),
        world_line=headers["world"].number,
        seed=int(header("seed")) if "seed" in headers else 0,
        limit=float(header("limit")[:-1]) if "limit" in headers else DEFAULT_LIMIT,
        store=header("store") if "store" in headers else None,
        store_line=headers["store"].number if "store" in headers else 0,
        startup=startup,
    )


def _check_header(path: str, number: int, key: str, value: str) -> None:
    pattern, example = {"world": (_WORLD, "office"), "seed": (_SEED, "0"), "limit": (_LIMIT, "300s"),
                        "store": (_STORE, "old_store.json")}[key]
    if not pattern.fullmatch(value) and not (key == "world" and _WORLD_FILE.fullmatch(value)):
        shown = value if len(value) <= 40 else value[:40] + "..."
        also = " or `# world: my_world.toml`" if key == "world" else ""
        raise TranscriptError(
            path, number, f"bad `# {key}:` value {shown!r}; expected like `# {key}: {example}`{also}"
        )
    if key == "limit" and float(value[:-1]) > MAX_WAIT:
        raise TranscriptError(path, number, f"a limit of {value} is longer than {MAX_WAIT:g}s")
