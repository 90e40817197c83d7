"""Simulated teachers: strategies that teach a whole session through the live session API.

A strategy chooses each trial's table and the :class:`~leo.interaction.teacher.Teacher` that
speaks in it; :class:`Observer` wraps that teacher to count its turns and judge Leo's own
attempts. The scripted strategy says a lesson's script (with the automatic judge where the
script asks for it); the demonstrating one teaches from the ground truth: it demonstrates in one
table, then asks "Do X" in new ones, says "Good!" or "Not quite" and leads Leo through the rest,
until Leo does the task by itself twice in a row or the turn budget runs out. Its variants
demonstrate in a random order or choose the next table to resolve an ambiguity.
"""

from __future__ import annotations

import random
from abc import ABC, abstractmethod
from collections import Counter, deque
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import ClassVar

from learning.questions.question import DEMONSTRATION_QUERY, FEATURE_QUERY, LABEL_QUERY, Question
from leo.interaction.answers import feature_answer, goal_answer
from leo.interaction.live import LiveSession
from leo.interaction.teacher import AutoTeacher, ScriptedTeacher, Teacher, TeacherView
from leo.scenarios.generator import Layout, Truth, command, draw_layout, labelling
from leo.scenarios.scenario import Scenario
from leo.vocabulary.buttons import ButtonSpec
from leo.vocabulary.dialog import Answer, Press, phrase
from leo.vocabulary.goal import GoalSpec
from leo.vocabulary.transcript import Event, HypothesisSummary, Kind, Who
from leo.vocabulary.utterance import Utterance

MAX_ASKS = 3
"""How often a teacher asks for one button before giving up on it (a faulty button)."""
MASTERY_STREAK = 2
"""Unaided successes in a row that end the teaching of the lesson's task."""
SUBTASK_STREAK = 2
"""Unaided successes in a row that end the teaching of a sub-task."""
MAX_TRIALS = 16
"""Trials a demonstrating teacher gives at most, whatever its turn budget."""
CANDIDATES = 8
"""Tables the disambiguating teacher considers for each next trial."""


@dataclass(frozen=True)
class TrialRecord:
    """What one trial of a session was and what came of it (a row of the ``trials`` table)."""

    index: int
    task: str | None
    kind: str
    """ "demonstration", "request" ("Do X" in a new table) or "script"."""
    buttons: str
    turns: int
    unaided: bool | None
    """Whether Leo's own attempt at the task met the truth (None: no attempt, or no truth)."""
    leading_presses: int
    questions: int
    answers: int
    confidence: float | None
    """The confidence Leo acted on when it did the task in this trial (None: it did not)."""
    posterior_share: float | None
    """The best hypothesis's posterior share after the trial (None: task unknown)."""
    examples: int | None
    sim_time_s: float
    presses: int = 0
    """Presses in the trial: Leo's own and those the teacher asked for."""


def pointed(events: Iterable[Event]) -> list[int]:
    """The slots Leo pointed at, from the transcript's action events."""
    return [e.button for e in events if e.who is Who.LEO and e.kind is Kind.ACTION
            and e.action == "point" and e.button is not None]


class Observer:
    """A teacher that lets others speak in turn and watches: it counts their turns, the
    presses they ask for, Leo's questions and their answers, and judges Leo's own attempt at
    ``truth`` once Leo has acted on "Do <truth.task>" (after the answers to its questions)."""

    def __init__(self, speakers: Sequence[Teacher], truth: Truth | None) -> None:
        self._speakers = deque(speakers)
        self.truth = truth
        self.turns = 0
        self.presses = 0
        self.questions = 0
        self.answers = 0
        self.unaided: bool | None = None
        self._judge_from: int | None = None
        self._question: str | None = None

    def next_utterance(self, view: TeacherView) -> Utterance | None:
        if self._judge_from is not None and self.truth is not None and view.question is None:
            done = pointed(view.events[self._judge_from:])
            self.unaided = self.truth.achieved(view.beliefs, done)
            self._judge_from = None
        if view.question is not None and view.question != self._question:
            self.questions += 1
        self._question = view.question
        while self._speakers:
            utterance = self._speakers[0].next_utterance(view)
            if utterance is not None:
                self._count(utterance, view)
                return utterance
            self._speakers.popleft()
        return None

    def _count(self, utterance: Utterance, view: TeacherView) -> None:
        self.turns += 1
        self.presses += isinstance(utterance.act, Press)
        self.answers += view.question is not None
        asks_for_it = self.truth is not None and utterance.text == f"Do {self.truth.task}"
        if asks_for_it and self.unaided is None:
            self._judge_from = len(view.events)

