"""Saving learned tasks to JSON and loading them back, safely when several writers share a file.

The file holds a format name and version, the name of the learner that last wrote it
(``"learner": "default"`` or ``"paper"``; files written before the learners became two classes
have none), then every task (:mod:`learning.storage.codec`). Loading checks the whole file
(:mod:`learning.storage.schema`) before anything is built from it: JSON (no NaN or infinity),
the format and version, the schema, then what a schema cannot say. A bad file is refused with a
:class:`~learning.errors.TaskFileError` naming the file, the JSON path of the bad value
(``$.tasks[2].hypotheses[0].coverage``) and the reason.

A run claims its file before it starts (:func:`claim_tasks`): under the file's lock it reads the
file, or creates it empty with its learner's name, so that another learner's run starting on the
same new file is refused at its start rather than when it saves.

Saving (:func:`save_tasks`) takes a file lock beside the file, re-reads it, merges by task name
and writes atomically (:mod:`learning.storage.atomic`): tasks another writer saved meanwhile are
kept, and a task both changed gets both writers' examples (the file's counts plus what this writer
added since it last read the file). Two sessions teaching into one file therefore lose nothing.
"""

from __future__ import annotations

import json
import math
from collections import Counter
from collections.abc import Collection, Iterable, Iterator, Mapping
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from learning.errors import BoundsError, TaskFileError
from learning.storage import atomic, codec
from learning.storage.bounds import parse_bounded, read_bounded
from learning.storage.schema import short, validate
from learning.tasks.evidence import EvidenceTask
from learning.tasks.task import Task

LOCK_TIMEOUT = 60.0
"""How long a save waits for another writer's lock before giving up (s)."""


@dataclass(frozen=True)
class SaveResult:
    """What a save wrote: the file (a link's target), every task now in it, the tasks another
    writer had changed meanwhile (merged with this writer's examples) and the tasks only the
    other writer had (kept)."""

    path: Path
    tasks: tuple[str, ...]
    merged: tuple[str, ...] = ()
    kept: tuple[str, ...] = ()

    def __str__(self) -> str:
        count = len(self.tasks)
        notes = [f"{count} task{'' if count == 1 else 's'}"]
        if self.merged:
            notes.append(f"merged with another session's examples: {', '.join(self.merged)}")
        if self.kept:
            notes.append(f"kept from another session: {', '.join(self.kept)}")
        return f"{self.path} ({'; '.join(notes)})"


# -- saving ---------------------------------------------------------------------------------


def save_tasks(
    tasks: Iterable[Task | EvidenceTask],
    path: Path | str,
    base: Mapping[str, Task | EvidenceTask] | None = None,
    primitives: Collection[str] | None = None,
    learner: str | None = None,
) -> tuple[list[Task | EvidenceTask], SaveResult]:
    """Merge ``tasks`` into the file at ``path`` under its lock and write it atomically.

    Args:
        tasks: This writer's tasks.
        path: The task file; a symbolic link is followed (its target is written, the lock is
            taken beside the target, so every link to one file shares one lock).
        base: The tasks as this writer last read them from this file (None or empty: it never
            did). For a task in the file, what this writer added since ``base`` is added to the
            file's counts; a task the file lacks is written as this writer has it.
        primitives: Passed to :func:`validate` when re-reading the file.
        learner: The writer's name, recorded as ``$.learner`` (the learner that last wrote it).

    Returns:
        The merged tasks (what the file now holds) and a :class:`SaveResult`.

    Raises:
        TaskFileError: the file cannot be locked, read back (refused as by :func:`load_tasks`)
            or written.
    """
    target = atomic.resolve(path)
    base = base or {}
    with _locked(target):
        saved = load_tasks(target, primitives) if target.exists() else []
        merged, result = _merge(list(tasks), saved, base, target)
        written = codec.document(merged, learner)
        problem = validate(written, primitives)
        if problem is not None:  # what the next load would refuse is not written
            raise TaskFileError(target, f"not saved, the next run could not load it: {problem}")
        _write(target, written)
    return merged, result


@contextmanager
def _locked(target: Path) -> Iterator[None]:
    """Hold the lock beside ``target`` (every link to one file shares it); a lock not had
    within :data:`LOCK_TIMEOUT` and a file that cannot be written are :class:`TaskFileError`."""
    import filelock  # at the first save, not at the CLI's start

    try:
        with filelock.FileLock(target.parent / f".{target.name}.lock", timeout=LOCK_TIMEOUT,
                               poll_interval=0.01):
            yield
    except filelock.Timeout:
        raise TaskFileError(
            target, f"locked by another writer for more than {LOCK_TIMEOUT:g} s") from None
    except OSError as error:
        raise TaskFileError(target, f"cannot write: {error.strerror or error}") from error


