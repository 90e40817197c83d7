"""A correction by pointing: "No, this one" after Leo acted, and what it says to the learner.

Leo did a task; the teacher says "No, this one" (or "Not that one, this one", "No, the red
one") pointing at another object, and nothing changes state. Like "Not quite", it opens a
refinement (the teacher may go on to lead). What it adds, for a learner that takes answers as
evidence (``asks``): each object Leo acted on that is not the one named is answered "no" to the
label query "Should I press it?" in the world Leo acted in
(:func:`~learning.questions.asking.label_query`, taken as evidence by
:func:`~learning.questions.answers.evidence`, as an undone press is), so that on that table Leo
never does it again. The paper's learner (section IV has no such correction) takes it as "Not
quite" alone. Said to Leo's "Should I press the green button?" before it acted, it is the
answer "no" (or "yes", pointing at that very button).

:class:`Correcting` is a mixin of :class:`~leo.interaction.agent.Agent`: its methods use the
agent's learner, perception, transcript and cues.
"""

from __future__ import annotations

from dataclasses import dataclass

from learning import Learner
from learning.questions.asking import label_query
from learning.questions.question import LABEL_QUERY, Question, Reply
from learning.representation.world import World
from leo.sim.perception import object_id
from leo.vocabulary.dialog import Answer, DialogAct, Instead


@dataclass(frozen=True)
class Attempt:
    """Leo's latest execution of a task by itself: the task, the world it started in, and the
    index of its first action in the agent's ``actions``."""

    task: str
    world: World
    first: int


def corrected(attempt: Attempt, done: list[tuple[str, str]], instead: str | None
              ) -> list[Question]:
    """The label queries "No, this one" answers "no": one per (action, object id) Leo did in
    the attempt (``done``) on an object other than ``instead`` (the one named; None: none could
    be resolved, so nothing is answered)."""
    if instead is None:
        return []
    pairs = dict.fromkeys(pair for pair in done if pair[1] != instead)
    return [label_query(attempt.task, action, target, attempt.world)
            for action, target in pairs if target in attempt.world]


def take(learner: Learner, questions: list[Question]) -> None:
    """The teacher's "no" to each of ``questions``, as evidence, for a learner that asks."""
    if learner.asks:
        for question in questions:
            learner.answer(question, Reply(agree=False))


def as_answer(question: Question, instead: str | None) -> Answer | None:
    """ "No, this one" said to a label query: "no", unless the object named is the one asked
    about ("yes"); None to any other question, or when nothing could be resolved."""
    if question.kind != LABEL_QUERY or instead is None:
        return None
    return Answer(agree=instead == question.target)


class Correcting:
    """ "No, this one" (mixed into :class:`~leo.interaction.agent.Agent`)."""

    _attempt: Attempt | None = None
    """Leo's latest execution by itself in this trial, which "No, this one" corrects."""

    def _named(self, act: Instead) -> str | None:
        """The object id of the button "this one" names (pointed at, or by its words)."""
        button = self._resolve(act.referent)
        return object_id(button) if button is not None else None

    def _as_answer(self, act: DialogAct, question: Question | None) -> DialogAct:
        """The act, or its answer to ``question`` if it is "No, this one" to a label query."""
        if question is None or not isinstance(act, Instead):
            return act
        return as_answer(question, self._named(act)) or act

    def _instead(self, act: Instead) -> None:
        """ "Not quite", and what Leo did to any other object in its attempt is answered
        "no"."""
        correcting = self.learner.awaiting_feedback or self.learner.refining
        named = self._named(act)
        self._not_quite()
        if named is None:
            self.say(f"I don't see {act.referent.describe()}.")
        elif correcting and self._attempt is not None:
            done = [(a.action, object_id(a.button)) for a in self.actions[self._attempt.first:]
                    if not a.led]
            questions = corrected(self._attempt, done, named)
            take(self.learner, questions)
            if questions and self.learner.asks:
                self.note("not " + ", ".join(q.text.removeprefix("Should I ").rstrip("?")
                                             for q in questions))
