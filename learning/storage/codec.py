"""The JSON form of learned tasks: a task file's document built from tasks and tasks built back
from a document (one that :func:`learning.storage.schema.validate` has passed).

A paper task (:class:`~learning.learners.paper.PaperLearner`) is its example count and its
hypotheses (executables, goal, coverage) in the order they were first seen, which the choice
relies on to break ties. A default-learner task (``"learner": "default"``) is its examples
(start and end worlds, steps), the teacher's answers to its questions and the questions it
asked: the default learner sums its hypotheses from these, so they are what it keeps.
"""

from __future__ import annotations

import json
from collections import Counter
from collections.abc import Iterable, Mapping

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


# -- writing --------------------------------------------------------------------------------


def document(tasks: Iterable[Task | EvidenceTask], learner: str | None) -> dict:
    """The task file's document of ``tasks``, as ``learner`` (None: unnamed) writes it."""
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


# -- reading --------------------------------------------------------------------------------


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


def hypothesis_in(data: dict) -> Hypothesis:
    """The paper's hypothesis a document's ``hypotheses[i]`` holds."""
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


def task_in(data: dict) -> Task | EvidenceTask:
    """The task a validated document's ``tasks[i]`` holds: the paper's or the default's."""
    if "learner" in data:
        return _evidence_in(data)
    coverage = Counter({hypothesis_in(h): h["coverage"] for h in data["hypotheses"]})
    return Task(data["name"], data["examples"], coverage)
