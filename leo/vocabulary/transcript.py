"""The transcript: one :class:`Event` per thing said or done, typed so no consumer parses text.

``who`` and ``kind`` are string enums whose values are what reports and transcripts have always
written ("leo", "cue", ...); the structured fields say what the text says in words: the button
of an action, the dialog act of the teacher's words, the hypothesis Leo executes.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from enum import StrEnum
from typing import Any

from leo.vocabulary.dialog import DialogAct


class Who(StrEnum):
    """Who an event is of."""

    LEO = "leo"
    TEACHER = "teacher"
    SYSTEM = "system"


CUES = (
    "looks at object",
    "subtle nod",
    "perks ears",
    "glances to teacher",
    "perks ears, leans forward",
    "nods",
    "shakes head",
    "performs",
    "makes eye contact",
    "breaks eye contact",
    "hand to ear",
)
"""Leo's cue vocabulary in the transcript, one per kind of expression of Table I."""


class Kind(StrEnum):
    """What kind of event it is."""

    CUE = "cue"
    """One of Table I's social cues (shown in brackets)."""
    SPEECH = "speech"
    NOTE = "note"
    """Leo's aside: what it perceives or decides, not said aloud."""
    DETAIL = "detail"
    """How Leo moved (another way to a cue, a motion it could not make): for whoever debugs it;
    a person's front end shows it only when asked."""
    QUESTION = "question"
    ACTION = "action"
    """A primitive Leo performs on a button (``action``, ``button``)."""
    TRIAL = "trial"
    WARNING = "warning"
    RESULT = "result"


@dataclass(frozen=True)
class HypothesisSummary:
    """A task hypothesis as the learner describes it (``Hypothesis.describe()``), typed: its
    executable and its goal beliefs with their expectations, one pair per goal belief."""

    executable: str
    goal: tuple[Mapping[str, str], ...]
    expectation: tuple[Mapping[str, str], ...]

    @classmethod
    def of(cls, described: Mapping[str, Any]) -> HypothesisSummary:
        """The summary of a described hypothesis (a report's, a tasks file's or the learner's)."""
        return cls(
            executable=str(described.get("executable")),
            goal=_beliefs(described.get("goal")),
            expectation=_beliefs(described.get("expectation")),
        )

    def goal_words(self) -> str:
        """The goal in words: its goal beliefs' features, or "{just do it}"."""
        shown = ["{" + ", ".join(f"{k}={v}" for k, v in sorted(b.items())) + "}"
                 for b in self.goal if b]
        return " and ".join(shown) or "{just do it}"


def _beliefs(value: Any) -> tuple[Mapping[str, str], ...]:
    """One goal belief (a dict) or several (a list of dicts) as a tuple; none as ``({},)``."""
    value = value or {}
    return tuple(value) if isinstance(value, list) else (value,)


@dataclass(frozen=True)
class Event:
    """One line of the transcript: who did what, when (sim time)."""

    time: float
    who: Who
    kind: Kind
    text: str
    button: int | None = None
    """The button an action was on."""
    action: str | None = None
    """The primitive of an action ("press", "look" or "point")."""
    act: DialogAct | None = None
    """For the teacher's words: their dialog act (None: in no phrase family)."""
    hypothesis: HypothesisSummary | None = field(default=None, hash=False)
    """For Leo's note that it executes a task: the hypothesis it acts on (its goal beliefs are
    dicts, so it takes no part in the event's hash)."""

    def __post_init__(self) -> None:
        object.__setattr__(self, "who", Who(self.who))
        object.__setattr__(self, "kind", Kind(self.kind))

    def __str__(self) -> str:
        shown = f"[{self.text}]" if self.kind is Kind.CUE else self.text
        return f"{self.time:7.2f} s  {self.who:<7}  {shown}"


def printable(text: str, keep: str = "") -> str:
    """``text`` as a terminal may show it: every character that is not printable (an escape
    sequence's ESC, the bell, a carriage return, a line break unless it is in ``keep``, a
    bidirectional override) written as a repr writes it (``\\x1b``), as notes quote the words.
    Words from a lesson file or a client then cannot retitle, clear or rewrite the terminal."""
    if text.isprintable():
        return text
    return "".join(c if c.isprintable() or c in keep else repr(c)[1:-1] for c in text)
