"""Saving learned tasks to JSON and loading them back, safely when several writers share a file.

The file holds a format name and version, the name of the learner that last wrote it
(``"learner": "default"`` or ``"paper"``; files written before the learners became two classes
have none), then every task. A paper task (:class:`~learning.learners.paper.PaperLearner`) has
its example count and its hypotheses (executables, goal, coverage) in the order they were first
seen, which the choice relies on to break ties. A default-learner task (version 2,
``"learner": "default"``) has its examples (start and end worlds, steps), the teacher's answers
to its questions and the questions it asked: the default learner sums its hypotheses from
these, so they are what it keeps.

Loading validates the whole file before anything is built from it: JSON (no NaN or infinity),
the format and version, a JSON Schema (types, required and unknown keys, ranges), then what a
schema cannot say (coverage at most the example count, unique task names and hypotheses, goals
shaped as the learner makes them, sub-tasks that name a task of the file, primitives the robot
has). A bad file is refused with a :class:`~learning.errors.TaskFileError` naming the file, the
JSON path of the bad value (``$.tasks[2].hypotheses[0].coverage``) and the reason.

A run claims its file before it starts (:func:`claim_tasks`): under the file's lock it reads the
file, or creates it empty with its learner's name, so that another learner's run starting on the
same new file is refused at its start rather than when it saves.

Saving (:func:`save_tasks`) takes a file lock beside the file, re-reads it, merges by task name
and writes atomically (:mod:`learning.storage.atomic`): tasks another writer saved meanwhile are
kept, and a task both changed gets both writers' examples (the file's counts plus what this writer
added since it last read the file). Two sessions teaching into one file therefore lose nothing.
"""

from __future__ import annotations

import functools
import json
import math
import re
from collections import Counter
from collections.abc import Collection, Iterable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from learning.errors import BoundsError, TaskFileError
from learning.hypotheses.expansion import Example
from learning.hypotheses.hypothesis import Hypothesis
from learning.hypotheses.space import Answer, FeatureEvidence, LabelEvidence
from learning.representation.executable import (
    AbstractAction,
    Executable,
    PrimitiveStep,
    SubtaskStep,
)
from learning.representation.goal import Goal, GoalBelief, GoalKind
from learning.representation.world import Features
from learning.storage import atomic
from learning.storage.bounds import parse_bounded, read_bounded
from learning.tasks.evidence import EvidenceTask
from learning.tasks.task import Task

FORMAT = "leo-learning-tasks"
VERSION = 2
"""Version 2 adds the default learner's tasks; version 1 files (paper tasks only) are read."""
READS = (1, 2)
MAX_COUNT = 10**9
"""The largest example count or coverage a file may hold."""
MAX_NAME = 200
"""The most characters of a task's (or a primitive's, a feature's) name."""
LEARNER_NAMES = ("default", "paper")
"""The learners that write task files (``$.learner``)."""
LOCK_TIMEOUT = 60.0
"""How long a save waits for another writer's lock before giving up (s)."""

_FEATURES = {
    "type": "object",
    "propertyNames": {"minLength": 1},
    "additionalProperties": {"type": ["string", "number", "boolean"]},
}
_COUNT = {"type": "integer", "minimum": 0, "maximum": MAX_COUNT}
_NAME = {"type": "string", "minLength": 1, "maxLength": MAX_NAME}
_GOAL = {
    "type": "object",
    "required": ["kind", "beliefs"],
    "additionalProperties": False,
    "properties": {
        "kind": {"enum": [str(kind) for kind in GoalKind]},
        "beliefs": {
            "type": "array",
            "minItems": 1,
            "items": {
                "type": "object",
                "required": ["criteria", "expectation"],
                "additionalProperties": False,
                "properties": {"criteria": _FEATURES, "expectation": _FEATURES},
            },
        },
    },
}


def _one_key(key: str, value: dict) -> dict:
    return {"type": "object", "required": [key], "additionalProperties": False,
            "properties": {key: value}}


