"""The root of leo's exceptions, and the one place that maps an error to the command's exit status.

Every error that reaches the `leo` command is a :class:`LeoError` (so a caller can catch
everything leo refuses in one clause); its class's ``exit_status`` says how the command exits:
2 for refused input (a bad argument, file or device, refused before anything runs), 1 for
anything else leo cannot do. ``control`` and ``learning`` have their own roots
(``ControlError``, ``LearningError``), which know nothing of the command.
"""

from __future__ import annotations

from typing import ClassVar

from learning.errors import TaskFileError

REFUSED_INPUT = 2
"""The exit status of a refused input."""
FAILED = 1
"""The exit status of another of leo's errors."""


class LeoError(Exception):
    """Base class of the errors raised by the leo package."""

    exit_status: ClassVar[int] = FAILED
    """How the `leo` command exits on this error (:func:`exit_status`)."""


class UsageError(LeoError):
    """Bad input from the user (an argument, a path): refused before anything runs (exit 2).

    The message names the argument or file and says why.
    """

    exit_status = REFUSED_INPUT


def exit_status(error: BaseException) -> int | None:
    """The `leo` command's exit status for ``error``: its class's ``exit_status`` for a
    :class:`LeoError`, 2 for a tasks file the learner refuses (``learning`` cannot derive from
    ``LeoError``), None for anything else (a bug: raised, not reported)."""
    if isinstance(error, LeoError):
        return error.exit_status
    return REFUSED_INPUT if isinstance(error, TaskFileError) else None
