"""A question the default learner asks about a task, and the teacher's reply to it.

Four kinds: a label query, "Should I press the green
button (too)?"; a feature query, "Does the colour matter?"; a demonstration query, "Can you
show me?"; and after two examples that no hypothesis explains together, "Should I forget the
earlier example?". A question is known by what it asks (:func:`question_key`: its kind, task,
object and feature, not how many examples there were): once answered it is never asked again
(the task keeps it, in the tasks file too). Which question to ask is
:mod:`~learning.questions.asking`'s; what a reply says, :mod:`~learning.questions.answers`'.
"""

from __future__ import annotations

from dataclasses import dataclass

from learning.representation.world import FeatureValue

LABEL_QUERY = "label"
FEATURE_QUERY = "feature"
DEMONSTRATION_QUERY = "demonstration"
CONTRADICTION_QUERY = "contradiction"


@dataclass(frozen=True)
class Question:
    """One question about a task: its kind, its words, and what it is about.

    ``action`` and ``target`` (an object id of the world it was asked in) for a label query,
    ``feature`` (a feature name) for a feature query; ``world`` is the world it was asked in
    (for a contradiction: the end of the latest example); ``key`` is its :func:`question_key`.
    """

    task: str
    kind: str
    text: str
    key: tuple
    action: str | None = None
    target: str | None = None
    feature: str | None = None
    world: tuple = ()
    too: bool = False
    """A label query about an object beyond what the robot plans to act on ("... too?")."""

    def worded(self, acted: bool) -> str:
        """The words to ask with: "too" only once the robot has acted in this world (before
        anything was done, "Should I press the green button?")."""
        return self.text if acted or not self.too else self.text.removesuffix(" too?") + "?"

    @property
    def subject(self) -> dict[str, FeatureValue] | None:
        """The features of the object a label query is about."""
        return dict(dict(self.world)[self.target]) if self.target is not None else None


@dataclass(frozen=True)
class Reply:
    """The teacher's answer, as the dialog read it: yes or no (``agree``), and/or that a feature
    matters or not (``feature``, ``matters``), and/or "only the <value> ones" (``only``)."""

    agree: bool | None = None
    feature: str | None = None
    matters: bool | None = None
    only: tuple[str, FeatureValue] | None = None


def question_key(
    kind: str, task: str, subject: object = None, feature: str | None = None
) -> tuple:
    """What makes two questions the same question: its kind, task, object (for a label query:
    the action and the features that set the object apart) and feature."""
    return (kind, task, subject, feature)
