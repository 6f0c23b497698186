"""Typed access to the TOML tables of a world file, with errors that name the file and line."""

from __future__ import annotations

import math
import re
from typing import Any, NoReturn

# Every number in a file is finite, and all but a heading lie within LIMIT of 0 (metres, for lengths).
LIMIT = 1e4
SMALLEST = 1e-3  # ... and none but 0 is nearer to it than this (a millimetre: a block 1e-300 across has no mass)
MOST = 2000  # places, objects, walls or meals in one world: a world of 10^6 objects is refused, not built for ever;
# a building of 1,000 places and 1,000 objects (the bench, issue 29) is within it


class WorldError(Exception):
    """A world file could not be loaded; str() is `FILE:LINE: message` when both are known."""

    def __init__(self, message: str, file: str | None = None, line: int | None = None) -> None:
        self.message = message
        self.file = file
        self.line = line
        super().__init__(str(self))

    def __str__(self) -> str:
        if self.file and self.line:
            return f"{self.file}:{self.line}: {self.message}"
        if self.file:
            return f"{self.file}: {self.message}"
        return self.message


class Lines:
    """Finds source lines for tables and keys, since tomllib gives no positions for valid TOML."""

    def __init__(self, text: str) -> None:
        self.lines = text.splitlines()
        # header lines by (table, array), found once: a world of 1,000 places asked for each one's header, and
        # a scan from the top for each made loading quadratic (23 s of 41)
        self._headers: dict[tuple[str, bool], list[int]] = {}

    def header(self, table: str, index: int = 0, array: bool = True) -> int | None:
        """1-based line of the index-th `[[table]]` (or `[table]`) header."""
        found = self._headers.get((table, array))
        if found is None:
            pat = re.compile(r"^\s*\[\[\s*%s\s*\]\]" % re.escape(table) if array else r"^\s*\[\s*%s\s*\]" % re.escape(table))
            found = self._headers[(table, array)] = [i + 1 for i, line in enumerate(self.lines) if pat.match(line)]
        return found[index] if 0 <= index < len(found) else None

    def key(self, key: str, start: int | None) -> int | None:
        """1-based line of `key =` inside the table starting at `start` (top level if None);
        the key may be quoted (`"peanut butter" =`)."""
        pat = re.compile(r"""^\s*(?:%s|"%s"|'%s')\s*=""" % ((re.escape(key),) * 3))
        if start is not None and 0 < start <= len(self.lines):
            # an inline table (`zone = { x = 1.0, ... }`) holds its keys on its own line
            inline = re.compile(r"""=\s*\{(?:.*,)?\s*(?:%s|"%s"|'%s')\s*=""" % ((re.escape(key),) * 3))
            if inline.search(self.lines[start - 1]):
                return start
        begin = start if start is not None else 0  # `start` is 1-based, so this skips the header
        for i in range(begin, len(self.lines)):
            line = self.lines[i]
            if line.lstrip().startswith("[") and i + 1 != start:
                break  # next table: the key is not in this one
            if pat.match(line):
                return i + 1
        return start

    def value(self, value: str, start: int | None, nth: int = 0) -> int | None:
        """1-based line of the nth quoted string `value` at or after line `start`, within its table
        (for one element of an array written over several lines); `start` if not found."""
        pat = re.compile(r"""(["'])%s\1""" % re.escape(value))
        begin = (start or 1) - 1
        seen = 0
        for i in range(begin, len(self.lines)):
            line = self.lines[i]
            if line.lstrip().startswith("[") and i != begin:
                break
            seen += len(pat.findall(line))
            if seen > nth:
                return i + 1
        return start


NUM = (int, float)


