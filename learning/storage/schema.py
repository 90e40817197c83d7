"""What a task file may hold: a JSON Schema (types, required and unknown keys, ranges), then
what a schema cannot say (coverage at most the example count, unique task names and hypotheses,
goals shaped as the learner makes them, sub-tasks that name a task of the file, primitives the
robot has, one learner's tasks in a file). Loading and saving check with the one
:func:`validate`, so a save never writes what the next load refuses.
"""

from __future__ import annotations

import functools
import json
import re
from collections.abc import Collection, Mapping
from typing import Any

from learning.hypotheses.hypothesis import Hypothesis
from learning.representation.goal import GoalKind
from learning.storage.codec import FORMAT, LEARNER_NAMES, MAX_COUNT, MAX_NAME, READS, hypothesis_in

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
        return f"{error.json_path}: {short(error.message)}"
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
        built = hypothesis_in(hypothesis)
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


def short(message: str, limit: int = 300) -> str:
    """A message with very long numbers cut to their first digits and their length."""
    message = re.sub(r"\d{21,}", lambda m: f"{m[0][:6]}…({len(m[0])} digits)", message)
    return message if len(message) <= limit else message[: limit - 1] + "…"
