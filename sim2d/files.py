"""Reading a file a person named: bounded, never blocking, and refused with a word when it is no file.

Every path a person can give (--config, $DOINSTEAD_CONFIG, --world, a transcript's `# world:`, the store)
is read here. A named pipe opened plainly waits for a writer for ever, /dev/zero never ends and a device
or a directory is no file at all: each is refused before a byte is read, and a file larger than its limit
is refused by its size (or, if it grows while read, after one byte past the limit). TOML is loaded with its
nesting bounded first, since tomllib recurses once a level and a file 500 deep ends in RecursionError.
Imports nothing of the project and no pymunk, so every layer may read through it."""
from __future__ import annotations

import os
import re
import stat
import tomllib
from typing import Any

MAX_TOML_DEPTH = 64  # arrays and inline tables inside each other; a person's file needs a handful


class Refused(OSError):
    """A path that names no regular file, or one too big; str() is a phrase: 'is a named pipe, not a file'."""


class TooBig(Refused):
    """A regular file larger than the limit it is read with."""


def kind_of(mode: int) -> str:
    """What a non-regular file is, in words."""
    if stat.S_ISDIR(mode):
        return "a directory"
    if stat.S_ISFIFO(mode):
        return "a named pipe"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def read_bytes(path: str | os.PathLike[str], limit: int) -> bytes:
    """The file's bytes. Raises FileNotFoundError when there is none, Refused when it is no regular file or
    is larger than `limit` bytes, and OSError (its strerror says why) when it cannot be opened or read."""
    # O_NONBLOCK: a named pipe opens at once (and is refused below); it does not wait for a writer
    fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | os.O_CLOEXEC)
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise Refused(f"is {kind_of(st.st_mode)}, not a file")
        if st.st_size > limit:
            raise TooBig(f"is {_size(st.st_size)}; at most {_size(limit)} is read")
        chunks: list[bytes] = []
        size = 0
        while chunk := os.read(fd, min(1 << 20, limit + 1 - size)):
            chunks.append(chunk)
            size += len(chunk)
            if size > limit:  # it grew while it was read
                raise TooBig(f"is more than {_size(limit)}; at most {_size(limit)} is read")
        return b"".join(chunks)
    finally:
        os.close(fd)


def read_text(path: str | os.PathLike[str], limit: int) -> str:
    """read_bytes, decoded as UTF-8 (UnicodeDecodeError when it is not text)."""
    return read_bytes(path, limit).decode("utf-8")


def why_unread(path: str | os.PathLike[str], err: Exception) -> str:
    """A phrase for a file that could not be read: 'is a named pipe, not a file', 'cannot read: ...'."""
    if isinstance(err, Refused):
        return str(err)
    if isinstance(err, UnicodeDecodeError):
        return "cannot read: not text (UTF-8)"
    if isinstance(err, OSError) and err.strerror:
        return f"cannot read: {err.strerror}"
    return f"cannot read: {err}"


def shown(path: str | os.PathLike[str], most: int = 120) -> str:
    """A path as a message shows it: a name of 5,000 characters is cut in the middle."""
    text = os.fspath(path)
    return text if len(text) <= most else f"{text[: most // 2]}...{text[-most // 2:]}"


_TOKEN = re.compile(r'"""(?:[^\\]|\\.)*?"""|\'\'\'.*?\'\'\'|"(?:[^"\\\n]|\\.)*"|\'[^\'\n]*\'|#[^\n]*|[\[\]{}\n]', re.S)


def toml_depth(text: str, most: int = MAX_TOML_DEPTH) -> tuple[int, int] | None:
    """Where the TOML text nests arrays and inline tables deeper than `most` (line, column), or None. Strings
    and comments are skipped; table headers (`[a]`, `[[a]]`) count as the brackets they are, which is fine."""
    depth = 0
    line, line_start = 1, 0
    for m in _TOKEN.finditer(text):
        tok = m.group()
        if tok == "\n":
            line, line_start = line + 1, m.end()
        elif tok in "[{":
            depth += 1
            if depth > most:
                return line, m.start() - line_start + 1
        elif tok in "]}":
            depth = max(0, depth - 1)
        elif tok[0] in "\"'":
            line += tok.count("\n")  # a multi-line string
            if "\n" in tok:
                line_start = m.start() + tok.rindex("\n") + 1
    return None


def loads_toml(text: str, most: int = MAX_TOML_DEPTH) -> dict[str, Any]:
    """tomllib.loads with its nesting bounded: too deep is a TOMLDecodeError naming the line, as any
    other syntax error is."""
    deep = toml_depth(text, most)
    if deep is not None:
        raise tomllib.TOMLDecodeError(f"nested more than {most} deep (at line {deep[0]}, column {deep[1]})")
    try:
        return tomllib.loads(text)
    except tomllib.TOMLDecodeError:
        raise
    except ValueError as err:  # an integer of more than 4,300 digits: Python will not convert it
        raise tomllib.TOMLDecodeError(f"a number too long to read ({str(err).split(':')[0]})") from None


def _size(n: int) -> str:
    return f"{n / 2**20:.1f} MB" if n >= 2**20 else f"{n / 2**10:.0f} KB" if n >= 2**10 else f"{n} bytes"


__all__ = ["Refused", "read_bytes", "read_text", "loads_toml", "toml_depth", "why_unread", "shown", "kind_of", "TooBig"]
