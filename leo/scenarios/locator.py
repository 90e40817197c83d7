"""Where a field of a TOML text is written: the line of every key, header and array item.

``tomllib`` gives values without positions, and a checker that refuses a field must name the line
it is written on: a small scanner of TOML's structure (strings, comments, arrays, inline tables,
headers) run over a text that ``tomllib`` accepted.
"""

from __future__ import annotations

import bisect
import contextlib
import re

from leo.errors import LeoError

FieldPath = tuple[str | int, ...]
"""A field of a TOML document: its keys and array indices from the top, e.g.
``("trials", 2, "say", 0)``."""


class _StopError(LeoError):
    """Internal: the locator met text it does not follow; it keeps what it found so far."""


class TomlLocator:
    """The line of every key, table header and array item of a TOML text that tomllib accepted.

    A small scanner of TOML's structure (strings, comments, arrays, inline tables, headers), so a
    semantic error can name the line its field is written on.
    """

    _BARE_KEY = re.compile(r"[A-Za-z0-9_-]+")
    _SCALAR = re.compile(r"[^,\]}\n#]*")

    def __init__(self, text: str) -> None:
        self._text = text
        self._at = 0
        self._newlines = [match.start() for match in re.finditer("\n", text)]
        self._arrays_of_tables: dict[FieldPath, int] = {}
        self.lines: dict[FieldPath, int] = {}
        with contextlib.suppress(_StopError):
            self._document()

    def line_of(self, path: FieldPath) -> int | None:
        """The line of ``path``, or of its nearest enclosing field that has one."""
        for length in range(len(path), 0, -1):
            if path[:length] in self.lines:
                return self.lines[path[:length]]
        return None

    def _document(self) -> None:
        table: FieldPath = ()
        while self._skip(newlines=True) < len(self._text):
            start = self._at
            if self._text.startswith("[[", start):
                self._at += 2
                key = self._key()
                array = (*self._resolve(key[:-1]), key[-1])
                count = self._arrays_of_tables.get(array, 0)
                self._arrays_of_tables[array] = count + 1
                table = (*array, count)
                self._expect("]]")
            elif self._text[start] == "[":
                self._at += 1
                table = self._resolve(self._key())
                self._expect("]")
            else:
                self._pair(table)
                continue
            self._record(table, start)

    def _pair(self, table: FieldPath) -> None:
        """``key = value`` in ``table``."""
        start = self._at
        path = (*table, *self._key())
        self._record(path, start)
        self._skip(newlines=False)
        self._expect("=")
        self._value(path)

    def _value(self, path: FieldPath) -> None:
        self._skip(newlines=False)
        char = self._text[self._at : self._at + 1]
        if char == "[":
            self._items(path, close="]")
        elif char == "{":
            self._items(path, close="}")
        elif char in ('"', "'"):
            self._string()
        else:
            match = self._SCALAR.match(self._text, self._at)
            if match is None or not match.group().strip():
                raise _StopError
            self._at = match.end()

    def _items(self, path: FieldPath, close: str) -> None:
        """The items of an array (``close`` = "]") or the pairs of an inline table ("}")."""
        self._at += 1
        number = 0
        while self._skip(newlines=True) < len(self._text):
            if self._text[self._at] == close:
                self._at += 1
                return
            if close == "]":
                self._record((*path, number), self._at)
                self._value((*path, number))
            else:
                self._pair(path)
            self._skip(newlines=True)
            if self._text.startswith(",", self._at):
                self._at += 1
                number += 1
        raise _StopError

    def _key(self) -> tuple[str, ...]:
        """A dotted key, bare or quoted parts."""
        parts: list[str] = []
        while True:
            self._skip(newlines=False)
            if self._text[self._at : self._at + 1] in ('"', "'"):
                parts.append(self._string())
            else:
                match = self._BARE_KEY.match(self._text, self._at)
                if match is None:
                    raise _StopError
                parts.append(match.group())
                self._at = match.end()
            self._skip(newlines=False)
            if not self._text.startswith(".", self._at):
                return tuple(parts)
            self._at += 1

    def _string(self) -> str:
        """A basic, literal or multi-line string; returns its raw contents."""
        for quote in ('"""', "'''", '"', "'"):
            if self._text.startswith(quote, self._at):
                break
        start = self._at + len(quote)
        index = start
        while True:
            if quote[0] == '"' and self._text.startswith("\\", index):
                index += 2
            elif self._text.startswith(quote, index):
                self._at = index + len(quote)
                return self._text[start:index]
            elif index >= len(self._text):
                raise _StopError
            else:
                index += 1

    def _skip(self, newlines: bool) -> int:
        """Skip blanks and comments (and line breaks if ``newlines``); the new position."""
        blanks = " \t\r\n" if newlines else " \t"
        while self._at < len(self._text):
            char = self._text[self._at]
            if char in blanks:
                self._at += 1
            elif char == "#":
                end = self._text.find("\n", self._at)
                self._at = len(self._text) if end < 0 else end
            else:
                break
        return self._at

    def _expect(self, token: str) -> None:
        self._skip(newlines=False)
        if not self._text.startswith(token, self._at):
            raise _StopError
        self._at += len(token)

    def _resolve(self, key: tuple[str, ...]) -> FieldPath:
        """A header's key as a field path: an array of tables stands for its latest table."""
        path: FieldPath = ()
        for part in key:
            path = (*path, part)
            if path in self._arrays_of_tables:
                path = (*path, self._arrays_of_tables[path] - 1)
        return path

    def _record(self, path: FieldPath, position: int) -> None:
        self.lines.setdefault(path, bisect.bisect_left(self._newlines, position) + 1)
