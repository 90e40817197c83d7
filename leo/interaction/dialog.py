"""Kept for one release: the dialog moved to :mod:`leo.vocabulary.dialog`, the floor every room
of ``leo/`` shares; import it from there."""

from leo.vocabulary.dialog import (  # noqa: F401
    COLORS,
    LOCATIONS,
    TASK_NAME,
    Answer,
    BeginTask,
    CanYou,
    DialogAct,
    DoTask,
    EndTask,
    Good,
    Label,
    LookAt,
    NotQuite,
    ParseError,
    PointAt,
    Press,
    RecognitionError,
    Recognizer,
    Referent,
    Refrain,
    Request,
    UtteranceError,
    parse,
    phrase,
)