class Answers:
    """How a teacher answers Leo's questions: truthfully from the ground truth, each answer
    turned into its contrary with probability ``error_rate``; a question the truth cannot
    answer (about a two-level task, say) is left unanswered (Leo then acts on its guess)."""

    def __init__(self, truth: Truth, error_rate: float = 0.0,
                 rng: random.Random | None = None) -> None:
        self.truth = truth
        self.error_rate = error_rate
        self.rng = rng or random.Random(0)

    def __call__(self, view: TeacherView) -> Utterance | None:
        if view.asked is None:
            return None
        answer = truthful_answer(self.truth, view.asked, view.beliefs)
        if answer is not None and self.error_rate and self.rng.random() < self.error_rate:
            answer = contrary(answer)
        return None if answer is None else Utterance(phrase(answer))


def truthful_answer(truth: Truth, question: Question,
                    beliefs: Sequence[dict[str, str]]) -> Answer | None:
    """The ground truth's answer to a question about ``truth`` or one of its steps (None: the
    truth cannot answer it)."""
    node = next((n for n in (*truth.steps, truth) if n.task == question.task), None)
    if node is None:
        return None
    if node.goal is not None:
        return goal_answer(node.goal, question, beliefs)
    if node.point is None:
        return None
    if question.kind == LABEL_QUERY:
        subject = question.subject or {}
        return Answer(agree=all(subject.get(k) == v for k, v in node.point.items()))
    if question.kind == FEATURE_QUERY:
        return feature_answer(question.feature, question.feature in node.point)
    return Answer(agree=True) if question.kind == DEMONSTRATION_QUERY else None


def contrary(answer: Answer) -> Answer:
    """The opposite answer: yes for no (an "only the red ones" dropped), "the colour matters"
    for "doesn't matter"."""
    if answer.feature is not None and answer.matters is not None:
        return feature_answer(answer.feature, not answer.matters)
    return Answer(agree=not answer.agree)


def _silent(view: TeacherView) -> Utterance | None:
    return None


class Leader:
    """Leads Leo through what remains of a task on a table: "Do" each sub-task of a two-level
    task while something is wrong, then one command per object still wrong, in ``order``, each
    asked at most :data:`MAX_ASKS` times (or, for a just-do-it task, the object to point at,
    once)."""

    def __init__(self, truth: Truth, layout: Layout, order: Sequence[int] | None = None) -> None:
        self.truth = truth
        self.layout = layout
        self.order = list(order) if order is not None else list(range(len(layout.buttons)))
        self._steps = deque(truth.steps)
        self._asks: Counter[int] = Counter()

    def next(self, view: TeacherView) -> Utterance | None:
        """The next command, or None when nothing is left to ask for."""
        if self._steps and self.truth.remaining(view.beliefs):
            return Utterance(f"Do {self._steps.popleft().task}")
        if self.truth.point is not None:
            wanted, verb, limit = self.truth.targets(view.beliefs), "Point at", 1
        else:
            wanted, verb, limit = self.truth.remaining(view.beliefs), "Press", MAX_ASKS
        for slot in self.order:
            if slot in wanted and self._asks[slot] < limit:
                self._asks[slot] += 1
                return command(verb, self.layout, slot)
        return None


class Demonstration:
    """A trial that teaches a task: labels, "Let's learn X", the steps ("Do" each sub-task of
    a two-level task), leading through whatever is still wrong, then "X is done"."""

    def __init__(self, truth: Truth, layout: Layout, order: Sequence[int] | None = None,
                 answers: Answers | None = None) -> None:
        self.truth = truth
        self._script = deque([*labelling(layout), Utterance(f"Let's learn {truth.task}")])
        self._leader = Leader(truth, layout, order)
        self._answers = answers or _silent
        self._done = False

    def next_utterance(self, view: TeacherView) -> Utterance | None:
        if view.question is not None:
            return self._answers(view)
        if self._script:
            return self._script.popleft()
        if self._done:
            return None
        lead = self._leader.next(view)
        if lead is not None:
            return lead
        self._done = True
        return Utterance(f"{self.truth.task} is done")


