"""The learner protocol: the one thing the live session, the agent and the studies call.

A learner is taught through a dialog and acts in worlds of object beliefs (``{object id:
{feature: value}}``, :mod:`learning.representation.world`); the robot carries out the primitive
actions it hands out. Any class with these attributes and methods is a :class:`Learner` (a
structural ``typing.Protocol``: no base class to inherit). The paper's learner
(:mod:`learning.learners.paper`), the default learner (:mod:`learning.learners.default`) and the
Q-learner (:mod:`learning.qlearning.qlearner`) are three; a user's own is named
``module:factory`` on the command line and in study files.

Capabilities. A learner says what it can do, and the front ends adapt:

- ``asks``: it may ask questions before acting (:meth:`Learner.question` returns one); one
  that cannot always returns None, and a study's ``questions = true`` reads as false for it.
- ``explains``: it holds hypotheses about a task (what it is for, :meth:`Learner.top`); one that
  cannot (a policy learner) shows no hypotheses on the web page, in ``leo chat``'s ``:tasks``
  or the report's ``top_hypotheses``.
- ``explores``: it acts by trial and error. "Do X" for a task it has never been taught is
  tried, and an attempt may pause after any action: while the teacher says nothing (a silent
  turn), the robot goes on with it; the teacher's "Good!" is its reward.
"""

from __future__ import annotations

from collections.abc import Collection, Mapping, Sequence
from pathlib import Path
from typing import Protocol, runtime_checkable

from learning.learners.execution import GiveUp
from learning.questions.question import Question, Reply
from learning.representation.action import Action
from learning.representation.world import World


@runtime_checkable
class Explanation(Protocol):
    """What a learner would do for a task: shown in the transcript, the report and front ends."""

    @property
    def executable(self) -> object:
        """How it is done, in a word or two (``str()`` of it is shown)."""
        ...

    def describe(self) -> dict:
        """JSON-able: at least ``"executable"`` and ``"goal"`` (a feature dict, a list of
        them, or empty for none)."""
        ...


@runtime_checkable
class Attempt(Protocol):
    """A learner's attempt at a task in a world, one primitive action at a time."""

    @property
    def hypothesis(self) -> Explanation:
        """What the attempt carries out."""
        ...

    @property
    def confidence(self) -> float:
        """The confidence the learner acts on, in [0, 1]."""
        ...

    @property
    def tentative(self) -> bool:
        """Whether the robot shows it is unsure (glances at the teacher before each action)."""
        ...

    @property
    def gave_up(self) -> Sequence[GiveUp]:
        """What could not be done (a ``target`` of None: nothing here is what it is about)."""
        ...

    def next(self, world: World) -> Action | None:
        """The next primitive for the world as it is now; None when done (or, for a learner
        that ``explores``, when it pauses for the teacher)."""
        ...


@runtime_checkable
class Learner(Protocol):
    """A task learner in the loop: taught through a dialog, acting in worlds, saved to a file.

    ``name`` is the learner's name in reports, study rows and the tasks file it writes.
    """

    name: str
    asks: bool
    explains: bool
    explores: bool

    # -- where the dialog stands ------------------------------------------------------------

    @property
    def tasks(self) -> Mapping[str, object]:
        """The learned tasks by name (the values are the learner's own)."""
        ...

    @property
    def teaching(self) -> str | None:
        """The task being taught or refined now, if any."""
        ...

    @property
    def refining(self) -> bool:
        """Whether the teacher is completing an attempt after "Not quite"."""
        ...

    @property
    def awaiting_feedback(self) -> bool:
        """Whether an attempt waits for "Good!" or "Not quite"."""
        ...

    # -- a lesson ---------------------------------------------------------------------------

    def begin(self, name: str, world: World) -> None:
        """"Let's learn X"."""
        ...

    def record_action(self, action: Action, before: World, after: World) -> None:
        """An action the teacher led the robot through, with the worlds around it."""
        ...

    def record_subtask(self, name: str) -> None:
        """A known task done as a step of the lesson."""
        ...

    def end(self, world: World, name: str | None = None) -> dict:
        """"X is done"; returns X's :meth:`summary`."""
        ...

    def abandon(self) -> list[str]:
        """Drop every open lesson (nothing of them is learned); their names, innermost first."""
        ...

    # -- knowledge, for the front ends ------------------------------------------------------

    def knows(self, name: str) -> bool:
        """Whether the task has been learned."""
        ...

    def examples(self, name: str) -> int:
        """How many examples (or rewarded attempts) the task was learned from."""
        ...

    def best(self, name: str) -> tuple[Explanation, float]:
        """The most probable explanation of the task and its posterior share."""
        ...

    def choose(self, name: str, world: World) -> tuple[Explanation, float]:
        """What the learner would do in ``world`` and the confidence it would act on."""
        ...

    def top(self, name: str, count: int) -> list[tuple[dict, float]]:
        """The ``count`` likeliest hypotheses (``describe()`` dicts) with their posteriors;
        empty for a learner that does not ``explain``."""
        ...

    def summary(self, name: str) -> dict:
        """The task for reports: ``{"best_hypothesis": dict, "confidence": float, ...}``."""
        ...

    # -- acting, questions and feedback -----------------------------------------------------

    def execute(self, name: str, world: World) -> Attempt:
        """"Do X": an attempt at X, starting in ``world``."""
        ...

    def question(self, name: str, world: World, asked: Sequence[Question] = ()) -> Question | None:
        """The question to ask before acting (``asked``: the questions asked in this trial
        already, answered or not), or None."""
        ...

    def answer(self, question: Question, reply: Reply | None) -> dict:
        """The teacher's reply to a question (None: none came); returns the task's summary."""
        ...

    def good(self, world: World | None = None) -> dict | None:
        """"Good!"; the task's summary, or None when there was nothing to confirm."""
        ...

    def not_quite(self, world: World | None = None) -> None:
        """"Not quite": the teacher leads the robot through the rest, then says "Good!"."""
        ...

    # -- persistence ------------------------------------------------------------------------

    def save(self, path: Path | str) -> object:
        """Save the learned tasks into ``path``; ``str()`` of the result says what was written.
        Raises a :class:`~learning.errors.LearningError` if it cannot."""
        ...

    def restore(self, path: Path | str, primitives: Collection[str] | None = None) -> None:
        """Learn the tasks saved in ``path`` (``primitives``: the robot's action names, if the
        file must use only those); raises a :class:`~learning.errors.TaskFileError` naming the
        file for one it refuses."""
        ...


CAPABILITIES = ("asks", "explains", "explores")
"""The capability flags every learner sets."""


def missing(candidate: object) -> list[str]:
    """The protocol's attributes and methods ``candidate`` lacks (empty: it is a Learner),
    with the capability flags that are not booleans."""
    absent = [name for name in _MEMBERS if not hasattr(candidate, name)]
    absent += [f"{flag} (not a bool)" for flag in CAPABILITIES
               if hasattr(candidate, flag) and not isinstance(getattr(candidate, flag), bool)]
    if hasattr(candidate, "name") and not isinstance(candidate.name, str):
        absent.append("name (not a str)")
    return absent


_MEMBERS = (
    "name", *CAPABILITIES, "tasks", "teaching", "refining", "awaiting_feedback", "begin",
    "record_action", "record_subtask", "end", "abandon", "knows", "examples", "best", "choose",
    "top", "summary", "execute", "question", "answer", "good", "not_quite", "save", "restore",
)
