"""Reading the project's TOML files: syntax errors with their place, and field checks.

:func:`read_toml` decodes a document or raises the caller's :class:`ScenarioError` subclass with
the file, line and column; :class:`TomlChecker` holds the field checks (``keys``, ``string``,
``whole``, ``rate``, ...) that the scenario checker and the study checker build on, each failure
naming the line its field is written on.
"""

from __future__ import annotations

import difflib
import re
import tomllib
from collections.abc import Iterable
from typing import Any, NoReturn

from learning.errors import BoundsError
from learning.storage.bounds import MAX_DEPTH, parse_bounded
from leo.scenarios.errors import ScenarioError
from leo.scenarios.locator import FieldPath, TomlLocator
from leo.vocabulary.buttons import STATES

MAX_BYTES = 2**20
"""The largest TOML file read (1 MiB: thousands of trials, hours of sim time)."""


def read_toml(text: str, file: str, error: type[ScenarioError] = ScenarioError) -> dict[str, Any]:
    """A TOML document, or ``error`` with the file, line and column of the syntax error, or
    with the bound it passed (more than 1 MiB, or nested more than 64 deep)."""
    if len(text) > MAX_BYTES:
        raise error(file, f"larger than {MAX_BYTES // 2**20} MiB; is it the right file?")
    try:
        return parse_bounded(tomllib.loads, text, MAX_DEPTH)
    except tomllib.TOMLDecodeError as decode_error:
        raise _syntax_error(file, decode_error, error) from None
    except BoundsError as bounds:
        raise error(file, str(bounds)) from None


def _syntax_error(
    file: str, decode_error: tomllib.TOMLDecodeError, error: type[ScenarioError]
) -> ScenarioError:
    """TOML's own error, its "(at line L, column C)" moved into the file:line:column prefix."""
    message = str(decode_error)
    found = re.search(r"\s*\(at line (\d+), column (\d+)\)", message)
    if found is None:
        return error(file, f"TOML syntax error: {message}")
    reason = f"TOML syntax error: {message[: found.start()]}{message[found.end() :]}"
    return error(file, reason, line=int(found[1]), column=int(found[2]))


class TomlChecker:
    """Turns a decoded TOML document into a :class:`Scenario`, or fails at the first bad field.

    Its field checks (``keys``, ``string``, ``whole``, ``rate``, ...) serve the project's other
    TOML files too: a subclass sets ``error`` to its own :class:`ScenarioError` subclass.
    """

    error: type[ScenarioError] = ScenarioError

    def __init__(self, text: str, file: str) -> None:
        self._text = text
        self._file = file

    def fail(self, path: FieldPath, reason: str) -> NoReturn:
        """Raise the :attr:`error` of ``path``, with the line it is written on."""
        line = TomlLocator(self._text).line_of(path)
        raise self.error(self._file, reason, line=line, field=field_name(path) or None)

    def keys(
        self,
        table: Any,
        path: FieldPath,
        allowed: Iterable[str],
        required: Iterable[str] = (),
    ) -> None:
        """``table`` is a table with only ``allowed`` keys and every ``required`` one."""
        if not isinstance(table, dict):
            self.fail(path, f"expected a table, got {shown(table)}")
        allowed = tuple(allowed)
        for key in table:
            if key not in allowed:
                close = difflib.get_close_matches(key, allowed, n=1)
                hint = f"did you mean {close[0]!r}? " if close else ""
                self.fail((*path, key), f"unknown key {key!r} ({hint}known: {', '.join(allowed)})")
        for key in required:
            if key not in table:
                self.fail(path, f"missing key {key!r}")

    def string(self, table: dict[str, Any], path: FieldPath, key: str, default: str) -> str:
        """A string-valued key of ``table``, or ``default`` when absent."""
        value = table.get(key, default)
        if not isinstance(value, str):
            self.fail((*path, key), f"expected a string, got {shown(value)}")
        return value

    def state(self, value: Any, path: FieldPath) -> str:
        """A button state, "ON" or "OFF" (any case), upper-cased."""
        if not isinstance(value, str) or value.upper() not in STATES:
            self.fail(path, f"unknown state {shown(value)} (known: {', '.join(STATES)})")
        return value.upper()

    def whole(self, value: Any, path: FieldPath, minimum: int) -> int:
        """A whole number (not a bool, float or string) of at least ``minimum``."""
        if isinstance(value, bool) or not isinstance(value, int):
            self.fail(path, f"expected a whole number, got {shown(value)}")
        if value < minimum:
            self.fail(path, f"expected a whole number of at least {minimum}, got {value}")
        return value

    def rate(self, table: dict[str, Any], path: FieldPath, key: str, default: float) -> float:
        """A probability in [0, 1] under ``key``, or ``default`` when absent."""
        value = table.get(key, default)
        if isinstance(value, bool) or not isinstance(value, int | float) or not 0 <= value <= 1:
            self.fail((*path, key), f"expected a probability from 0 to 1, got {shown(value)}")
        return float(value)


def shown(value: Any) -> str:
    """A value as the error message shows it, with its TOML kind."""
    kinds = {bool: "a boolean", str: "a string", float: "a float", int: "an integer"}
    kinds |= {list: "a list", dict: "a table"}
    kind = kinds.get(type(value), type(value).__name__)
    if isinstance(value, bool):
        return f"{str(value).lower()} ({kind})"
    return f"{value!r} ({kind})" if isinstance(value, str | float | int) else kind


def field_name(path: FieldPath) -> str:
    """``("trials", 2, "faults", "fail_presses", 0)`` -> ``trials[2].faults.fail_presses[0]``."""
    name = ""
    for part in path:
        name += f"[{part}]" if isinstance(part, int) else f".{part}" if name else part
    return name
