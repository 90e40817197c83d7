"""A learner of your own, in the loop: a most-general-first version-space learner.

Any object with the attributes and methods of ``learning.learners.protocol.Learner`` can be
taught by Leo's teachers, act in physics and run in a study. This one is of another kind than
ours: it keeps the *version space* of goals "every object matching CRITERIA ends with
state=VALUE" that agree with every example (Mitchell's candidate elimination, without a prior),
and acts on the most general member (the fewest criteria). Its confidence is the share of the
version space that would do the same thing here. It cannot ask (``asks = False``); it explains
(its version space).

Run from the repository's root folder:

    leo teach fig2-buttons-on --learner examples.my_learner:make
    leo study benchmark --learner examples.my_learner:make
    python examples/my_learner.py      # a lesson, then a small study, from Python
"""

from __future__ import annotations

import itertools
import json
import os
import tempfile
from collections.abc import Collection, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from learning import Action, GiveUp, TaskFileError, TeachingError
from learning.questions.question import Question, Reply

EXPECTED = "state"
"""The feature a goal is about; every other feature may be a criterion."""
FORMAT = "my-version-space-learner"


@dataclass(frozen=True)
class Goal:
    """Every object matching ``criteria`` ends with ``EXPECTED = value``; done by ``action``."""

    criteria: tuple[tuple[str, str], ...]
    value: str
    action: str

    @property
    def executable(self) -> str:
        return self.action

    def selects(self, belief: dict) -> bool:
        return all(belief.get(k) == v for k, v in self.criteria)

    def to_do(self, world: dict) -> tuple[str, ...]:
        """The objects still short of the goal, in id order."""
        return tuple(sorted(i for i, b in world.items()
                            if self.selects(b) and b.get(EXPECTED) != self.value))

    def holds(self, world: dict) -> bool:
        return not self.to_do(world)

    def describe(self) -> dict:
        return {"executable": self.action, "kind": "version space",
                "goal": {**dict(self.criteria), EXPECTED: self.value}}


@dataclass
class Attempt:
    """Presses (or points at) each object the goal still needs, one at a time, up to 3 tries."""

    hypothesis: Goal
    confidence: float
    start: dict
    gave_up: list[GiveUp] = field(default_factory=list)
    steps: list[str] = field(default_factory=list)
    world: dict = field(default_factory=dict)

    @property
    def tentative(self) -> bool:
        return self.confidence < 0.5

    def next(self, world: dict) -> Action | None:
        self.world = world
        for target in self.hypothesis.to_do(world):
            tries = self.steps.count(target)
            if tries < 3:
                self.steps.append(target)
                return Action(self.hypothesis.action, target)
            if all(g.target != target for g in self.gave_up):
                self.gave_up.append(GiveUp(target, self.hypothesis.action, tries,
                                           f"{target} did not change after {tries} tries"))
        return None


@dataclass
class Task:
    """The examples of a task: (start world, end world, action name)."""

    examples: list[tuple[dict, dict, str]] = field(default_factory=list)

    def version_space(self) -> list[Goal]:
        """Every goal consistent with every example, the most general first: its criteria
        shared by every object an example changed, its goal holding in every example's end."""
        changed = [end[i] for start, end, _ in self.examples for i in end
                   if start.get(i, {}).get(EXPECTED) != end[i].get(EXPECTED)]
        if not changed:
            return []
        value, action = changed[0].get(EXPECTED), self.examples[0][2]
        common = set.intersection(*({(k, v) for k, v in belief.items() if k != EXPECTED}
                                    for belief in changed))
        found = []
        for size in range(len(common) + 1):
            for criteria in itertools.combinations(sorted(common), size):
                goal = Goal(criteria, value, action)
                if all(goal.holds(end) for _, end, _ in self.examples):
                    found.append(goal)
        return found


