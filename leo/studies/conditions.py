"""The conditions table: the learners, teacher strategies, perceptions and ways of hearing a
study can name.

A learner is a built-in name of :mod:`leo.learners` or a user's ``module:factory``; a new
teacher strategy is one entry here: a name, a line of description, and how to make it. Hearing
is "text" (the words as the simulated teacher chose them, misheard only by the seeded
``speech_failure_rate`` coin flip) or "asr" (the words synthesised, noised at the condition's
``speech_snr_db`` and recognised by PocketSphinx, :mod:`leo.speech`).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass

from learning import World
from learning.learners.protocol import Learner
from learning.questions.question import Question
from leo import learners
from leo.scenarios.generator import Truth
from leo.scenarios.scenario import Scenario
from leo.studies import rewarding, teachers


@dataclass(frozen=True)
class TeacherStrategy:
    """A simulated teacher a study can name: ``make(scenario, truth, budget, rng)``."""

    description: str
    needs_truth: bool
    """Whether it teaches from a ground truth (lessons without one are skipped for it)."""
    make: Callable[..., teachers.Strategy]


class Silent:
    """A learner with its questions turned off (it never asks); everything else is its own."""

    asks = False

    def __init__(self, learner: Learner) -> None:
        self._inner = learner

    def __getattr__(self, name: str) -> object:
        if name == "_inner":  # not set yet (a copy being made): no recursion
            raise AttributeError(name)
        return getattr(self._inner, name)

    def question(self, name: str, world: World, asked: Sequence[Question] = ()) -> Question | None:
        return None


LEARNERS = learners.BUILTIN
"""The built-in learners by name (a study may also name ``module:factory``)."""


def asks(spec: str) -> bool:
    """Whether the learner ``spec`` names can ask questions (``questions = true`` reads as
    false for one that cannot); raises :class:`~leo.learners.LearnerError` for a bad one."""
    return learners.build(spec).asks


def make_learner(spec: str, questions: bool, seed: int) -> Learner:
    """A fresh learner for a cell, its questions turned off unless ``questions``."""
    learner = learners.build(spec, seed)
    return learner if questions or not learner.asks else Silent(learner)

TEACHERS: dict[str, TeacherStrategy] = {
    "scripted": TeacherStrategy("the lesson's own script (and the automatic judge)", False,
                                teachers.Scripted),
    "demonstrating": TeacherStrategy(
        "demonstrates from the ground truth, then asks in new tables until two in a row", True,
        teachers.Demonstrating),
    "random-order": TeacherStrategy(
        "demonstrating, pressing the buttons of a demonstration in a random order", True,
        teachers.RandomOrder),
    "disambiguating": TeacherStrategy(
        "demonstrating, choosing each next table where Leo's hypotheses disagree", True,
        teachers.Disambiguating),
    "noisy-answers": TeacherStrategy(
        "demonstrating, each answer to Leo's questions wrong with probability 0.25", True,
        lambda *args, **kwargs: teachers.Demonstrating(*args, answer_error=0.25, **kwargs)),
    "rewarding": TeacherStrategy(
        "Q-learning's teacher: a random table of the lesson's buttons, 'Do X', silence, "
        "'Good!' at the goal; until the policy is optimal, then one test", True,
        rewarding.Rewarding),
}
"""The teacher strategies by name."""


PERCEPTIONS: dict[str, str] = {
    "state": "features read off the simulation (LED from the latch, the pointing arm's ray)",
    "vision": "Leo's eye camera: colour segmentation, depth, beliefs merged by location, the "
              "forearm's ray (leo.perception)",
}
"""How Leo may perceive, by name (``leo.interaction.checks.PERCEPTIONS``)."""


def truth_of(scenario: Scenario) -> Truth | None:
    """The ground truth of a scenario's lesson: the goal of its last trial's task, if given."""
    task = scenario.trials[-1].task
    goal = scenario.goals.get(task) if task is not None else None
    return None if goal is None else Truth(task, goal)


SPEECH: dict[str, str] = {
    "text": "the words as said, misheard only by the seeded speech failure rate",
    "asr": "the words synthesised, noised at speech_snr_db and recognised by PocketSphinx",
}
"""The ways a study's Leo can hear, by name."""


def ear_for(speech: str, snr_db: float | None, seed: int, scenario: Scenario,
            truth: Truth | None):
    """Leo's ear for a cell (``leo.speech.ear.Ear``), or None when it hears the text."""
    if speech == "text":
        return None
    from leo.speech.ear import Ear, lesson_tasks

    tasks = lesson_tasks(scenario) | ({truth.task} if truth is not None else set())
    return Ear(seed, snr_db, tasks)
