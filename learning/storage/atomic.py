"""Atomic file replacement: a file is either its old self or wholly the new one, never half.

The new content goes to a temporary file beside the target (same folder, so the rename cannot
cross file systems), is flushed and fsynced, takes the old file's permission bits (or the umask's
for a new file), and is renamed onto the target; the folder is fsynced so the rename itself
survives a power cut. A symbolic link is followed: its target is replaced, the link stays.

A process killed mid-write leaves its temporary file behind; the temporary's name carries the
writer's process id, so the next write to the same target removes the leftovers of writers that
are no longer alive. This module lives in ``learning`` because the task learner saves its tasks
without the rest of the project; ``leo``'s output writer uses it too.
"""

from __future__ import annotations

import contextlib
import os
import re
import secrets
import stat
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

NEW_FILE_MODE = 0o666
"""Permission bits asked for a new file; the process umask takes its share off them."""


def resolve(path: Path | str) -> Path:
    """The file a write to ``path`` lands in: absolute, every symbolic link followed."""
    return Path(os.path.realpath(path))


def write_bytes(path: Path | str, data: bytes) -> Path:
    """Replace the file at ``path`` (its link target, for a link) with ``data``; returns it."""
    with staged(path) as temporary:
        temporary.write_bytes(data)
    return resolve(path)


@contextmanager
def staged(path: Path | str) -> Iterator[Path]:
    """A temporary file beside ``path``'s target for a writer that wants a file name (a video
    encoder, an image library); renamed onto the target when the block ends without error,
    deleted when it raises. The temporary keeps the target's suffix, for writers that read the
    format off the name."""
    target = resolve(path)
    sweep(target)
    temporary = _create_temporary(target)
    try:
        yield temporary
        commit(temporary, target)
    except BaseException:
        temporary.unlink(missing_ok=True)
        raise


def commit(temporary: Path, target: Path) -> None:
    """fsync ``temporary``, give it the target's permission bits, rename it onto ``target``."""
    with open(temporary, "rb+") as handle:
        os.fsync(handle.fileno())
    with contextlib.suppress(FileNotFoundError):  # a new file keeps the umask's bits
        os.chmod(temporary, stat.S_IMODE(os.stat(target).st_mode))
    os.replace(temporary, target)
    _fsync_folder(target.parent)


def temporaries(target: Path) -> list[Path]:
    """The temporary files of writes to ``target`` present in its folder."""
    pattern = _temporary_pattern(target)
    try:
        names = os.listdir(target.parent)
    except OSError:
        return []
    return [target.parent / name for name in names if pattern.fullmatch(name)]


def sweep(target: Path) -> list[Path]:
    """Delete the temporaries of writers to ``target`` that are no longer alive; returns them."""
    removed = []
    pattern = _temporary_pattern(target)
    for temporary in temporaries(target):
        pid = int(pattern.fullmatch(temporary.name)["pid"])
        if pid != os.getpid() and not _alive(pid):
            temporary.unlink(missing_ok=True)
            removed.append(temporary)
    return removed


def _create_temporary(target: Path) -> Path:
    while True:
        name = f".{target.name}.{os.getpid()}-{secrets.token_hex(4)}.tmp{target.suffix}"
        temporary = target.parent / name
        try:
            descriptor = os.open(temporary, os.O_WRONLY | os.O_CREAT | os.O_EXCL, NEW_FILE_MODE)
        except FileExistsError:
            continue
        os.close(descriptor)
        return temporary


def _temporary_pattern(target: Path) -> re.Pattern[str]:
    return re.compile(
        rf"\.{re.escape(target.name)}\.(?P<pid>\d+)-[0-9a-f]{{8}}\.tmp{re.escape(target.suffix)}"
    )


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True  # another user's live process
    return True


def _fsync_folder(folder: Path) -> None:
    descriptor = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(descriptor)
    finally:
        os.close(descriptor)
