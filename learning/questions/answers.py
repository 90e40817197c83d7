"""What the teacher's answer to a question says about a task's hypotheses.

An answer becomes evidence in one place, :func:`evidence`, whoever gave it (the teacher in
``leo chat``, a scenario's scripted ``answers``, the automatic teacher): "only the red ones" says
that the colour matters and is red, whatever the question was; to a label query it is a yes
for a red object and a no for any other, to "Does the place matter?" also a no. The answer to
"Should I forget the earlier example?" says which examples to keep
(:func:`resolve_contradiction`).
"""

from __future__ import annotations

from learning.hypotheses.space import FeatureEvidence, LabelEvidence
from learning.questions.question import FEATURE_QUERY, LABEL_QUERY, Question, Reply
from learning.tasks.evidence import EvidenceTask


def evidence(question: Question, reply: Reply) -> list[LabelEvidence | FeatureEvidence]:
    """What an answer to a question says about the task's hypotheses: the one mapping from a
    teacher's answer to evidence. "Only the <value> ones" (``only``) is "the feature matters and
    its value is <value>" to any question, and decides a label query by the object's own value
    (a "no" before it is the teacher's "not like that", not "the feature does not matter");
    asked whether another feature matters, it also says that one does not."""
    if reply.only is not None:
        name, value = reply.only
        found: list[LabelEvidence | FeatureEvidence] = [FeatureEvidence(name, True, value)]
        if question.kind == LABEL_QUERY:
            found.append(_label(question, (question.subject or {}).get(name) == value))
        if question.kind == FEATURE_QUERY and question.feature != name:
            found.append(FeatureEvidence(question.feature, False))  # "just the red ones"
        return found
    found = []
    if question.kind == LABEL_QUERY and reply.agree is not None:
        found.append(_label(question, reply.agree))
    if question.kind == FEATURE_QUERY and reply.agree is not None and reply.feature is None:
        found.append(FeatureEvidence(question.feature, reply.agree))
    if reply.feature is not None and reply.matters is not None:
        found.append(FeatureEvidence(reply.feature, reply.matters))
    return found


def _label(question: Question, pending: bool) -> LabelEvidence:
    """A label query's answer: whether its object is one to act on, in the world asked in."""
    subject = dict(question.world)[question.target]
    return LabelEvidence(question.action, subject, question.world, question.target, pending)


def resolve_contradiction(task: EvidenceTask, latest_holds: bool) -> list[int]:
    """The examples to keep after "Should I forget the earlier example?": yes (the latest
    holds) keeps it and the earlier ones it can be explained together with; no drops it."""
    last = task.examples - 1
    if not latest_holds:
        return list(range(last))
    keep = []
    for index, example in enumerate(task.history[:last]):
        pair = EvidenceTask(task.name, [example, task.history[last]])
        if not pair.contradiction:
            keep.append(index)
    return [*keep, last]