_PRIMITIVE = {
    "type": "object",
    "required": ["primitive", "target", "goal"],
    "additionalProperties": False,
    "properties": {"primitive": _NAME, "target": {"oneOf": [{"type": "null"}, _FEATURES]},
                   "goal": _GOAL},
}
_EXECUTABLE = {
    "type": "object",
    "if": {"required": ["abstract"]},
    "then": _one_key("abstract", _NAME),
    "else": {"if": {"required": ["subtask"]}, "then": _one_key("subtask", _NAME),
             "else": _PRIMITIVE},
}
_WORLD = {"type": "object", "propertyNames": {"minLength": 1}, "additionalProperties": _FEATURES}
_EXAMPLE = {
    "type": "object",
    "required": ["start", "end", "steps"],
    "additionalProperties": False,
    "properties": {"start": _WORLD, "end": _WORLD,
                   "steps": {"type": "array", "items": _EXECUTABLE}},
}
_ANSWER = {
    "type": "object",
    "if": {"required": ["feature"]},
    "then": {
        "required": ["feature", "matters", "value"],
        "additionalProperties": False,
        "properties": {"feature": _NAME, "matters": {"type": "boolean"},
                       "value": {"type": ["string", "number", "boolean", "null"]}},
    },
    "else": {
        "required": ["label", "subject", "world", "pending"],
        "additionalProperties": False,
        "properties": {"label": _NAME, "subject": _NAME, "world": _WORLD,
                       "pending": {"type": "boolean"}},
    },
}
_EVIDENCE_TASK = {
    "type": "object",
    "required": ["name", "learner", "history", "answers", "asked"],
    "additionalProperties": False,
    "properties": {
        "name": _NAME,
        "learner": {"const": "default"},
        "history": {"type": "array", "minItems": 1, "maxItems": MAX_COUNT, "items": _EXAMPLE},
        "answers": {"type": "array", "items": _ANSWER},
        "asked": {"type": "array", "items": {"type": "array"}},
    },
}
SCHEMA = {
    "$schema": "https://json-schema.org/draft/2020-12/schema",
    "type": "object",
    "required": ["format", "version", "tasks"],
    "additionalProperties": False,
    "properties": {
        "format": {"const": FORMAT},
        "version": {"enum": list(READS)},
        "learner": {"enum": list(LEARNER_NAMES)},
        "tasks": {
            "type": "array",
            "items": {
                "if": {"required": ["learner"]},
                "then": _EVIDENCE_TASK,
                "else": {
                    "type": "object",
                    "required": ["name", "examples", "hypotheses"],
                    "additionalProperties": False,
                    "properties": {
                        "name": _NAME,
                        "examples": {**_COUNT, "minimum": 1},
                        "hypotheses": {
                            "type": "array",
                            "minItems": 1,
                            "items": {
                                "type": "object",
                                "required": ["executables", "goal", "coverage"],
                                "additionalProperties": False,
                                "properties": {
                                    "executables": {"type": "array",
                                                    "items": _EXECUTABLE},
                                    "goal": _GOAL,
                                    "coverage": _COUNT,
                                },
                            },
                        },
                    },
                },
            },
        },
    },
}
"""The JSON Schema of a task file (what the schema can say; :func:`validate` checks the rest)."""


@functools.cache
def _validator() -> Any:
    """The schema's validator, made at the first task file read: jsonschema takes a tenth of a
    second to import, which the CLI's start does not pay."""
    import jsonschema

    return jsonschema.Draft202012Validator(SCHEMA)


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
    import filelock  # at the first save, not at the CLI's start

    target = atomic.resolve(path)
    base = base or {}
    try:
        lock = target.parent / f".{target.name}.lock"
        with filelock.FileLock(lock, timeout=LOCK_TIMEOUT, poll_interval=0.01):
            saved = load_tasks(target, primitives) if target.exists() else []
            merged, result = _merge(list(tasks), saved, base, target)
            document = _document(merged, learner)
            problem = validate(document, primitives)
            if problem is not None:  # what the next load would refuse is not written
                raise TaskFileError(target, f"not saved, the next run could not load it: "
                                    f"{problem}")
            text = json.dumps(document, indent=1) + "\n"
            atomic.write_bytes(target, text.encode("utf-8"))
    except filelock.Timeout:
        raise TaskFileError(
            target, f"locked by another writer for more than {LOCK_TIMEOUT:g} s") from None
    except OSError as error:
        raise TaskFileError(target, f"cannot write: {error.strerror or error}") from error
    return merged, result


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


