"""Exceptions of the learning package; each message says what went wrong and what to do."""

from __future__ import annotations

from collections.abc import Iterable
from pathlib import Path


class LearningError(Exception):
    """Base class of every error raised by ``learning``."""


class TeachingError(LearningError):
    """A dialog step came out of order (e.g. an action recorded while nothing is taught)."""


class UnknownTaskError(LearningError):
    """A task was asked for by a name the learner has not been taught."""

    def __init__(self, name: str, known: Iterable[str]) -> None:
        self.name = name
        known = sorted(known)
        listing = ", ".join(repr(k) for k in known) if known else "none yet"
        super().__init__(f"unknown task {name!r}; known tasks: {listing}")


class ExecutionError(LearningError):
    """A task cannot be executed as represented (e.g. it contains itself as a sub-task)."""


class TaskFileError(LearningError):
    """A task file is corrupt, of another format or version, or cannot be written."""

    def __init__(self, path: Path | str, reason: str) -> None:
        self.path = Path(path)
        self.reason = reason
        super().__init__(f"{self.path}: {reason}")


class BoundsError(LearningError):
    """A document too large or nested too deep to read (see :mod:`learning.storage.bounds`)."""


class NotConvergedError(LearningError):
    """Q-learning did not reach an optimal greedy policy within its trial budget."""

    def __init__(self, buttons: int, trials: int, alpha: float, gamma: float) -> None:
        super().__init__(
            f"Q-learning on {buttons} buttons did not converge in {trials} trials "
            f"(alpha={alpha}, gamma={gamma}): the greedy policy sticks to a detour"
        )
