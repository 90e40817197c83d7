"""Answering Leo's questions from a ground-truth goal, as a teacher who knows the task would.

The answer is a dialog act; a teacher says it in the dialog's canonical words
(``dialog.phrase``), so what it says is always something Leo parses back to the same act.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from learning.questions.question import CONTRADICTION_QUERY, FEATURE_QUERY, LABEL_QUERY, Question
from leo.vocabulary.dialog import Answer
from leo.vocabulary.goal import GoalSpec


def goal_answer(
    goal: GoalSpec, question: Question, beliefs: Sequence[Mapping[str, str]]
) -> Answer | None:
    """The ground truth's answer to one of Leo's questions, or None where it cannot say.

    "Should I press X?": yes if X is one the goal is about and not yet in its state, no if it
    is one but already there, else no, naming the colour the goal is about if it names one
    ("No, only the red ones"); "Does the colour matter?": whether the goal names a colour;
    "Should I forget the earlier example?": yes if the latest example ended as the goal wants,
    no if it did not, nothing if the goal selects nothing there (an empty selection is not
    "achieved" for answering); "Can you show me?": yes (the teacher then leads).
    """
    if question.kind == LABEL_QUERY:
        subject = question.subject
        if goal.matches(subject):
            return Answer(agree=subject.get("state") != goal.state)
        if "color" in goal.where:
            return Answer(agree=False, only=("color", goal.where["color"]))
        return Answer(agree=False)
    if question.kind == FEATURE_QUERY:
        return feature_answer(question.feature, question.feature in goal.where)
    if question.kind == CONTRADICTION_QUERY:
        end = [dict(features) for _, features in question.world]
        return Answer(agree=goal.achieved(end)) if goal.selects(end) else None
    return Answer(agree=True)


def feature_answer(feature: str, matters: bool) -> Answer:
    """ "Yes, the colour matters" or "No, the colour doesn't matter"."""
    return Answer(agree=matters, feature=feature, matters=matters)
