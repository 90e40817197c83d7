"""The paper's learner: section IV as written.

Every example is expanded into the hypotheses it supports
(:func:`~learning.hypotheses.expansion.expand`) and merged into the task by coverage
(:class:`~learning.tasks.task.Task`); the best hypothesis and its posterior share are chosen
whatever the world, and it asks nothing.
"""

from __future__ import annotations

from learning.hypotheses.expansion import Example, expand
from learning.hypotheses.hypothesis import Hypothesis
from learning.learners.execution import Execution
from learning.learners.tutelage import TutelageLearner
from learning.representation.world import World
from learning.tasks.task import Task


class PaperLearner(TutelageLearner):
    """Section IV as written: coverage of the changed objects, the posterior share as the
    confidence, no questions."""

    name = "paper"
    task_type = Task
    asks = False

    def choose(self, name: str, world: World) -> tuple[Hypothesis, float]:
        """The best hypothesis and its posterior share, whatever the world."""
        return self.task(name).best()

    def execute(self, name: str, world: World) -> Execution:
        """"Do X": the best hypothesis, its sub-tasks' best hypotheses."""
        hypothesis, confidence = self.choose(name, world)
        self._attempt = Execution(
            name, hypothesis, confidence, world, lambda sub: self.best(sub)[0],
            self.max_attempts,
        )
        return self._attempt

    def _learn(self, name: str, example: Example) -> dict:
        self._tasks.setdefault(name, Task(name)).add_example(expand(example))
        return self.summary(name)


