"""The default learner: the paper's dialog with the whole end state of every example as evidence.

It keeps a task's examples and the teacher's answers as evidence
(:class:`~learning.tasks.evidence.EvidenceTask`), acts on the behaviour with the most posterior
mass in the current world, asks questions where its hypotheses disagree
(:mod:`learning.questions`), and takes what the teacher undid in a refinement as evidence
against doing it again there.
"""

from __future__ import annotations

from collections.abc import Sequence

from learning.hypotheses.expansion import Example
from learning.hypotheses.hypothesis import Hypothesis
from learning.learners.execution import Execution
from learning.learners.tutelage import Lesson, TutelageLearner
from learning.questions.answers import evidence, resolve_contradiction
from learning.questions.asking import propose
from learning.questions.question import CONTRADICTION_QUERY, Question, Reply
from learning.representation.world import World, features
from learning.tasks.evidence import EvidenceTask


class DefaultLearner(TutelageLearner):
    """The default learner: takes the whole end state of an example as evidence, falls back to
    the literal hypothesis, acts on the behaviour with the most posterior mass in the current
    world (that mass is its confidence), never lets a hypothesis that selects nothing here pass
    as done, notices contradictions, asks questions (:meth:`question`, :meth:`answer`), and
    takes what the teacher undid in a refinement as evidence."""

    name = "default"
    task_type = EvidenceTask
    asks = True

    def choose(self, name: str, world: World) -> tuple[Hypothesis, float]:
        """The likeliest member of the behaviour with the most posterior mass here, and that
        mass."""
        choice = self.task(name).choice(world)
        return choice.hypothesis, choice.confidence

    def execute(self, name: str, world: World) -> Execution:
        """"Do X": a strict execution (a hypothesis that selects nothing here is not done),
        each sub-task chosen in the world as it is when it starts."""
        hypothesis, confidence = self.choose(name, world)

        def subtask(sub: str) -> Hypothesis:
            return self.choose(sub, execution.world)[0]

        execution = Execution(
            name, hypothesis, confidence, world, subtask, self.max_attempts, strict=True
        )
        self._attempt = execution
        return execution

    def question(
        self, name: str, world: World, asked: Sequence[Question] = ()
    ) -> Question | None:
        """The question to ask about task ``name`` before acting in ``world`` (``asked``: the
        questions asked in this trial already, answered or not), or None: when the hypotheses
        that carry real mass agree here, past the cap, or when the question
        was answered before (in any trial) or asked in this one."""
        if not self.knows(name):
            return None
        return propose(self._tasks[name], world, [q.key for q in asked])

    def answer(self, question: Question, reply: Reply | None) -> dict:
        """The teacher's reply to a question (None: no answer came), taken as evidence and
        kept with the task, with the question (it is never asked again); returns the task's
        summary. "Only the red ones" is evidence about the colour, whatever the question."""
        task = self.task(question.task)
        if reply is None:
            return self.summary(question.task)
        if question.kind == CONTRADICTION_QUERY and reply.only is None:
            if reply.agree is not None:
                task.forget(resolve_contradiction(task, latest_holds=reply.agree))
        else:
            for item in evidence(question, reply):
                task.add_answer(item)
        task.note_asked(question.key)
        return self.summary(question.task)

    def _learn(self, name: str, example: Example) -> dict:
        self._tasks.setdefault(name, EvidenceTask(name)).add_example(example)
        return self.summary(name)

    def _steps(self, lesson: Lesson, end: World) -> tuple[list, list[tuple[str, str]]]:
        return _corrected(lesson, end) if lesson.refinement else (lesson.steps, [])


def _corrected(lesson: Lesson, end: World) -> tuple[list, list[tuple[str, str]]]:
    """A refinement's steps without the ones the teacher undid, and what was undone.

    An object Leo changed in its attempt that the teacher led back to how it was at the start
    ("Not quite", then "Press this" on the button Leo should have left alone) was undone: Leo's
    step on it and the teacher's step that undid it both leave the example, which keeps only
    what the task is (an attempt that did nothing right ends as an example in which nothing
    was done), and the pair (action, object id) is returned to count against every hypothesis
    that would do it again in that world."""
    steps, targets = list(lesson.steps), list(lesson.targets)
    changed_by_leo = lesson.attempt_end or lesson.start
    attempted = lesson.attempted
    undone: list[tuple[str, str]] = []
    for index in reversed(range(attempted)):
        target = targets[index]
        if target is None or target not in end or target not in lesson.start:
            continue
        started, left = features(lesson.start[target]), features(changed_by_leo[target])
        if started == left or features(end[target]) != started:
            continue
        led = next((i for i in range(attempted, len(steps))
                    if targets[i] == target and steps[i].action == steps[index].action), None)
        if led is None:
            continue
        undone.append((steps[index].action, target))
        for i in (led, index):
            del steps[i], targets[i]
        attempted -= 1
    return steps, list(dict.fromkeys(undone))
