"""A teaching session: a scenario's trials run in physics, with its transcript and report.

A thin loop over the live session (:mod:`leo.interaction.live`): each trial opens a new world
of its buttons (Leo's joint state and the sim clock carry over), the scripted teacher says its
lines, and, for ``feedback = "auto"``, the automatic teacher judges Leo's attempt and leads it
through the rest. The report has the stable keys of the DESIGN; the same seed gives the same
report (wall time aside).
"""

from collections.abc import Callable
from dataclasses import dataclass, field

from learning import DefaultLearner
from learning.learners.protocol import Learner
from leo.interaction.hearing import Ear, give_ears
from leo.interaction.live import LiveSession
from leo.interaction.teacher import AutoTeacher, ScriptedTeacher
from leo.scenarios.scenario import Scenario
from leo.sim.video import VideoRecorder
from leo.sim.world import Viewing
from leo.vocabulary.transcript import Event


@dataclass
class Session:
    """Runs one scenario; ``events`` is the transcript, ``report()`` the JSON report.

    Args:
        scenario: The checked scenario.
        seed: Seeds faults and speech recognition (default: the scenario's).
        video: A recorder to film the session with, if any.
        log: Called with each transcript line as it happens.
        learner: The learner to teach (default: one that knows nothing yet).
        perception: ``state`` or ``vision`` (Leo's eye camera, :mod:`leo.perception`).
        ear: Hear the teacher through sound (``leo.speech.ear.Ear``) instead of as typed.
    """

    scenario: Scenario
    seed: int | None = None
    video: VideoRecorder | None = None
    log: Callable[[str], None] = lambda line: None
    learner: Learner = field(default_factory=DefaultLearner)
    perception: str = "state"
    ear: Ear | None = None

    def __post_init__(self) -> None:
        if self.seed is None:
            self.seed = self.scenario.seed
        self.live = LiveSession(
            learner=self.learner, seed=self.seed, name=self.scenario.name,
            description=self.scenario.description, video=self.video,
            log=lambda event: self.log(str(event)), trials=len(self.scenario.trials),
            perception=self.perception,
        )
        if self.ear is not None:
            give_ears(self.live.agent, self.ear, self.video)

    @property
    def events(self) -> list[Event]:
        """The transcript so far."""
        return self.live.events

    def run(self) -> dict:
        """Run every trial; returns the report."""
        for trial in self.scenario.trials:
            goal = self.scenario.goal_of(trial)
            self.live.new_trial(
                trial.buttons, task=trial.task, goal=goal, fault_rate=trial.fault_rate,
                fail_presses=trial.fail_presses, speech_failure_rate=trial.speech_failure_rate,
                viewing=Viewing(trial.light, trial.led, trial.covers),
                pointing_error=trial.pointing_error,
            )
            auto = trial.feedback == "auto" and goal is not None
            self.live.teach(ScriptedTeacher(trial, goal if auto else None))
            if auto:
                start = [button.state for button in trial.buttons]
                self.live.teach(AutoTeacher(goal, start=start))
            entry = self.live.end_trial()
            if self.ear is not None:  # what was heard beside what was said
                entry["speech"], self.live.agent.heard = self.live.agent.heard, []
        return self.report()

    def report(self) -> dict:
        """The session's report (stable keys of the DESIGN, and a few more)."""
        return self.live.report()
