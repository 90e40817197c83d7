"""The tutelage dialog both task learners share: lessons, execution and feedback, the tasks file.

Teaching is a stack of lessons. "Let's learn X" opens one (inside another it becomes a sub-task
of it); the actions and sub-tasks the teacher leads the robot through are recorded into it; "X
is done" closes it into an example of X, which the learner learns (:meth:`TutelageLearner._learn`:
the paper's learner expands it into hypotheses merged by coverage, :mod:`learning.learners.paper`;
the default one keeps it as evidence, :mod:`learning.learners.default`). "Do X" executes the
chosen hypothesis; "Good!" turns the attempt into a new example (paper, IV-D: every completed
execution is expanded like a taught one), "Not quite" reopens the attempt as a lesson for the
teacher to complete (refinement), closed again by "Good!".
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Collection, Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import ClassVar

from learning.errors import TaskFileError, TeachingError, UnknownTaskError
from learning.hypotheses.expansion import Example
from learning.hypotheses.hypothesis import Hypothesis
from learning.hypotheses.space import LabelEvidence
from learning.learners.execution import MAX_ATTEMPTS, Execution
from learning.questions.question import Question, Reply
from learning.representation.action import Action
from learning.representation.executable import PrimitiveStep, SubtaskStep, primitive_step
from learning.representation.world import World, features, snapshot
from learning.storage import atomic, codec, persistence
from learning.tasks.evidence import EvidenceTask
from learning.tasks.task import Task

MAX_NESTING = 64
"""How deep lessons may nest ("Let's learn X" inside the lesson of Y, ...), and how deep a
summary lists sub-tasks within sub-tasks."""


@dataclass
class Lesson:
    """A task being taught (or refined): where it started, what was done (and on which object
    id), the latest world; for a refinement, how many of the steps were Leo's own attempt and
    the world that attempt left."""

    name: str
    start: World
    steps: list[PrimitiveStep | SubtaskStep]
    world: World
    refinement: bool = False
    targets: list[str | None] = field(default_factory=list)
    attempted: int = 0
    attempt_end: World | None = None


class TutelageLearner(ABC):
    """Learns tasks from a teacher's dialog and executes them on request: the dialog (lessons,
    refinement, feedback), the reports and the tasks file, shared by the paper's learner and
    the default one, which differ in how an example is learned (:meth:`_learn`, :meth:`_steps`),
    what is chosen in a world (:meth:`choose`), how it is executed (:meth:`execute`) and
    whether it asks (:meth:`question`, :meth:`answer`). Both follow
    :class:`~learning.learners.protocol.Learner`.
    """

    name: ClassVar[str]
    """The learner's name in reports, study rows and the tasks file."""
    task_type: ClassVar[type[Task] | type[EvidenceTask]]
    """The kind of task it learns (and refuses to load the other kind)."""
    asks: ClassVar[bool]
    explains = True
    explores = False

    def __init__(
        self, tasks: Iterable[Task | EvidenceTask] = (), max_attempts: int = MAX_ATTEMPTS
    ) -> None:
        self._tasks: dict[str, Task | EvidenceTask] = {task.name: task for task in tasks}
        for task in self._tasks.values():
            if not isinstance(task, self.task_type):
                raise TeachingError(f"task {task.name!r} was learned by the {_learned(task)} "
                                    f"learner; this one is the {self.name} learner")
        self._lessons: list[Lesson] = []
        self._attempt: Execution | None = None
        self.max_attempts = max_attempts
        self._base_path: Path | None = None
        self._base: dict[str, Task | EvidenceTask] = {}

    @property
    def tasks(self) -> Mapping[str, Task]:
        """The learned tasks by name (read-only)."""
        return MappingProxyType(self._tasks)

    @property
    def teaching(self) -> str | None:
        """The name of the task being taught or refined right now, if any."""
        return self._lessons[-1].name if self._lessons else None

    @property
    def refining(self) -> bool:
        """Whether the teacher is completing an attempt after "Not quite"."""
        return bool(self._lessons) and self._lessons[-1].refinement

    @property
    def awaiting_feedback(self) -> bool:
        """Whether an execution waits for "Good!" or "Not quite"."""
        return self._attempt is not None

    # -- teaching -------------------------------------------------------------------------

    def begin(self, name: str, world: World) -> None:
        """"Let's learn X": open a lesson; for a known X what follows is a new example of it."""
        if len(name) > codec.MAX_NAME:  # a task file could not hold it
            raise TeachingError(f"a task's name has at most {codec.MAX_NAME} characters, "
                                f"not {len(name)}")
        if any(lesson.name == name for lesson in self._lessons):
            raise TeachingError(f"already teaching {name!r}; a task cannot contain itself")
        if len(self._lessons) >= MAX_NESTING:
            raise TeachingError(f"cannot begin {name!r}: lessons nest at most {MAX_NESTING} "
                                "deep; finish one first ('X is done')")
        self._attempt = None
        start = snapshot(world)
        self._lessons.append(Lesson(name, start, [], start))

    def abandon(self) -> list[str]:
        """Drop every open lesson (a trial or session ends with "Let's learn X" never closed by
        "X is done", or a refinement never confirmed): nothing of them is learned. Returns the
        names dropped, innermost first, for the caller to say so."""
        dropped = [lesson.name for lesson in reversed(self._lessons)]
        self._lessons.clear()
        return dropped

    def record_action(self, action: Action, before: World, after: World) -> None:
        """An action the teacher led the robot through, with the worlds before and after it."""
        lesson = self._open_lesson(f"record {action.name}")
        lesson.steps.append(primitive_step(action, before, after))
        lesson.targets.append(action.target)
        lesson.world = snapshot(after)

    def record_subtask(self, name: str) -> None:
        """A known task done as a step of the lesson ("Do buttons-on" while teaching)."""
        lesson = self._open_lesson(f"record sub-task {name!r}")
        self.task(name)
        if any(open_lesson.name == name for open_lesson in self._lessons):
            raise TeachingError(f"{name!r} is being taught; it cannot be its own sub-task")
        lesson.steps.append(SubtaskStep(name))
        lesson.targets.append(None)
        self._attempt = None

    def end(self, world: World, name: str | None = None) -> dict:
        """"X is done": close the innermost lesson into an example of X; returns X's summary."""
        lesson = self._open_lesson("end a task")
        if name is not None and name != lesson.name:
            raise TeachingError(f"{name!r} is done, but the task being taught is {lesson.name!r}")
        self._lessons.pop()
        end = snapshot(world)
        steps, undone = self._steps(lesson, end)
        summary = self._learn(lesson.name, Example(lesson.start, end, tuple(steps)))
        task = self._tasks[lesson.name]
        if undone:
            for action, target in undone:
                task.add_answer(_undone(action, target, lesson.start))
            summary = self.summary(lesson.name)
        if self._lessons:
            self._lessons[-1].steps.append(SubtaskStep(lesson.name))
            self._lessons[-1].targets.append(None)
            self._lessons[-1].world = end
        return summary

    # -- knowledge ------------------------------------------------------------------------

    def knows(self, name: str) -> bool:
        """Whether a task of this name has been learned."""
        return name in self._tasks

    def task(self, name: str) -> Task | EvidenceTask:
        """The learned task of this name."""
        if name not in self._tasks:
            raise UnknownTaskError(name, self._tasks)
        return self._tasks[name]

    def examples(self, name: str) -> int:
        """How many examples taught or confirmed the task."""
        return self.task(name).examples

    def top(self, name: str, count: int) -> list[tuple[dict, float]]:
        """The ``count`` likeliest hypotheses of a task (described) with their posteriors."""
        ranked = sorted(self.task(name).posterior().items(), key=lambda item: -item[1])
        return [(hypothesis.describe(), p) for hypothesis, p in ranked[:count]]

    def best(self, name: str) -> tuple[Hypothesis, float]:
        """The best hypothesis of a task and its confidence (posterior share)."""
        return self.task(name).best()

    @abstractmethod
    def choose(self, name: str, world: World) -> tuple[Hypothesis, float]:
        """The hypothesis to execute in ``world`` and the confidence Leo acts on."""
        ...

    def summary(self, name: str) -> dict:
        """A task for reports, with its sub-tasks' best hypotheses nested under
        ``best_hypothesis["subtasks"]``."""
        summary = self.task(name).summary()
        summary["best_hypothesis"]["subtasks"] = self._subtasks(name)
        return summary

    def _subtasks(self, name: str) -> list[dict]:
        """The nested sub-task summaries, built with a stack (no recursion, any depth); a task
        inside itself is listed without its sub-tasks again, and levels deeper than
        ``MAX_NESTING`` are cut, marked ``"truncated": True``."""
        found: list[dict] = []
        stack = [(name, (name,), found)]
        while stack:
            task, lineage, into = stack.pop()
            for sub in self.best(task)[0].subtasks:
                hypothesis, confidence = self.best(sub)
                entry = {"name": sub, **hypothesis.describe(), "confidence": confidence,
                         "subtasks": []}
                into.append(entry)
                if len(lineage) >= MAX_NESTING:
                    entry["truncated"] = True
                elif sub not in lineage:
                    stack.append((sub, (*lineage, sub), entry["subtasks"]))
        return found

    # -- execution and feedback -----------------------------------------------------------

    @abstractmethod
    def execute(self, name: str, world: World) -> Execution:
        """"Do X": an execution of X's chosen hypothesis, starting in ``world``."""
        ...

    def question(
        self, name: str, world: World, asked: Sequence[Question] = ()
    ) -> Question | None:
        """The question to ask about task ``name`` before acting in ``world``, or None."""
        return None

    def answer(self, question: Question, reply: Reply | None) -> dict:
        """The teacher's reply to a question (None: no answer came); returns the summary."""
        raise TeachingError(f"the {self.name} learner asks no questions")

    def good(self, world: World | None = None) -> dict | None:
        """"Good!": close a refinement, or turn the attempt into a new example.

        Returns the task's summary, or None when there was nothing to confirm. An attempt that
        did nothing (its goal already held) is confirmed without becoming an example.
        """
        if self.refining:
            return self.end_refinement(world)
        if self._lessons or self._attempt is None:
            return None
        attempt, self._attempt = self._attempt, None
        if world is not None:
            attempt.observe(world)
        if not attempt.steps:
            return self.summary(attempt.task)
        return self._learn(attempt.task, attempt.example())

    def not_quite(self, world: World | None = None) -> None:
        """"Not quite": the teacher will now lead the robot through the rest of the attempt."""
        if self._attempt is None or self._lessons:
            raise TeachingError("'Not quite' needs an execution awaiting feedback; none is")
        attempt, self._attempt = self._attempt, None
        if world is not None:
            attempt.observe(world)
        self._lessons.append(Lesson(
            attempt.task, attempt.start, list(attempt.steps), attempt.world, True,
            list(attempt.targets), len(attempt.steps), attempt.world,
        ))

    def end_refinement(self, world: World | None = None) -> dict:
        """Close a refinement: the whole attempt, start to ``world`` (default: the latest world
        seen), becomes a new example."""
        if not self.refining:
            raise TeachingError("no refinement is open; it starts with 'Not quite'")
        return self.end(world if world is not None else self._lessons[-1].world)

    # -- persistence ----------------------------------------------------------------------

    def save(self, path: Path | str) -> persistence.SaveResult:
        """Save the learned tasks into the JSON file at ``path``, safely if others share it.

        Locks the file (a ``.NAME.lock`` beside it), re-reads it, merges by task name (tasks
        another writer saved meanwhile are kept; for a task both changed, the examples this
        learner added since it loaded or last saved the file are added to the file's) and
        writes it atomically; this learner then knows the merged tasks. Call it as often as
        you like (after each lesson, at the end of a session). Returns what was written and
        merged (``str(result)`` says it in a line); raises ``TaskFileError`` if the file cannot
        be locked, read back or written.
        """
        target = atomic.resolve(path)
        base = self._base if target == self._base_path else {}
        merged, result = persistence.save_tasks(self._tasks.values(), target, base,
                                                learner=self.name)
        self._tasks = {task.name: task for task in merged if isinstance(task, self.task_type)}
        self._remember(target)
        return result

    @classmethod
    def load(
        cls,
        path: Path | str,
        max_attempts: int = MAX_ATTEMPTS,
        primitives: Collection[str] | None = None,
    ) -> TutelageLearner:
        """A learner knowing the tasks saved in ``path`` (see :meth:`restore`)."""
        learner = cls(max_attempts=max_attempts)
        learner.restore(path, primitives)
        return learner

    def restore(self, path: Path | str, primitives: Collection[str] | None = None) -> None:
        """Learn the tasks saved in ``path``, validated completely (``primitives``: the
        robot's action names, if the file must use only those), learned by a learner of this
        class; a later ``save`` to the same file merges with what others saved meanwhile."""
        target = atomic.resolve(path)
        self._take(target, persistence.read_tasks(target, primitives))

    def claim(self, path: Path | str, primitives: Collection[str] | None = None) -> None:
        """As :meth:`restore` before a run that will save into ``path``, and a file that does
        not exist yet is created empty as this learner's: another learner's run that starts on
        it before this one saves is then refused at its start, not after it ran."""
        target = atomic.resolve(path)
        self._take(target, persistence.claim_tasks(target, self.name, primitives))

    def _take(self, target: Path, file: persistence.TaskFile) -> None:
        """Learn the tasks of a file read from ``target``, if this learner wrote them."""
        for task in file.tasks:
            if not isinstance(task, self.task_type):
                raise TaskFileError(
                    target, f"task {task.name!r} was learned by the {_learned(task)} learner, "
                    f"not the {self.name} one (use the same --learner)"
                )
        if file.learner not in (None, self.name):
            raise TaskFileError(
                target, f"$.learner: the file is the {file.learner} learner's (no tasks yet: "
                f"a {file.learner}-learner session may be teaching into it), not the "
                f"{self.name} one's (use --learner {file.learner}, or another file)")
        self._tasks.update((task.name, task) for task in file.tasks)
        self._remember(target)

    def _remember(self, path: Path) -> None:
        """Keep a copy of the tasks as they are in the file at ``path`` now (the merge base)."""
        self._base_path = path
        self._base = {name: _copy(task) for name, task in self._tasks.items()}

    # -- helpers --------------------------------------------------------------------------

    def _open_lesson(self, what: str) -> Lesson:
        if not self._lessons:
            raise TeachingError(f"cannot {what}: no task is being taught (start: 'Let's learn')")
        return self._lessons[-1]

    @abstractmethod
    def _learn(self, name: str, example: Example) -> dict:
        """Learn an example of task ``name``; returns its summary."""
        ...

    def _steps(self, lesson: Lesson, end: World) -> tuple[list, list[tuple[str, str]]]:
        """The steps of a closed lesson's example, and the (action, object id) pairs the
        teacher undid in a refinement (evidence against doing them again there)."""
        return lesson.steps, []


def _learned(task: Task | EvidenceTask) -> str:
    """The name of the learner that learned a task."""
    return "paper" if isinstance(task, Task) else "default"


def _undone(action: str, target: str, world: World) -> LabelEvidence:
    """What undoing Leo's ``action`` on ``target`` says: in ``world`` it is not one to act on."""
    frozen = tuple((i, features(b)) for i, b in world.items())
    return LabelEvidence(action, features(world[target]), frozen, target, pending=False)


def _copy(task: Task | EvidenceTask) -> Task | EvidenceTask:
    """A copy of a task that later learning does not change."""
    if isinstance(task, EvidenceTask):
        return EvidenceTask(task.name, list(task.history), list(task.answers), list(task.asked))
    return Task(task.name, task.examples, task.coverage)