def _document(tasks: Iterable[Task | EvidenceTask], learner: str | None) -> dict:
    out = [_evidence_out(t) if isinstance(t, EvidenceTask) else _task_out(t) for t in tasks]
    written = {"learner": learner} if learner is not None else {}
    return {"format": FORMAT, "version": VERSION, **written, "tasks": out}


def _features_out(features: Features) -> dict:
    return dict(sorted(features))


def _goal_out(goal: Goal) -> dict:
    beliefs = [
        {"criteria": _features_out(b.criteria), "expectation": _features_out(b.expectation)}
        for b in goal.beliefs
    ]
    beliefs.sort(key=lambda b: json.dumps(b, sort_keys=True))
    return {"kind": str(goal.kind), "beliefs": beliefs}


def _executable_out(executable: Executable) -> dict:
    if isinstance(executable, AbstractAction):
        return {"abstract": executable.action}
    if isinstance(executable, SubtaskStep):
        return {"subtask": executable.name}
    target = None if executable.target is None else _features_out(executable.target)
    return {"primitive": executable.action, "target": target, "goal": _goal_out(executable.goal)}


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


def _world_out(world: Mapping) -> dict:
    return {object_id: dict(sorted(belief.items())) for object_id, belief in world.items()}


def _answer_out(answer: Answer) -> dict:
    if isinstance(answer, FeatureEvidence):
        return {"feature": answer.name, "matters": answer.matters, "value": answer.value}
    world = {object_id: _features_out(f) for object_id, f in answer.world}
    return {"label": answer.action, "subject": answer.subject_id, "world": world,
            "pending": answer.pending}


def _evidence_out(task: EvidenceTask) -> dict:
    return {
        "name": task.name,
        "learner": "default",
        "history": [
            {"start": _world_out(e.start), "end": _world_out(e.end),
             "steps": [_executable_out(s) for s in e.steps]}
            for e in task.history
        ],
        "answers": [_answer_out(a) for a in task.answers],
        "asked": [_list(key) for key in task.asked],
    }


def _list(item: object) -> object:
    return [_list(i) for i in item] if isinstance(item, tuple) else item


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
    import filelock

    target = atomic.resolve(path)
    try:
        with filelock.FileLock(target.parent / f".{target.name}.lock", timeout=LOCK_TIMEOUT,
                               poll_interval=0.01):
            if target.exists():
                return read_tasks(target, primitives)
            text = json.dumps(_document([], learner), indent=1) + "\n"
            atomic.write_bytes(target, text.encode("utf-8"))
    except filelock.Timeout:
        raise TaskFileError(
            target, f"locked by another writer for more than {LOCK_TIMEOUT:g} s") from None
    except OSError as error:
        raise TaskFileError(target, f"cannot write: {error.strerror or error}") from error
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
    return TaskFile(document.get("learner"), [_task_in(task) for task in document["tasks"]])


def _decode(text: str) -> Any:
    return json.loads(text, parse_constant=_no_constant, parse_float=_finite)


