"""Bounds on documents read from files that anyone may have written: their size and nesting.

Python's JSON and TOML parsers recurse once per level of nesting, and so do the checks that come
after them: a file nested thousands deep ends in a ``RecursionError``, one of gigabytes fills the
memory. The readers of task files, lessons, studies and reports read through these first; a
:class:`~learning.errors.BoundsError` says which bound the file passed, and each reader adds the
file's name in its own error.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import Any

from learning.errors import BoundsError

MAX_BYTES = 64 * 2**20
"""The largest task file or report read (64 MiB: millions of examples)."""
MAX_DEPTH = 64
"""The deepest nesting of lists and tables a task file or lesson may have (they need under 10)."""


def read_bounded(path: Path | str, max_bytes: int = MAX_BYTES) -> bytes:
    """The bytes of a file of at most ``max_bytes`` (a device or a pipe included: only that
    much is read)."""
    with open(path, "rb") as file:
        data = file.read(max_bytes + 1)
    if len(data) > max_bytes:
        raise BoundsError(f"larger than {_size(max_bytes)}; is it the right file?")
    return data


def parse_bounded(parse: Callable[[str], Any], text: str, max_depth: int = MAX_DEPTH) -> Any:
    """``parse(text)``, refused if its lists and tables nest more than ``max_depth`` deep."""
    try:
        document = parse(text)
    except RecursionError:
        raise BoundsError(f"nested more than {max_depth} deep") from None
    if depth(document) > max_depth:
        raise BoundsError(f"nested more than {max_depth} deep")
    return document


def depth(document: Any) -> int:
    """How deep lists and dicts nest in a decoded document (a scalar: 0), found with a stack
    (no recursion, whatever the depth)."""
    deepest, stack = 0, [(document, 1)]
    while stack:
        item, level = stack.pop()
        if isinstance(item, dict):
            item = item.values()
        elif not isinstance(item, list):
            continue
        deepest = max(deepest, level)
        stack.extend((child, level + 1) for child in item if isinstance(child, (dict, list)))
    return deepest


def _size(count: int) -> str:
    return f"{count // 2**20} MiB" if count >= 2**20 else f"{count} bytes"
