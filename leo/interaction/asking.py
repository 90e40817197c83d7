"""Leo's questions: asking one, waiting for the answer, and taking it (or its absence).

A mixin of :class:`~leo.interaction.agent.Agent`: the methods use the agent's learner, body,
transcript and cues. A question is asked before Leo acts; the teacher's next utterance answers
it, or nobody does and Leo acts on its best guess after ``QUESTION_WAIT``.
"""

from __future__ import annotations

from dataclasses import dataclass

from control import gestures as g
from learning.questions.question import CONTRADICTION_QUERY, Question, Reply
from leo.vocabulary.dialog import Answer
from leo.vocabulary.transcript import Event, Kind, Who

QUESTION_WAIT = 2.0
"""How long Leo waits for an answer to its question before acting on its best guess (s)."""


@dataclass(frozen=True)
class Pending:
    """A question Leo waits on: about which task, whether Leo acts once it is answered, and
    the words it asked ("too" only after Leo pressed something this trial)."""

    task: str
    question: Question
    then_execute: bool
    text: str


class Asking:
    """The agent's questions (mixed into :class:`~leo.interaction.agent.Agent`)."""

    @property
    def question(self) -> Question | None:
        """The question Leo is waiting on (the teacher's next utterance is its answer)."""
        return self._pending.question if self._pending is not None else None

    @property
    def question_text(self) -> str | None:
        """The words of the question Leo is waiting on, as asked."""
        return self._pending.text if self._pending is not None else None

    def silence(self) -> None:
        """The teacher says nothing: Leo acts on its best guess, or (if it explores) goes on."""
        pending, self._pending = self._pending, None
        if pending is None:
            if self.learner.explores and self.feedback_pending and self._attempted is not None:
                self._relax()  # back from the lean that solicited feedback: no reward yet
                self._do_task(self._attempted, ask=False)
            return
        self._body.wait(QUESTION_WAIT)
        self.learner.answer(pending.question, None)
        self.note("no answer: acting on my best guess" if pending.then_execute else "no answer")
        if pending.then_execute:
            self._do_task(pending.task, ask=False)

    def _ask(self, task: str, question: Question, then_execute: bool) -> None:
        """Ask the teacher, then wait for the answer looking at them, ears perked."""
        text = question.worded(acted=any(a.action == "press" for a in self.actions))
        self._log(Event(self._body.time, Who.LEO, Kind.QUESTION, text))
        self.questions.append({"text": text, "answer": None})
        self._asked.append(question)
        self.make_eye_contact()
        self.cue("perks ears", g.perk_ears(self._model, self._qpos))
        self._pending = Pending(task, question, then_execute, text)

    def _take_answer(self, pending: Pending, act: Answer) -> None:
        self.questions[-1]["answer"] = self._heard
        self.learner.answer(pending.question, Reply(act.agree, act.feature, act.matters, act.only))
        self.cue("subtle nod", g.nod(self._model, self._qpos, "subtle"), self._ears_back())
        if pending.then_execute:
            self._do_task(pending.task)

    def _ask_about_contradiction(self, task: str) -> None:
        """After a lesson that no hypothesis explains together with the earlier ones."""
        if self.learner.teaching is not None:
            return
        question = self.learner.question(task, self.beliefs(), self._asked)
        if question is not None and question.kind == CONTRADICTION_QUERY:
            self._ask(task, question, then_execute=False)
