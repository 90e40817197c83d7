"""The paper's Q-learning baseline (section V-B, Table II) as a learner in the loop.

:mod:`learning.qlearning.baseline` runs Table II on an abstract toggle model; this is the same
learner behind the :class:`~learning.learners.protocol.Learner` protocol, so the robot presses
real buttons for it. The state is the ON/OFF configuration of the objects that have a ``state``
feature (in the order of their ids: the slots from the robot's left), the actions are presses,
and the reward is the teacher's "Good!" (+1, the episode ends); every other transition is worth
nothing. "Do X" starts (or continues) an episode: the learner presses once, greedily on its
Q-table with ties broken at random (the .5 initialisation does the exploring), and pauses; while
the teacher says nothing the robot goes on, one press at a time (``explores``). A transition is
settled when the next one starts or the reward comes, so the reward lands on the press that
reached the goal.

Taught lessons are used too: the presses of a demonstration are settled in order, the last with
the reward of its "X is done". ``seeded=True`` is Table II's third configuration: a three-button
table starts from a two-button one (the task's own, if it was learned on two buttons, else one
trained afresh on the abstract model, as in the paper, whose presses are not counted).
"""

from __future__ import annotations

import json
from collections.abc import Collection, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType

import numpy as np

from learning.errors import TaskFileError, TeachingError, UnknownTaskError
from learning.learners.execution import GiveUp
from learning.qlearning.baseline import ALPHA, GAMMA, initial_table, learn, seeded_table
from learning.questions.question import Question, Reply
from learning.representation.action import Action
from learning.representation.world import World
from learning.storage import atomic

FORMAT = "leo-qlearning-tables"
VERSION = 1
PRESS = "press"


def buttons_of(world: World) -> list[str]:
    """The ids of the objects with an ON/OFF ``state``, in id order (``b2`` before ``b10``)."""
    ids = [i for i, belief in world.items() if belief.get("state") in ("ON", "OFF")]
    return sorted(ids, key=lambda i: (len(i), i))


def state_of(world: World, ids: list[str]) -> int:
    """The configuration as a number: bit ``i`` set when ``ids[i]`` is ON."""
    return sum(1 << i for i, name in enumerate(ids) if world[name]["state"] == "ON")


def configuration(state: int, buttons: int) -> str:
    """A configuration in words, e.g. ``ON,OFF,ON``."""
    return ",".join("ON" if state >> i & 1 else "OFF" for i in range(buttons))


def optimal_for(q: np.ndarray, goal: int) -> bool:
    """Whether, in every state but ``goal``, every greedy action toggles a button that differs
    from the goal (so any greedy path reaches it in the fewest presses)."""
    for state in range(q.shape[0]):
        if state == goal:
            continue
        greedy = np.flatnonzero(q[state] == q[state].max())
        if any(not (state ^ goal) >> int(a) & 1 for a in greedy):
            return False
    return True


@dataclass(frozen=True)
class Policy:
    """The greedy policy of a task's table, as the front ends show it."""

    buttons: int
    goal: int | None

    @property
    def executable(self) -> str:
        return "greedy Q-policy"

    def describe(self) -> dict:
        goal = {} if self.goal is None else {"configuration": configuration(self.goal,
                                                                             self.buttons)}
        return {"executable": self.executable, "kind": "policy", "goal": goal}


@dataclass
class QTask:
    """One task's Q-tables (one per number of buttons), what rewarded it, and how often."""

    name: str
    tables: dict[int, np.ndarray] = field(default_factory=dict)
    goals: dict[int, int] = field(default_factory=dict)
    """The last rewarded configuration per number of buttons."""
    examples: int = 0


@dataclass
class _Transition:
    """A press whose outcome is not settled yet."""

    task: str
    buttons: int
    state: int
    action: int