def validate(document: Any, primitives: Collection[str] | None = None) -> str | None:
    """What is wrong with a decoded task file, as "JSON path: reason", or None if nothing.

    ``primitives``, if given, are the action names the robot can perform; a primitive step or
    abstract action naming another is refused.
    """
    if not isinstance(document, dict) or document.get("format") != FORMAT:
        return f"$.format: not a task file (expected format {FORMAT!r})"
    if document.get("version") not in READS:
        return (f"$.version: format version {document.get('version')!r}, this build reads "
                f"{' and '.join(map(str, READS))}")
    from jsonschema.exceptions import best_match

    error = best_match(_validator().iter_errors(document))
    if error is not None:
        return f"{error.json_path}: {_short(error.message)}"
    names = {}
    for t, task in enumerate(document["tasks"]):
        where = f"$.tasks[{t}]"
        if ("learner" in task) != ("learner" in document["tasks"][0]):
            return (f"{where}: a {_learner(task)}-learner task in a file of "
                    f"{_learner(document['tasks'][0])}-learner tasks ($.tasks[0]); a task file "
                    "keeps the tasks of one learner")
        if task["name"] in names:
            return (f"{where}.name: duplicate task name {task['name']!r} "
                    f"(also $.tasks[{names[task['name']]}])")
        names[task["name"]] = t
    writer = document.get("learner")
    if writer is not None and document["tasks"] and _learner(document["tasks"][0]) != writer:
        return (f"$.learner: written by the {writer} learner, but its tasks are "
                f"{_learner(document['tasks'][0])}-learner tasks")
    for t, task in enumerate(document["tasks"]):
        check = _check_evidence if "learner" in task else _check_task
        problem = check(task, f"$.tasks[{t}]", names, primitives)
        if problem is not None:
            return problem
    return None


def _learner(task: dict) -> str:
    return "default" if "learner" in task else "paper"


def _check_task(
    task: dict, where: str, names: Mapping[str, int], primitives: Collection[str] | None
) -> str | None:
    seen: dict[Hypothesis, int] = {}
    for h, hypothesis in enumerate(task["hypotheses"]):
        at = f"{where}.hypotheses[{h}]"
        if hypothesis["coverage"] > task["examples"]:
            count = task["examples"]
            return (f"{at}.coverage: {hypothesis['coverage']} exceeds the task's "
                    f"{count} example{'' if count == 1 else 's'}")
        problem = _check_goal(hypothesis["goal"], f"{at}.goal")
        executables = hypothesis["executables"]
        for e, executable in enumerate(executables):
            problem = problem or _check_executable(
                executable, f"{at}.executables[{e}]", len(executables), hypothesis["goal"],
                names, primitives)
        if problem is not None:
            return problem
        built = _hypothesis_in(hypothesis)
        if built in seen:
            return f"{at}: the same hypothesis as {where}.hypotheses[{seen[built]}]"
        seen[built] = h
    return None


def _check_evidence(
    task: dict, where: str, names: Mapping[str, int], primitives: Collection[str] | None
) -> str | None:
    """What a schema cannot say of a default-learner task: its steps are well formed, and a
    label answer names an object of its world."""
    for x, example in enumerate(task["history"]):
        steps = example["steps"]
        for e, step in enumerate(steps):
            at = f"{where}.history[{x}].steps[{e}]"
            if "abstract" in step:
                return f"{at}: an example's steps are primitives or sub-tasks, not abstract"
            problem = _check_executable(step, at, len(steps), None, names, primitives)
            if problem is not None:
                return problem
    for a, answer in enumerate(task["answers"]):
        if "label" in answer and answer["subject"] not in answer["world"]:
            return (f"{where}.answers[{a}].subject: {answer['subject']!r} is not an object of "
                    f"the answer's world")
    return None


def _check_executable(
    executable: dict, at: str, count: int, goal: dict, names: Mapping[str, int],
    primitives: Collection[str] | None,
) -> str | None:
    if "subtask" in executable:
        if executable["subtask"] not in names:
            known = ", ".join(repr(n) for n in names) or "none"
            return f"{at}.subtask: unknown sub-task {executable['subtask']!r} (tasks: {known})"
        return None
    key = "abstract" if "abstract" in executable else "primitive"
    if primitives is not None and executable[key] not in primitives:
        return (f"{at}.{key}: unknown primitive {executable[key]!r} "
                f"(this robot's: {', '.join(sorted(primitives))})")
    if key == "abstract":
        if count != 1:
            return f"{at}: an abstract action is a hypothesis's only executable"
        if goal["kind"] != GoalKind.STATE_CHANGE or len(goal["beliefs"]) != 1:
            return f"{at}: an abstract action needs a state-change goal of one belief"
        return None
    return _check_goal(executable["goal"], f"{at}.goal")


