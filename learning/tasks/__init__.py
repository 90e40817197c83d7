"""A learned task: what a learner keeps under a task's name.

The paper's :class:`~learning.tasks.task.Task` (hypotheses with coverage counts) and the
default learner's :class:`~learning.tasks.evidence.EvidenceTask` (examples and answers as
evidence, its hypotheses summed from them).
"""