@dataclass
class QStep:
    """One press of an episode: the greedy press, then a pause for the teacher."""

    hypothesis: Policy
    confidence: float
    action: Action | None
    gave_up: list[GiveUp] = field(default_factory=list)
    tentative: bool = False
    """Q-learning has no notion of being unsure: the robot never glances before a press."""

    def next(self, world: World) -> Action | None:
        action, self.action = self.action, None
        return action


@dataclass
class _Lesson:
    name: str
    ids: list[str]
    steps: list[tuple[int, int, int]]
    """(state, action, state after) of each led press."""
    refinement: bool = False


class QLearner:
    """Q-learning in the loop: a table per task and number of buttons, rewarded by "Good!".

    Args:
        seed: Seeds the tie-breaking among equal Q-values (and the seeding's two-button run).
        seeded: Start a three-button table from a two-button one (Table II's third column).
        alpha, gamma: The learning rate and discount (:mod:`learning.qlearning.baseline`'s).
    """

    name = "qlearning"
    asks = False
    explains = False
    explores = True

    def __init__(self, seed: int = 0, seeded: bool = False, alpha: float = ALPHA,
                 gamma: float = GAMMA) -> None:
        self.seeded = seeded
        if seeded:
            self.name = "qlearning-seeded"
        self.alpha = alpha
        self.gamma = gamma
        self._rng = np.random.default_rng(seed)
        self._tasks: dict[str, QTask] = {}
        self._pending: _Transition | None = None
        self._lesson: _Lesson | None = None
        self.presses = 0
        """Presses the learner chose itself (led presses not counted)."""

    # -- where the dialog stands ------------------------------------------------------------

    @property
    def tasks(self) -> Mapping[str, QTask]:
        return MappingProxyType(self._tasks)

    @property
    def teaching(self) -> str | None:
        return self._lesson.name if self._lesson is not None else None

    @property
    def refining(self) -> bool:
        return self._lesson is not None and self._lesson.refinement

    @property
    def awaiting_feedback(self) -> bool:
        return self._pending is not None

    # -- lessons: a demonstration is an episode the teacher pressed through -----------------

    def begin(self, name: str, world: World) -> None:
        if self._lesson is not None:
            raise TeachingError(f"already teaching {self._lesson.name!r}; the Q-learner "
                                "learns no sub-tasks")
        self._pending = None
        self._lesson = _Lesson(name, buttons_of(world), [])

    def record_action(self, action: Action, before: World, after: World) -> None:
        lesson = self._open_lesson(f"record {action.name}")
        if action.name != PRESS or action.target not in lesson.ids:
            return  # looking and pointing change nothing the table is about
        ids = lesson.ids
        lesson.steps.append((state_of(before, ids), ids.index(action.target),
                             state_of(after, ids)))

    def record_subtask(self, name: str) -> None:
        raise TeachingError("the Q-learner learns no sub-tasks")

    def end(self, world: World, name: str | None = None) -> dict:
        lesson = self._open_lesson("end a task")
        if name is not None and name != lesson.name:
            raise TeachingError(f"{name!r} is done, but the task being taught is {lesson.name!r}")
        self._lesson = None
        buttons = len(lesson.ids)
        task = self._task(lesson.name)
        if buttons:
            q = self._table(task, buttons)
            for number, (state, action, after) in enumerate(lesson.steps, 1):
                self._update(q, state, action, after, terminal=number == len(lesson.steps))
            task.goals[buttons] = state_of(world, lesson.ids)
        task.examples += 1
        return self.summary(lesson.name)

    def abandon(self) -> list[str]:
        dropped = [self._lesson.name] if self._lesson is not None else []
        self._lesson = None
        self._pending = None
        return dropped

    # -- knowledge --------------------------------------------------------------------------

    def knows(self, name: str) -> bool:
        return name in self._tasks

    def task(self, name: str) -> QTask:
        if name not in self._tasks:
            raise UnknownTaskError(name, self._tasks)
        return self._tasks[name]

    def examples(self, name: str) -> int:
        return self.task(name).examples

    def table(self, name: str, buttons: int) -> np.ndarray | None:
        """The task's Q-table for ``buttons`` buttons (states x presses), if it has one."""
        return self.task(name).tables.get(buttons) if self.knows(name) else None

    def optimal(self, name: str, buttons: int, goal: int) -> bool:
        """Whether the greedy policy reaches configuration ``goal`` in the fewest presses from
        every other configuration of ``buttons`` buttons."""
        q = self.table(name, buttons)
        return q is not None and optimal_for(q, goal)

    def best(self, name: str) -> tuple[Policy, float]:
        """The policy and the mean value of its best press over the configurations."""
        task = self.task(name)
        buttons = max(task.tables, default=0)
        value = float(task.tables[buttons].max(axis=1).mean()) if buttons else 0.0
        return Policy(buttons, task.goals.get(buttons)), min(value, 1.0)

    def choose(self, name: str, world: World) -> tuple[Policy, float]:
        """The policy and the value of its best press here (1: one press from the reward)."""
        ids = buttons_of(world)
        task = self._tasks.get(name) or QTask(name)
        q = task.tables.get(len(ids))
        value = float(q[state_of(world, ids)].max()) if q is not None else 0.0
        return Policy(len(ids), task.goals.get(len(ids))), min(value, 1.0)

    def top(self, name: str, count: int) -> list[tuple[dict, float]]:
        return []

    def summary(self, name: str) -> dict:
        policy, confidence = self.best(name)
        return {"task": name, "best_hypothesis": {**policy.describe(), "subtasks": []},
                "confidence": confidence, "tentative": False,
                "examples": self.task(name).examples, "hypotheses": 0}

    # -- acting and feedback ----------------------------------------------------------------

    def execute(self, name: str, world: World) -> QStep:
        """One greedy press in ``world`` (settling the press before it as worth nothing)."""
        ids = buttons_of(world)
        self._settle(world, reward=False)
        task = self._task(name)
        policy = Policy(len(ids), task.goals.get(len(ids)))
        if not ids:
            give_up = GiveUp(None, PRESS, 0, "nothing here has an ON/OFF state to press")
            return QStep(policy, 0.0, None, [give_up])
        q = self._table(task, len(ids))
        state = state_of(world, ids)
        row = q[state]
        action = int(self._rng.choice(np.flatnonzero(row == row.max())))
        self._pending = _Transition(name, len(ids), state, action)
        self.presses += 1
        return QStep(policy, min(float(row.max()), 1.0), Action(PRESS, ids[action]))

    def good(self, world: World | None = None) -> dict | None:
        """The reward: the press that led here (or the refinement's last) earns +1."""
        if self._lesson is not None and self._lesson.refinement:
            return self.end(world if world is not None else {}, self._lesson.name)
        pending = self._pending
        if pending is None:
            return None
        if world is not None:
            self._settle(world, reward=True)
        else:
            self._pending = None
        task = self.task(pending.task)
        task.examples += 1
        return self.summary(pending.task)

    def not_quite(self, world: World | None = None) -> None:
        """No reward: the press is settled as worth nothing; the teacher leads on."""
        pending = self._pending
        if pending is None or self._lesson is not None:
            raise TeachingError("'Not quite' needs an attempt awaiting feedback; none is")
        if world is not None:
            self._settle(world, reward=False)
        self._pending = None
        ids = buttons_of(world) if world is not None else []
        self._lesson = _Lesson(pending.task, ids, [], refinement=True)

    def question(self, name: str, world: World, asked: Sequence[Question] = ()) -> Question | None:
        return None

    def answer(self, question: Question, reply: Reply | None) -> dict:
        raise TeachingError("the Q-learner asks no questions")

    # -- persistence ------------------------------------------------------------------------

    def save(self, path: Path | str) -> Path:
        """Write the tables to ``path`` (JSON, atomically); returns the file written."""
        document = {"format": FORMAT, "version": VERSION, "learner": self.name, "tasks": [
            {"name": t.name, "examples": t.examples,
             "tables": {str(n): q.tolist() for n, q in sorted(t.tables.items())},
             "goals": {str(n): g for n, g in sorted(t.goals.items())}}
            for t in self._tasks.values()]}
        target = atomic.resolve(path)
        try:
            return atomic.write_bytes(target, (json.dumps(document) + "\n").encode())
        except OSError as error:
            raise TaskFileError(target, f"cannot write: {error.strerror or error}") from error

    def restore(self, path: Path | str, primitives: Collection[str] | None = None) -> None:
        """Read tables saved by :meth:`save`; a file of another format is refused."""
        target = atomic.resolve(path)
        try:
            document = json.loads(target.read_text(encoding="utf-8"))
        except OSError as error:
            raise TaskFileError(target, f"cannot read: {error.strerror or error}") from error
        except ValueError as error:
            raise TaskFileError(target, f"corrupt, not valid JSON: {error}") from error
        if not isinstance(document, dict) or document.get("format") != FORMAT:
            raise TaskFileError(target, f"$.format: not a Q-learner's file (expected format "
                                f"{FORMAT!r}; use the --learner that wrote it)")
        if document.get("version") != VERSION:
            raise TaskFileError(target, f"$.version: this build reads version {VERSION}")
        if primitives is not None and PRESS not in primitives:
            raise TaskFileError(target, f"this robot cannot {PRESS}")
        try:
            for entry in document["tasks"]:
                task = QTask(entry["name"], examples=int(entry["examples"]))
                for n, rows in entry["tables"].items():
                    q = np.asarray(rows, dtype=float)
                    if q.shape != (2 ** int(n), int(n)) or not np.isfinite(q).all():
                        raise ValueError(f"the {n}-button table of {task.name!r} is not "
                                         f"{2 ** int(n)} x {n} finite values")
                    task.tables[int(n)] = q
                task.goals = {int(n): int(g) for n, g in entry["goals"].items()}
                self._tasks[task.name] = task
        except (KeyError, TypeError, ValueError) as error:
            raise TaskFileError(target, f"$.tasks: {error}") from error

    # -- helpers ----------------------------------------------------------------------------

    def _open_lesson(self, what: str) -> _Lesson:
        if self._lesson is None:
            raise TeachingError(f"cannot {what}: no task is being taught (start: 'Let's learn')")
        return self._lesson

    def _task(self, name: str) -> QTask:
        return self._tasks.setdefault(name, QTask(name))

    def _table(self, task: QTask, buttons: int) -> np.ndarray:
        if buttons not in task.tables:
            task.tables[buttons] = self._fresh(task, buttons)
        return task.tables[buttons]

    def _fresh(self, task: QTask, buttons: int) -> np.ndarray:
        if not (self.seeded and buttons == 3):
            return initial_table(buttons)
        two = task.tables.get(2)
        if two is None:  # trained afresh on the abstract model, as Table II does
            two = learn(initial_table(2), self._rng, self.alpha, self.gamma).q
        return seeded_table(two)

    def _settle(self, world: World, reward: bool) -> None:
        """Update the pending press with where it led (``reward``: the teacher said "Good!")."""
        pending, self._pending = self._pending, None
        if pending is None:
            return
        ids = buttons_of(world)
        if len(ids) != pending.buttons:
            return  # another table: the press led nowhere this table knows
        task = self._tasks[pending.task]
        after = state_of(world, ids)
        self._update(task.tables[pending.buttons], pending.state, pending.action, after, reward)
        if reward:
            task.goals[pending.buttons] = after

    def _update(self, q: np.ndarray, state: int, action: int, after: int,
                terminal: bool) -> None:
        reward, future = (1.0, 0.0) if terminal else (0.0, float(q[after].max()))
        q[state, action] += self.alpha * (reward + self.gamma * future - q[state, action])