def _write(target: Path, document: dict) -> None:
    atomic.write_bytes(target, (json.dumps(document, indent=1) + "\n").encode("utf-8"))


def _merge(
    mine: list[Task], saved: list[Task], base: Mapping[str, Task], target: Path
) -> tuple[list[Task], SaveResult]:
    ours = {task.name: task for task in mine}
    merged, changed_there, kept = [], [], []
    for task in saved:
        if task.name not in ours:
            merged.append(task)
            if task.name not in base:
                kept.append(task.name)
            continue
        mine = ours.pop(task.name)
        if type(task) is not type(mine):
            raise TaskFileError(
                target, f"task {task.name!r} in the file was learned by another learner")
        before = base.get(task.name, type(task)(task.name))
        if not _same(task, before):
            changed_there.append(task.name)
        merged.append(_add_news(task, mine, before))
    merged.extend(ours.values())
    result = SaveResult(target, tuple(t.name for t in merged), tuple(changed_there), tuple(kept))
    return merged, result


def _add_news(saved, mine, base):
    """The file's task plus what this writer learned since it read ``base``."""
    if isinstance(saved, EvidenceTask):
        history = saved.history + mine.history[len(base.history):]
        answers = saved.answers + mine.answers[len(base.answers):]
        asked = saved.asked + [key for key in mine.asked if key not in saved.asked]
        return EvidenceTask(saved.name, history, answers, asked)
    coverage = Counter(saved.coverage)
    for hypothesis, count in mine.coverage.items():
        news = count - base.coverage.get(hypothesis, 0)
        if news > 0:
            coverage[hypothesis] += news
    examples = saved.examples + max(mine.examples - base.examples, 0)
    return Task(saved.name, examples, coverage)


def _same(a: Task | EvidenceTask, b: Task | EvidenceTask) -> bool:
    if isinstance(a, EvidenceTask):
        return (a.history, a.answers, a.asked) == (b.history, b.answers, b.asked)
    return a.examples == b.examples and dict(a.coverage) == dict(b.coverage)


# -- loading --------------------------------------------------------------------------------


@dataclass(frozen=True)
class TaskFile:
    """What a task file holds: the learner that last wrote it (None in a version 1 file) and
    its tasks."""

    learner: str | None
    tasks: list[Task | EvidenceTask]


def claim_tasks(
    path: Path | str, learner: str, primitives: Collection[str] | None = None
) -> TaskFile:
    """The file at ``path`` read under its lock, or, if there is none, created empty as
    ``learner``'s (``$.learner``), so that a run of another learner that starts on it later is
    refused before it runs (by the caller, on the :class:`TaskFile` returned).

    Raises:
        TaskFileError: the file is refused as by :func:`load_tasks`, or cannot be locked or
            written.
    """
    target = atomic.resolve(path)
    with _locked(target):
        if target.exists():
            return read_tasks(target, primitives)
        _write(target, codec.document([], learner))
    return TaskFile(learner, [])


def load_tasks(
    path: Path | str, primitives: Collection[str] | None = None
) -> list[Task | EvidenceTask]:
    """The tasks saved in ``path``, validated completely (see :func:`validate`).

    Raises:
        TaskFileError: naming the file, the JSON path of the bad value and the reason.
    """
    return read_tasks(path, primitives).tasks


def read_tasks(path: Path | str, primitives: Collection[str] | None = None) -> TaskFile:
    """The learner and the tasks of the file at ``path``, validated as by :func:`load_tasks`."""
    path = Path(path)
    try:
        text = read_bounded(path).decode("utf-8")
    except OSError as error:
        raise TaskFileError(path, f"cannot read: {error.strerror or error}") from error
    except BoundsError as error:
        raise TaskFileError(path, str(error)) from None
    except UnicodeDecodeError as error:
        raise TaskFileError(path, f"corrupt, not valid JSON: {error}") from error
    try:
        document = parse_bounded(_decode, text)
    except BoundsError as error:
        raise TaskFileError(path, str(error)) from None
    except json.JSONDecodeError as error:
        raise TaskFileError(path, f"corrupt, not valid JSON: {error}") from error
    except ValueError as error:
        raise TaskFileError(path, f"corrupt, not valid JSON: {error}") from error
    problem = validate(document, primitives)
    if problem is not None:
        raise TaskFileError(path, problem)
    return TaskFile(document.get("learner"), [codec.task_in(task) for task in document["tasks"]])


def _decode(text: str) -> Any:
    return json.loads(text, parse_constant=_no_constant, parse_float=_finite)


def _no_constant(name: str) -> None:
    raise ValueError(f"{name} is not a number a task file may hold")


def _finite(text: str) -> float:
    value = float(text)
    if not math.isfinite(value):
        raise ValueError(f"{short(text, 40)} is too large for a number")
    return value