class Request:
    """A trial that asks for a task ("Do X") and judges Leo's attempt by the truth: "Good!",
    or "Not quite", leading through the rest (a new example) and "Good!"; Leo's questions are
    answered by ``answers`` (none: left unanswered)."""

    def __init__(self, truth: Truth, layout: Layout, answers: Answers | None = None) -> None:
        self.truth = truth
        self._script = deque([*labelling(layout), Utterance(f"Do {truth.task}")])
        self._leader = Leader(truth, layout)
        self._answers = answers or _silent
        self._state = "asking"
        self.attempted = False

    def next_utterance(self, view: TeacherView) -> Utterance | None:
        if view.question is not None:
            return self._answers(view)
        if self._script:
            return self._script.popleft()
        if self._state == "asking":
            self.attempted = view.feedback_pending
            if not self.attempted:
                self._state = "done"
                return None
            done = self.truth.achieved(view.beliefs, pointed(view.events))
            self._state = "done" if done else "leading"
            return Utterance("Good!" if done else "Not quite")
        if self._state == "leading":
            lead = self._leader.next(view)
            if lead is not None:
                return lead
            self._state = "done"
            return Utterance("Good!")
        return None


class Strategy(ABC):
    """A simulated teacher of one session: chooses the trials and who speaks in them.

    Args:
        scenario: The lesson's scripted scenario.
        truth: The lesson's ground truth (None for a scenario without one).
        budget: Teacher turns the strategy may spend (it finishes the trial it is in).
        fault_rate: Probability that a press fails, in every trial (at least the script's).
        speech_failure_rate: Probability that an utterance is not recognised (likewise).
        rng: The strategy's own random draws (tables, orders, wrong answers).
        answer_error: Probability that an answer to one of Leo's questions is the contrary.
    """

    streak: ClassVar[int] = 1
    """Unaided successes in a row at the end that show mastery of the lesson's task."""

    def __init__(self, scenario: Scenario, truth: Truth | None, *, budget: int,
                 fault_rate: float, speech_failure_rate: float, rng: random.Random,
                 answer_error: float = 0.0) -> None:
        self.scenario = scenario
        self.truth = truth
        self.answers = None if truth is None else Answers(truth, answer_error, rng)
        self.budget = budget
        self.fault_rate = fault_rate
        self.speech_failure_rate = speech_failure_rate
        self.rng = rng
        self.records: list[TrialRecord] = []

    @abstractmethod
    def teach(self, live: LiveSession) -> None:
        """Teach the whole session on ``live``, appending to :attr:`records`."""

    @property
    def turns(self) -> int:
        return sum(record.turns for record in self.records)

    def trial(self, live: LiveSession, kind: str, task: str | None,
              buttons: Sequence[ButtonSpec], speakers: Sequence[Teacher], *,
              judge: Truth | None = None, goal: GoalSpec | None = None,
              fail_presses: Sequence[int] = (), fault_rate: float = 0.0,
              speech_failure_rate: float = 0.0) -> TrialRecord:
        """Run one trial with ``speakers`` speaking in turn, Leo's own attempt at ``judge``
        judged; records and returns it."""
        live.new_trial(buttons, task=task, goal=goal, fail_presses=fail_presses,
                       fault_rate=max(fault_rate, self.fault_rate),
                       speech_failure_rate=max(speech_failure_rate, self.speech_failure_rate))
        observer = Observer(speakers, judge)
        live.teach(observer)
        entry = live.end_trial()
        knows = entry["task"] is not None and live.learner.knows(entry["task"])
        record = TrialRecord(
            index=entry["index"], task=entry["task"], kind=kind,
            buttons=",".join(f"{b['color']}:{b['state']}" for b in entry["buttons_before"]),
            turns=observer.turns, unaided=observer.unaided, leading_presses=observer.presses,
            questions=observer.questions, answers=observer.answers,
            confidence=entry["confidence"], posterior_share=entry["posterior_share"],
            examples=live.learner.examples(entry["task"]) if knows else None,
            sim_time_s=round(live.time, 3),
            presses=sum(action["action"] == "press" for action in entry["leo_actions"]),
        )
        self.records.append(record)
        return record


