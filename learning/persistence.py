"""Saving learned tasks to JSON and loading them back.

The file holds a format name and version, then every task with its example count and its
hypotheses (executables, goal, coverage) in the order they were first seen, which the choice
relies on to break ties. Writing is atomic: the JSON goes to a temporary file in the same
directory, is flushed and fsynced, then renamed over the target, so a crash mid-save leaves the
old file intact. A file that is not valid JSON, of another format or version, or malformed is
refused with a :class:`~learning.errors.TaskFileError` naming the file and the reason.
"""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Iterable
from pathlib import Path

from learning.errors import TaskFileError
from learning.executable import AbstractAction, Executable, PrimitiveStep, SubtaskStep
from learning.goal import Goal, GoalBelief, GoalKind
from learning.hypothesis import Hypothesis
from learning.task import Task
from learning.world import Features

FORMAT = "leo-learning-tasks"
VERSION = 1


def _features_out(features: Features) -> dict:
    return dict(sorted(features))


def _features_in(data: dict) -> Features:
    if not isinstance(data, dict):
        raise TypeError(f"features must be an object, not {data!r}")
    return frozenset(data.items())


def _goal_out(goal: Goal) -> dict:
    beliefs = [
        {"criteria": _features_out(b.criteria), "expectation": _features_out(b.expectation)}
        for b in goal.beliefs
    ]
    beliefs.sort(key=lambda b: json.dumps(b, sort_keys=True))
    return {"kind": str(goal.kind), "beliefs": beliefs}


def _goal_in(data: dict) -> Goal:
    beliefs = frozenset(
        GoalBelief(_features_in(b["criteria"]), _features_in(b["expectation"]))
        for b in data["beliefs"]
    )
    return Goal(GoalKind(data["kind"]), beliefs)


def _executable_out(executable: Executable) -> dict:
    if isinstance(executable, AbstractAction):
        return {"abstract": executable.action}
    if isinstance(executable, SubtaskStep):
        return {"subtask": executable.name}
    target = None if executable.target is None else _features_out(executable.target)
    return {"primitive": executable.action, "target": target, "goal": _goal_out(executable.goal)}


def _executable_in(data: dict) -> Executable:
    if "abstract" in data:
        return AbstractAction(data["abstract"])
    if "subtask" in data:
        return SubtaskStep(data["subtask"])
    target = None if data["target"] is None else _features_in(data["target"])
    return PrimitiveStep(data["primitive"], target, _goal_in(data["goal"]))


def _task_out(task: Task) -> dict:
    return {
        "name": task.name,
        "examples": task.examples,
        "hypotheses": [
            {
                "executables": [_executable_out(e) for e in h.executables],
                "goal": _goal_out(h.goal),
                "coverage": coverage,
            }
            for h, coverage in task.coverage.items()
        ],
    }


def _task_in(data: dict) -> Task:
    coverage = {}
    for h in data["hypotheses"]:
        executables = tuple(_executable_in(e) for e in h["executables"])
        hypothesis = Hypothesis(executables, _goal_in(h["goal"]))
        coverage[hypothesis] = int(h["coverage"])
    return Task(str(data["name"]), int(data["examples"]), coverage)


def save_tasks(tasks: Iterable[Task], path: Path | str) -> None:
    """Write ``tasks`` to ``path`` atomically (temporary file, fsync, rename)."""
    document = {"format": FORMAT, "version": VERSION, "tasks": [_task_out(t) for t in tasks]}
    write_json_atomic(document, path)


def write_json_atomic(document: object, path: Path | str) -> None:
    """Write a JSON document so that a crash mid-write leaves any old file whole: a temporary
    file in the same folder, flushed to disk, then renamed over the old one."""
    path = Path(path)
    descriptor, temporary = tempfile.mkstemp(
        dir=path.parent, prefix=f".{path.name}.", suffix=".tmp"
    )
    try:
        with os.fdopen(descriptor, "w", encoding="utf-8") as handle:
            json.dump(document, handle, indent=1)
            handle.write("\n")
            handle.flush()
            os.fsync(handle.fileno())
        os.replace(temporary, path)
    except BaseException:
        Path(temporary).unlink(missing_ok=True)
        raise


def load_tasks(path: Path | str) -> list[Task]:
    """The tasks saved in ``path``; raises :class:`TaskFileError` if the file is not usable."""
    path = Path(path)
    try:
        document = json.loads(path.read_text(encoding="utf-8"))
    except OSError as error:
        raise TaskFileError(path, f"cannot read: {error.strerror or error}") from error
    except (UnicodeDecodeError, json.JSONDecodeError) as error:
        raise TaskFileError(path, f"corrupt, not valid JSON: {error}") from error
    if not isinstance(document, dict) or document.get("format") != FORMAT:
        raise TaskFileError(path, f"not a task file (expected format {FORMAT!r})")
    if document.get("version") != VERSION:
        raise TaskFileError(
            path, f"format version {document.get('version')!r}, this build reads {VERSION}"
        )
    try:
        return [_task_in(t) for t in document["tasks"]]
    except (KeyError, TypeError, ValueError, AttributeError) as error:
        raise TaskFileError(path, f"malformed task data: {error!r}") from error
