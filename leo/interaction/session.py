"""A teaching session: a scenario's trials run in physics, with its transcript and report.

Each trial composes a new world from its buttons (Leo's joint state and the sim clock carry
over), lets the scripted teacher say its lines, and, for ``feedback = "auto"``, lets the
automatic teacher judge Leo's attempt and lead it through the rest. The report has the stable
keys of the DESIGN; the same seed gives the same report (wall time aside).
"""

import time
from collections.abc import Callable
from dataclasses import dataclass, field

import mujoco

from control.dynamics import Dynamics
from description import LEO_XML
from learning import TaskLearner
from leo.interaction.agent import Agent, Event, describe_goal
from leo.interaction.dialog import Recognizer
from leo.interaction.teacher import AutoTeacher
from leo.scenarios.format import GoalSpec, Scenario, Trial
from leo.sim.body import Body
from leo.sim.video import VideoRecorder
from leo.sim.world import FaultModel, LeoState, World

SETTLE = 0.3
"""Quiet time at the start of every trial, while the new scene settles (s)."""


@dataclass
class Session:
    """Runs one scenario; ``events`` is the transcript, ``report()`` the JSON report.

    Args:
        scenario: The checked scenario.
        seed: Seeds faults and speech recognition (default: the scenario's).
        video: A recorder to film the session with, if any.
        log: Called with each transcript line as it happens.
        learner: The learner to teach (default: one that knows nothing yet).
    """

    scenario: Scenario
    seed: int | None = None
    video: VideoRecorder | None = None
    log: Callable[[str], None] = lambda line: None
    learner: TaskLearner = field(default_factory=TaskLearner)
    events: list[Event] = field(default_factory=list)
    trials: list[dict] = field(default_factory=list)

    def __post_init__(self) -> None:
        if self.seed is None:
            self.seed = self.scenario.seed
        self.agent = Agent(self.learner, Recognizer(0.0, self.seed), self._event)
        self._dynamics = Dynamics(mujoco.MjModel.from_xml_path(str(LEO_XML)))
        self._wall = 0.0
        self._sim = 0.0
        self._task: str | None = None
        if self.video is not None:
            self.video.captions.title = self.scenario.name
            self.video.captions.subtitle = self.scenario.description

    def run(self) -> dict:
        """Run every trial; returns the report."""
        start = time.perf_counter()
        leo: LeoState | None = None
        for trial in self.scenario.trials:
            leo = self._run_trial(trial, leo)
        self._wall = time.perf_counter() - start
        return self.report()

    def report(self) -> dict:
        """The session's report (stable keys of the DESIGN, and a few more)."""
        tasks = {
            name: {
                "best_hypothesis": self.learner.summary(name)["best_hypothesis"],
                "confidence": round(self.learner.best(name)[1], 4),
                "examples": self.learner.task(name).examples,
            }
            for name in self.learner.tasks
        }
        return {
            "scenario": self.scenario.name,
            "seed": self.seed,
            "sim_time_s": round(self._sim, 3),
            "wall_time_s": round(self._wall, 3),
            "real_time_factor": round(self._sim / self._wall, 2) if self._wall else None,
            "trials": self.trials,
            "tasks": tasks,
            "transcript": [
                {"time": round(e.time, 3), "who": e.who, "kind": e.kind, "text": e.text}
                for e in self.events
            ],
        }

    def _run_trial(self, trial: Trial, leo: LeoState | None) -> LeoState:
        trial_seed = self.seed * 1000 + trial.index
        faults = FaultModel(trial.fault_rate, trial_seed, trial.fail_presses)
        world = World(trial.buttons, faults, leo)
        callbacks = []
        if self.video is not None:
            self.video.use(world.model)
            self.video.captions.trial = f"Trial {trial.index}/{len(self.scenario.trials)}"
            callbacks.append(self.video.on_step)
        body = Body(world, self._dynamics, callbacks)
        self.agent.enter(body)
        self.agent.recognizer = Recognizer(trial.speech_failure_rate, trial_seed)
        self._task = trial.task
        self._event(Event(body.time, "system", "trial", self._trial_title(trial)))
        before = self._buttons(world)
        body.wait(SETTLE)
        self.agent.make_eye_contact()
        for utterance in trial.say:
            self.agent.hear(utterance)
        goal = self.scenario.goal_of(trial)
        if trial.feedback == "auto" and goal is not None and self.agent.feedback_pending:
            teacher = AutoTeacher(goal)
            while (line := teacher.next_line(list(self.agent.beliefs().values()))) is not None:
                self.agent.hear(line)
        self._sim = body.time
        self.trials.append(self._trial_report(trial, world, before, goal))
        self._event(Event(body.time, "system", "result", self._hypothesis_line(trial)))
        return world.leo()

    def _trial_report(
        self, trial: Trial, world: World, before: list[dict], goal: GoalSpec | None
    ) -> dict:
        beliefs = list(self.agent.beliefs().values())
        report = {
            "index": trial.index,
            "task": trial.task,
            "buttons_before": before,
            "buttons_after": self._buttons(world),
            "leo_actions": [action.to_json() for action in self.agent.actions],
            "goal_achieved": None if goal is None else goal.achieved(beliefs),
            "best_hypothesis": None,
            "confidence": None,
        }
        if trial.task is not None and self.learner.knows(trial.task):
            confidence = self.learner.best(trial.task)[1]
            report["best_hypothesis"] = self.learner.summary(trial.task)["best_hypothesis"]
            report["confidence"] = round(confidence, 4)
        return report

    def _buttons(self, world: World) -> list[dict]:
        return [
            {"color": b.color, "state": "ON" if world.is_on(i) else "OFF"}
            for i, b in enumerate(world.buttons)
        ]

    def _trial_title(self, trial: Trial) -> str:
        layout = ", ".join(f"{b.color}:{b.state}" for b in trial.buttons)
        return f"trial {trial.index}: {layout}"

    def _hypothesis_line(self, trial: Trial) -> str:
        if trial.task is None or not self.learner.knows(trial.task):
            return f"trial {trial.index} done"
        hypothesis, confidence = self.learner.best(trial.task)
        shown = describe_goal(hypothesis.describe())
        tentative = " (tentative)" if confidence < 0.5 else ""
        return (f"trial {trial.index} done; best hypothesis for {trial.task}: "
                f"[{hypothesis.executable}] {shown}, confidence {confidence:.2f}{tentative}")

    def _event(self, event: Event) -> None:
        self.events.append(event)
        self.log(str(event))
        if self.video is not None:
            self._caption(event)

    def _caption(self, event: Event) -> None:
        captions = self.video.captions
        if event.who == "teacher":
            captions.teacher = event.text
        elif event.kind in ("cue", "speech", "action"):
            captions.leo = event.text
        task = self._task
        if task is not None and self.learner.knows(task):
            hypothesis, confidence = self.learner.best(task)
            goal = hypothesis.describe().get("goal") or {}
            beliefs = goal if isinstance(goal, list) else [goal]
            shown = " & ".join(" ".join(b.values()) for b in beliefs if b) or "just do it"
            captions.hypothesis = f"{task}: {hypothesis.executable} until {shown}"
            captions.confidence = confidence