class Scripted(Strategy):
    """The lesson's own script, trial by trial, with the automatic judge where it asks for
    ``feedback = "auto"``."""

    def teach(self, live: LiveSession) -> None:
        for trial in self.scenario.trials:
            goal = self.scenario.goal_of(trial)
            speakers: list[Teacher] = [ScriptedTeacher(trial, goal)]
            if trial.feedback == "auto" and goal is not None:
                speakers.append(AutoTeacher(goal))
            judge = self.truth if self.truth and trial.task == self.truth.task else None
            self.trial(live, "script", trial.task, trial.buttons, speakers, judge=judge,
                       goal=goal, fail_presses=trial.fail_presses, fault_rate=trial.fault_rate,
                       speech_failure_rate=trial.speech_failure_rate)


class Demonstrating(Strategy):
    """Teaches from the ground truth: each sub-task first (until two unaided successes), then
    the task: a demonstration, then "Do X" in new tables until two unaided successes in a
    row; a failed attempt is led through to the end (a new example), and an attempt Leo
    cannot make is answered with another demonstration."""

    streak = MASTERY_STREAK

    def teach(self, live: LiveSession) -> None:
        if self.truth is None:
            raise ValueError("a demonstrating teacher needs the lesson's ground truth")
        for step in self.truth.steps:
            self._teach(live, step, SUBTASK_STREAK)
        self._teach(live, self.truth, MASTERY_STREAK)

    def _teach(self, live: LiveSession, truth: Truth, streak: int) -> None:
        run = 0
        demonstrate = True
        while run < streak and self._within_budget():
            layout = self.next_layout(live, truth)
            if demonstrate:
                speaker = Demonstration(truth, layout, self.order(layout), self.answers)
                self._run(live, "demonstration", truth, layout, speaker)
                demonstrate = False
                continue
            request = Request(truth, layout, self.answers)
            record = self._run(live, "request", truth, layout, request)
            run = run + 1 if record.unaided else 0
            demonstrate = not request.attempted

    def _run(self, live: LiveSession, kind: str, truth: Truth, layout: Layout,
             speaker: Teacher) -> TrialRecord:
        return self.trial(live, kind, truth.task, layout.buttons, [speaker], judge=truth,
                          goal=truth.goal)

    def _within_budget(self) -> bool:
        return self.turns < self.budget and len(self.records) < MAX_TRIALS

    def next_layout(self, live: LiveSession, truth: Truth) -> Layout:
        """The table of the next trial: a random one that teaches or tests ``truth``."""
        return draw_layout(self.rng, truth)

    def order(self, layout: Layout) -> list[int] | None:
        """The order of the buttons in a demonstration (None: Leo's left to right)."""
        return None


class RandomOrder(Demonstrating):
    """Demonstrating, with the buttons of each demonstration pressed in a random order."""

    def order(self, layout: Layout) -> list[int]:
        return self.rng.sample(range(len(layout.buttons)), k=len(layout.buttons))


class Disambiguating(Demonstrating):
    """Demonstrating, choosing each next table among :data:`CANDIDATES` random ones as the one
    where the most posterior mass sits on hypotheses that would leave it otherwise than the
    truth (the paper's trial 2: a table that tells "the red button" from "every button")."""

    def next_layout(self, live: LiveSession, truth: Truth) -> Layout:
        candidates = [draw_layout(self.rng, truth) for _ in range(CANDIDATES)]
        top = live.beliefs(truth.task, top=10).top
        if not top:
            return candidates[0]
        return max(candidates, key=lambda layout: disagreement(top, truth, layout))


def disagreement(top: Sequence[tuple[dict, float]], truth: Truth, layout: Layout) -> float:
    """The posterior mass of the hypotheses that would leave ``layout`` otherwise than
    ``truth`` (each goal belief read as: the objects matching its criteria end in its
    expectation)."""
    beliefs = layout.beliefs()
    expected = truth.expected(beliefs)
    return sum(p for hypothesis, p in top if predicted(hypothesis, beliefs) != expected)


def predicted(hypothesis: dict, beliefs: Sequence[dict[str, str]]) -> list[str]:
    """The end state a described hypothesis would leave ``beliefs`` in."""
    states = [belief["state"] for belief in beliefs]
    summary = HypothesisSummary.of(hypothesis)
    for goal, expectation in zip(summary.goal, summary.expectation, strict=True):
        criteria = {k: v for k, v in goal.items() if k not in expectation}
        if "state" not in expectation:
            continue
        states = [expectation["state"] if all(b.get(k) == v for k, v in criteria.items())
                  else state for b, state in zip(beliefs, states, strict=True)]
    return states