class VersionSpaceLearner:
    """The most general goal consistent with every example; no questions, no sub-tasks."""

    name = "version-space"
    asks = False
    explains = True
    explores = False

    def __init__(self) -> None:
        self._tasks: dict[str, Task] = {}
        self._lesson: tuple[str, dict, list[str]] | None = None
        self._attempt: tuple[str, Attempt] | None = None
        self._refining = False

    tasks = property(lambda self: {n: t for n, t in self._tasks.items() if t.version_space()})
    teaching = property(lambda self: self._lesson[0] if self._lesson else None)
    refining = property(lambda self: self._refining)
    awaiting_feedback = property(lambda self: self._attempt is not None)

    def begin(self, name: str, world: dict) -> None:
        if self._lesson is not None:
            raise TeachingError("this learner learns no sub-tasks")
        self._attempt = None
        self._lesson = (name, _copy(world), [])

    def record_action(self, action: Action, before: dict, after: dict) -> None:
        if self._lesson is None:
            raise TeachingError("no task is being taught")
        self._lesson[2].append(action.name)

    def record_subtask(self, name: str) -> None:
        raise TeachingError("this learner learns no sub-tasks")

    def end(self, world: dict, name: str | None = None) -> dict:
        if self._lesson is None:
            raise TeachingError("no task is being taught")
        task, start, actions = self._lesson
        self._lesson, self._refining = None, False
        self._tasks.setdefault(task, Task()).examples.append(
            (start, _copy(world), actions[0] if actions else "press"))
        return self.summary(task)

    def abandon(self) -> list[str]:
        dropped = [self._lesson[0]] if self._lesson else []
        self._lesson, self._refining = None, False
        return dropped

    def knows(self, name: str) -> bool:
        return bool(self._tasks.get(name) and self._tasks[name].version_space())

    def examples(self, name: str) -> int:
        return len(self._tasks[name].examples)

    def best(self, name: str) -> tuple[Goal, float]:
        space = self._tasks[name].version_space()
        return space[0], 1 / len(space)

    def choose(self, name: str, world: dict) -> tuple[Goal, float]:
        space = self._tasks[name].version_space()
        same = [g for g in space if g.to_do(world) == space[0].to_do(world)]
        return space[0], len(same) / len(space)

    def top(self, name: str, count: int) -> list[tuple[dict, float]]:
        space = self._tasks[name].version_space()
        return [(goal.describe(), 1 / len(space)) for goal in space[:count]]

    def summary(self, name: str) -> dict:
        if not self.knows(name):  # no goal of this shape explains every example
            return {"task": name, "best_hypothesis": None, "confidence": 0.0, "tentative": True,
                    "examples": self.examples(name), "hypotheses": 0}
        goal, share = self.best(name)
        return {"task": name, "best_hypothesis": {**goal.describe(), "subtasks": []},
                "confidence": share, "tentative": share < 0.5,
                "examples": self.examples(name),
                "hypotheses": len(self._tasks[name].version_space())}

    def execute(self, name: str, world: dict) -> Attempt:
        goal, confidence = self.choose(name, world)
        attempt = Attempt(goal, confidence, _copy(world))
        self._attempt = (name, attempt)
        return attempt

    def good(self, world: dict | None = None) -> dict | None:
        if self._refining:
            return self.end(world if world is not None else self._lesson[1])
        if self._attempt is None:
            return None
        (name, attempt), self._attempt = self._attempt, None
        if attempt.steps:  # a confirmed attempt is an example too
            end = _copy(world if world is not None else attempt.world)
            self._tasks[name].examples.append((attempt.start, end, attempt.hypothesis.action))
        return self.summary(name)

    def not_quite(self, world: dict | None = None) -> None:
        if self._attempt is None:
            raise TeachingError("'Not quite' needs an attempt awaiting feedback")
        (name, attempt), self._attempt = self._attempt, None
        self._lesson = (name, attempt.start, [attempt.hypothesis.action] * len(attempt.steps))
        self._refining = True

    def question(self, name: str, world: dict, asked: Sequence[Question] = ()) -> Question | None:
        return None

    def answer(self, question: Question, reply: Reply | None) -> dict:
        raise TeachingError("this learner asks no questions")

    def save(self, path: Path | str) -> Path:
        path = Path(path)
        document = {"format": FORMAT, "tasks": {
            name: [[s, e, a] for s, e, a in task.examples] for name, task in self._tasks.items()}}
        with tempfile.NamedTemporaryFile("w", dir=path.parent or ".", delete=False,
                                         suffix=".tmp") as temporary:
            json.dump(document, temporary)
        os.replace(temporary.name, path)  # whole or not at all
        return path

    def restore(self, path: Path | str, primitives: Collection[str] | None = None) -> None:
        try:
            document = json.loads(Path(path).read_text(encoding="utf-8"))
        except (OSError, ValueError) as error:
            raise TaskFileError(path, f"cannot read: {error}") from error
        if not isinstance(document, dict) or document.get("format") != FORMAT:
            raise TaskFileError(path, f"not a {FORMAT} file")
        for name, examples in document["tasks"].items():
            self._tasks[name] = Task([(s, e, a) for s, e, a in examples])


def _copy(world: dict) -> dict:
    return {i: dict(b) for i, b in world.items()}


def make() -> VersionSpaceLearner:
    """The factory ``--learner examples.my_learner:make`` calls."""
    return VersionSpaceLearner()


if __name__ == "__main__":
    import sys

    from leo.cli import main
    from leo.testing import check_learner

    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # examples.my_learner
    with tempfile.TemporaryDirectory() as folder:  # a lesson: the paper's Fig. 2
        report = Path(folder) / "report.json"
        main(["teach", "fig2-buttons-on", "--learner", "examples.my_learner:make", "--quiet",
              "--report", str(report)])
        for trial in json.loads(report.read_text())["trials"]:
            pressed = [a["color"] for a in trial["leo_actions"] if a["action"] == "press"]
            print(f"trial {trial['index']}: pressed {pressed}, goal achieved: "
                  f"{trial['goal_achieved']}")
    for row in check_learner("examples.my_learner:make", families=["all-on"]):  # a study
        print(row)
