"""The two tutelage learners by name (``mode="default"`` or ``"paper"``): :class:`TaskLearner`,
as scripts written before the learners were two classes call them."""

from __future__ import annotations

from collections.abc import Collection, Iterable
from pathlib import Path

from learning.learners.default import DefaultLearner
from learning.learners.execution import MAX_ATTEMPTS
from learning.learners.paper import PaperLearner
from learning.learners.tutelage import TutelageLearner
from learning.tasks.evidence import EvidenceTask
from learning.tasks.task import Task

LEARNERS: dict[str, type[TutelageLearner]] = {"default": DefaultLearner, "paper": PaperLearner}
"""The two tutelage learners by name."""
MODES = tuple(LEARNERS)


class TaskLearner:
    """The tutelage learners by name, as scripts written before the two classes call them:
    ``TaskLearner()`` is a :class:`DefaultLearner`, ``TaskLearner(mode="paper")`` a
    :class:`PaperLearner`, and ``TaskLearner.load(path, mode=...)`` loads into one."""

    def __new__(cls, tasks: Iterable[Task | EvidenceTask] = (),
                max_attempts: int = MAX_ATTEMPTS, mode: str = "default") -> TutelageLearner:
        return _learner_class(mode)(tasks, max_attempts)

    @staticmethod
    def load(path: Path | str, max_attempts: int = MAX_ATTEMPTS,
             primitives: Collection[str] | None = None,
             mode: str = "default") -> TutelageLearner:
        return _learner_class(mode).load(path, max_attempts, primitives)


def _learner_class(mode: str) -> type[TutelageLearner]:
    if mode not in LEARNERS:
        raise ValueError(f"mode must be one of {', '.join(MODES)}, got {mode!r}")
    return LEARNERS[mode]