class Table:
    """Typed access to one TOML table, raising WorldError with the table's line."""

    def __init__(self, data: Any, what: str, file: str, lines: Lines, line: int | None) -> None:
        self.what, self.file, self.lines, self.line = what, file, lines, line
        if not isinstance(data, dict):
            self.fail(f"{what} must be a table")
        self.data: dict[str, Any] = data

    def fail(self, message: str, key: str | None = None) -> NoReturn:
        raise WorldError(message, file=self.file, line=self.line_of(key))

    def line_of(self, key: str | None) -> int | None:
        """The line of `key =` in this table; its header line when the key is not written."""
        return self.lines.key(key, self.line) if key else self.line

    def get(
        self, key: str, kind: type | tuple[type, ...], default: Any = ..., desc: str = "", bounded: bool = True,
    ) -> Any:
        """The value of `key`, of type `kind`; a number (kind NUM) must be finite and, when `bounded`,
        within LIMIT of 0."""
        if key not in self.data:
            if default is not ...:
                return default
            self.fail(f"{self.what}: missing key {key!r}")
        value = self.data[key]
        # bool is an int subclass in Python; a true/false where a number belongs is a mistake
        if isinstance(value, bool) and kind in (NUM, int) or not isinstance(value, kind):
            self.fail(f"{self.what}: {key!r} must be {desc or _kind_name(kind)}, not {as_written(value)}", key)
        if kind is NUM:
            number: float | int = self.data[key]
            # TOML allows inf and nan, and integers too large for a float; none describes a place
            if isinstance(number, float) and not math.isfinite(number):
                self.fail(f"{self.what}: {key!r} must be a finite number, not {as_written(number)}", key)
            if bounded and abs(number) > LIMIT or abs(number) > 1e300:  # 1e300: beyond a float, or any length
                self.fail(f"{self.what}: {key!r} must be between {-LIMIT:g} and {LIMIT:g}, not {as_written(number)}", key)
            if number != 0 and abs(number) < SMALLEST:  # 1e-320: a length no body can have, and 1/x overflows
                self.fail(f"{self.what}: {key!r} must be 0 or at least {SMALLEST:g} away from 0, not {as_written(number)}", key)
            return float(number)
        return value

    def positive(self, key: str, default: Any = ...) -> float:
        value = self.get(key, NUM, default=default, bounded=False)
        if value is not None and value <= 0:
            self.fail(f"{self.what}: {key!r} must be positive, not {value!r}", key)
        return self._at_most_limit(key, value)

    def non_negative(self, key: str, default: float) -> float:
        value = self.get(key, NUM, default=default, bounded=False)
        if value < 0:
            self.fail(f"{self.what}: {key!r} must not be negative, not {value!r}", key)
        return self._at_most_limit(key, value)

    def _at_most_limit(self, key: str, value: Any) -> Any:
        if value is not None and value > LIMIT:
            self.fail(f"{self.what}: {key!r} must be at most {LIMIT:g}, not {value!r}", key)
        return value

    def choice(self, key: str, options: tuple[str, ...], default: Any) -> Any:
        value = self.get(key, str, default=default)
        if value is not None and value not in options:
            self.fail(f"{self.what}: {key!r} must be one of {', '.join(options)}, not {value!r}", key)
        return value

    def named(self, table: str, seen: dict[str, str]) -> str:
        """The table's name, unique among places, objects and meals (one namespace); `seen` records it."""
        name = self.get("name", str)
        self.what = f"{table} {name!r}"  # name it in later messages; it is easier to find than #N
        if name in seen:
            self.fail(f"duplicate name {name!r} (already used by {seen[name]})", "name")
        seen[name] = ("an " if table[0] in "aeiou" else "a ") + table
        return name

    def only(self, allowed: set[str]) -> None:
        """Reject unknown keys, which are usually typos (`color` for `colour`)."""
        for key in self.data:
            if key in allowed:
                continue
            expected = ", ".join(sorted(allowed))
            # an unknown table ([[meal]]) has no `key =` line, so point at its header instead
            header = self.lines.header(key) or self.lines.header(key, array=False)
            if isinstance(self.data[key], (dict, list)) and header is not None:
                raise WorldError(f"{self.what}: unknown table {key!r} (expected one of: {expected})", self.file, header)
            self.fail(f"{self.what}: unknown key {key!r} (expected one of: {expected})", key)


def as_written(value: Any) -> str:
    """A value as it was written in TOML, for messages (a number of 400 digits cut short)."""
    text = str(value).lower() if isinstance(value, bool) else repr(value)
    return text if len(text) <= 40 else f"{text[:20]}...({len(text)} characters)"


def at_most(table: Table, key: str, items: list[Any], most: int = MOST) -> list[Any]:
    """An array of tables ([[object]] ...) of at most `most`; more fails at the first one too many."""
    if len(items) > most:
        raise WorldError(f"more than {most} [[{key}]] tables; a world has at most {most}", file=table.file,
                         line=table.lines.header(key, most))
    return items


def _kind_name(kind: type | tuple[type, ...]) -> str:
    if kind is NUM:
        return "a number"
    return {str: "a string", dict: "a table", list: "an array", bool: "true or false"}.get(kind, str(kind))  # type: ignore[arg-type]