def _check_goal(goal: dict, at: str) -> str | None:
    beliefs = goal["beliefs"]
    keys = [json.dumps(b, sort_keys=True) for b in beliefs]
    for b, key in enumerate(keys):
        if key in keys[:b]:
            return f"{at}.beliefs[{b}]: the same belief twice"
    if goal["kind"] == GoalKind.JUST_DO_IT:
        if len(beliefs) != 1:
            return f"{at}.beliefs: a just-do-it goal has one belief, not {len(beliefs)}"
        if beliefs[0]["expectation"]:
            return f"{at}.beliefs[0].expectation: a just-do-it goal expects no change"
        return None
    for b, belief in enumerate(beliefs):
        if not belief["expectation"]:
            return f"{at}.beliefs[{b}].expectation: a state-change belief expects a change"
    return None


def _short(message: str, limit: int = 300) -> str:
    """A message with very long numbers cut to their first digits and their length."""
    message = re.sub(r"\d{21,}", lambda m: f"{m[0][:6]}…({len(m[0])} digits)", message)
    return message if len(message) <= limit else message[: limit - 1] + "…"


def _no_constant(name: str) -> None:
    raise ValueError(f"{name} is not a number a task file may hold")


def _finite(text: str) -> float:
    value = float(text)
    if not math.isfinite(value):
        raise ValueError(f"{_short(text, 40)} is too large for a number")
    return value


def _features_in(data: dict) -> Features:
    return frozenset(data.items())


def _goal_in(data: dict) -> Goal:
    beliefs = frozenset(
        GoalBelief(_features_in(b["criteria"]), _features_in(b["expectation"]))
        for b in data["beliefs"]
    )
    return Goal(GoalKind(data["kind"]), beliefs)


def _executable_in(data: dict) -> Executable:
    if "abstract" in data:
        return AbstractAction(data["abstract"])
    if "subtask" in data:
        return SubtaskStep(data["subtask"])
    target = None if data["target"] is None else _features_in(data["target"])
    return PrimitiveStep(data["primitive"], target, _goal_in(data["goal"]))


def _hypothesis_in(data: dict) -> Hypothesis:
    executables = tuple(_executable_in(e) for e in data["executables"])
    return Hypothesis(executables, _goal_in(data["goal"]))


def _world_in(data: dict) -> dict:
    return {object_id: dict(belief) for object_id, belief in data.items()}


def _answer_in(data: dict) -> Answer:
    if "feature" in data:
        return FeatureEvidence(data["feature"], data["matters"], data["value"])
    world = tuple((object_id, _features_in(f)) for object_id, f in data["world"].items())
    subject = data["subject"]
    return LabelEvidence(data["label"], dict(world)[subject], world, subject, data["pending"])


def _tuple(item: object) -> object:
    return tuple(_tuple(i) for i in item) if isinstance(item, list) else item


def _evidence_in(data: dict) -> EvidenceTask:
    history = [
        Example(_world_in(e["start"]), _world_in(e["end"]),
                tuple(_executable_in(s) for s in e["steps"]))
        for e in data["history"]
    ]
    answers = [_answer_in(a) for a in data["answers"]]
    return EvidenceTask(data["name"], history, answers, [_tuple(k) for k in data["asked"]])


def _task_in(data: dict) -> Task | EvidenceTask:
    if "learner" in data:
        return _evidence_in(data)
    coverage = Counter({_hypothesis_in(h): h["coverage"] for h in data["hypotheses"]})
    return Task(data["name"], data["examples"], coverage)
