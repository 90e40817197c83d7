"""A checked teaching scenario: its trials and the ground-truth goals of its tasks."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

from leo.vocabulary.buttons import ButtonSpec
from leo.vocabulary.dialog import BeginTask, CanYou, DoTask, EndTask
from leo.vocabulary.goal import GoalSpec
from leo.vocabulary.utterance import Utterance

FEEDBACK: tuple[str, ...] = ("auto",)
"""The feedback a trial may ask for: the automatic teacher's."""


@dataclass(frozen=True)
class Trial:
    """One trial: the buttons (slots from Leo's left), the words, the feedback and the faults.

    ``index`` counts from 1, as in the report. ``fault_rate`` and ``speech_failure_rate`` are the
    trial's own or else the scenario's. ``fail_presses`` are 1-based indices of Leo's presses in
    this trial that do not light.
    """

    index: int
    buttons: tuple[ButtonSpec, ...]
    say: tuple[Utterance, ...]
    answers: tuple[str, ...] = ()
    """The scripted teacher's answers to Leo's questions, in order."""
    feedback: str | None = None
    fail_presses: tuple[int, ...] = ()
    fault_rate: float = 0.0
    speech_failure_rate: float = 0.0
    light: float = 1.0
    """The room's light, a share of the normal (perceptual trouble for ``vision``)."""
    led: float = 1.0
    """A lit LED's brightness, a share of the normal."""
    covers: tuple[tuple[int, float], ...] = ()
    """Screens in front of buttons: (slot, share of its cap hidden from Leo's eye)."""
    pointing_error: float = 0.0
    """How far off the teacher points (degrees, seen from the fingertip)."""

    @property
    def task(self) -> str | None:
        """The trial's task: the first one its words name ("Let's learn X", "Do X", ...).

        Tasks named later, such as "Do buttons-on" while teaching on-then-off, are sub-tasks.
        """
        for utterance in self.say:
            act = utterance.act
            if isinstance(act, CanYou):
                act = act.act
            if isinstance(act, BeginTask | EndTask | DoTask) and act.task is not None:
                return act.task
        return None


@dataclass(frozen=True)
class Scenario:
    """A checked scenario file: its trials and the ground-truth goals of its tasks."""

    name: str
    description: str
    seed: int
    goals: Mapping[str, GoalSpec]
    trials: tuple[Trial, ...]
    fault_rate: float = 0.0
    speech_failure_rate: float = 0.0
    speech_snr_db: float | None = None
    """The room's signal-to-noise ratio when the teacher is heard through sound (``--speech
    asr``); None: no noise."""
    source: str = "<string>"

    def goal_of(self, trial: Trial) -> GoalSpec | None:
        """The ground-truth goal of the trial's task, if the scenario gives one."""
        return None if trial.task is None else self.goals.get(trial.task)
