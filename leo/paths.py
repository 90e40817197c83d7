"""The files a command reads and writes, checked together before anything runs.

:func:`plan_outputs` takes a command's outputs (option -> path) and inputs and refuses, with a
:class:`PathError` naming the option, an output that is one of the inputs, a folder, a device or
anything else not a regular file, the same file as another output, a read-only file, or a path
whose folder cannot be written. Nothing is created or changed by the check (a probe file is made
and removed in the folder). Each accepted output is an :class:`Output`, whose writes go through
:mod:`learning.storage.atomic`: a temporary file beside the target, fsync, rename onto the
target with symbolic links followed, the old file's mode kept (the umask's for a new one).
Missing folders are created only when the output is written, so a refused or crashed run leaves
no trace.
"""

from __future__ import annotations

import json
import os
import stat
import tempfile
from collections.abc import Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path

from learning.storage import atomic
from leo.errors import UsageError

_SPECIAL = ("/dev/", "/proc/")
"""Folders of devices and process streams (``/dev/stdout`` may resolve to a regular file that a
shell redirect opened; replacing it would lose what the process writes there)."""


class PathError(UsageError):
    """An input or output path that cannot be used as asked."""


@dataclass(frozen=True)
class Output:
    """One checked output file: the option that named it, the path as given, and the target
    that writes land in (symbolic links followed)."""

    option: str
    path: Path
    target: Path

    def write_bytes(self, data: bytes) -> None:
        """Replace the target with ``data``, atomically."""
        self._folder()
        atomic.write_bytes(self.target, data)

    def write_text(self, text: str) -> None:
        """Replace the target with ``text`` (UTF-8), atomically."""
        self.write_bytes(text.encode("utf-8"))

    def write_json(self, document: object) -> None:
        """Replace the target with ``document`` as indented JSON, atomically."""
        self.write_text(json.dumps(document, indent=1) + "\n")

    @contextmanager
    def staged(self) -> Iterator[Path]:
        """A temporary file for a writer that needs a file name (video encoder, image library);
        it replaces the target when the block ends without an error, and is removed if not."""
        self._folder()
        with atomic.staged(self.target) as temporary:
            yield temporary

    def _folder(self) -> None:
        try:
            self.target.parent.mkdir(parents=True, exist_ok=True)
        except OSError as error:
            raise PathError(f"{self.option} {self.path}: cannot create its folder "
                            f"({error.strerror})") from None

    def __str__(self) -> str:
        return str(self.path)


def plan_outputs(
    outputs: Mapping[str, Path | str | None],
    inputs: Mapping[str, Path | str | None] | None = None,
    suffixes: Mapping[str, str] | None = None,
) -> dict[str, Output]:
    """Check every output against the file system, the inputs and each other.

    Args:
        outputs: Option name (e.g. ``"--report"``) -> path; None for an option not given.
        inputs: Option name -> path of the files the command reads; an output may not be one.
            An option in both (``--tasks``: read, then saved back) is allowed to be itself.
        suffixes: Option name -> the suffix its file must end in (e.g. ``".mp4"``).

    Returns:
        Option name -> :class:`Output`, for the options given.

    Raises:
        PathError: naming the option, the path and the reason.
    """
    inputs = {option: path for option, path in (inputs or {}).items() if path is not None}
    planned: dict[str, Output] = {}
    for option, path in outputs.items():
        if path is None:
            continue
        output = check_output(option, path, (suffixes or {}).get(option))
        for other in planned.values():
            if same_file(output.target, other.target):
                raise PathError(f"{option} {path}: the same file as {other.option} {other.path}")
        planned[option] = output
    for output in planned.values():
        for reader, source in inputs.items():
            if reader != output.option and same_file(output.target, atomic.resolve(source)):
                raise PathError(f"{output.option} {output.path}: is the input {reader} "
                                f"{source}; writing it would destroy it")
    return planned


def check_output(option: str, path: Path | str, suffix: str | None = None) -> Output:
    """One output path: a regular writable file or a new file in a writable folder."""
    given = Path(path)
    if not str(path):
        raise PathError(f"{option}: the path is empty")
    if suffix is not None and given.suffix.lower() != suffix:
        raise PathError(f"{option} {given}: the file must end in {suffix}")
    target = atomic.resolve(given)
    if any(str(p).startswith(_SPECIAL) for p in (given.absolute(), target)):
        raise PathError(f"{option} {given}: is not a regular file (a device or a process's "
                        "stream); refusing to replace it")
    try:
        mode = os.stat(target).st_mode
    except FileNotFoundError:
        mode = None
    except OSError as error:
        raise PathError(f"{option} {given}: cannot write there ({error.strerror})") from None
    if mode is not None:
        if stat.S_ISDIR(mode):
            raise PathError(f"{option} {given}: is a folder, not a file")
        if not stat.S_ISREG(mode):
            raise PathError(f"{option} {given}: is not a regular file (a device, pipe or "
                            "socket); refusing to replace it")
        if not os.access(target, os.W_OK):
            raise PathError(f"{option} {given}: the file is read-only")
    _probe(option, given, target.parent)
    return Output(option, given, target)


def check_input(option: str, path: Path | str) -> Path:
    """An input path that can be read (a regular file, a pipe such as ``<(cat f)``, ...)."""
    given = Path(path)
    if given.is_dir():
        raise PathError(f"{option} {given}: is a folder, not a file")
    if not os.access(given, os.R_OK):
        reason = "no such file" if not given.exists() else "cannot read it"
        raise PathError(f"{option} {given}: {reason}")
    return given


def same_file(a: Path, b: Path) -> bool:
    """Whether two resolved paths name one file (a hard link included)."""
    if a == b:
        return True
    try:
        return os.path.samefile(a, b)
    except OSError:
        return False


def _probe(option: str, given: Path, folder: Path) -> None:
    """Fail now if no file can be made in ``folder`` (or, if it is still missing, in the
    nearest folder above it that exists)."""
    existing = folder
    while not existing.exists():
        existing = existing.parent
    if not existing.is_dir():
        raise PathError(f"{option} {given}: {existing} is a file, not a folder")
    try:
        with tempfile.NamedTemporaryFile(dir=existing, prefix=".leo-probe-"):
            pass
    except OSError as error:
        raise PathError(f"{option} {given}: cannot write there, in {existing} "
                        f"({error.strerror})") from None
