"""The live session: one teacher, one Leo, one learner and one world, one teacher turn per call.

Every front end drives this API and nothing else: the scripted ``leo teach`` (a loop over a
scenario's trials), ``leo chat`` (a person at a terminal), the web page and the study runner.
A trial is opened with :meth:`LiveSession.new_trial` (a new world of 2 to 5 buttons; Leo's joint
state and the sim clock carry over), the teacher speaks with :meth:`LiveSession.say` (optionally
pointing at a button) and :meth:`LiveSession.end_trial` closes it into an entry of the report.
Each call returns a :class:`Turn`: the transcript events it produced, the buttons' states and
Leo's current :class:`Beliefs`. Input is checked before anything happens; a bad call raises
:class:`LiveSessionError` naming the field and leaves the session as it was.
"""

from __future__ import annotations

import contextlib
import time
from collections.abc import Callable, Iterator, Sequence
from dataclasses import dataclass

import mujoco

from control.dynamics import Dynamics
from description import LEO_XML
from learning import DefaultLearner
from learning.learners.protocol import Learner
from learning.questions.asking import MAX_QUESTIONS
from leo.interaction.agent import Agent
from leo.interaction.checks import (  # noqa: F401  (MAX_TEXT, LiveSessionError: kept here too)
    MAX_TEXT,
    LiveSessionError,
    check_perception,
    check_pointing_error,
    check_rate,
    check_session,
    check_text,
    checked_buttons,
    checked_presses,
    checked_viewing,
)
from leo.interaction.pacer import Pacer
from leo.interaction.teacher import Teacher, TeacherView
from leo.interaction.turn import Beliefs, Turn
from leo.sim.body import Body
from leo.sim.perception import Perception
from leo.sim.video import VideoRecorder
from leo.sim.world import FaultModel, LeoState, Viewing, World
from leo.vocabulary.buttons import ButtonSpec
from leo.vocabulary.dialog import (
    TASK_NAME,
    BeginTask,
    CanYou,
    DoTask,
    EndTask,
    ParseError,
    Recognizer,
    parse,
)
from leo.vocabulary.goal import GoalSpec
from leo.vocabulary.transcript import Event, HypothesisSummary, Kind, Who
from leo.vocabulary.utterance import MAX_UTTERANCES, Utterance

SETTLE = 0.3
"""Quiet time at the start of every trial, while the new scene settles (s)."""
MAX_TURNS = MAX_UTTERANCES + MAX_QUESTIONS
"""The most turns :meth:`LiveSession.teach` lets one teacher take in one call: a trial's
``say`` list (checked with the file) and an answer to each of Leo's questions; a teacher that
would go on is stopped."""

StepCallback = Callable[[mujoco.MjModel, mujoco.MjData], None]


@dataclass
class _Trial:
    """The open trial: its number, task, ground truth, world and where its transcript starts."""

    index: int
    task: str | None
    goal: GoalSpec | None
    world: World
    before: list[dict]
    first_event: int


class LiveSession:
    """One teacher, one Leo, one learner, one world at a time; the teacher acts one turn a call.

    Args:
        learner: The learner to teach (default: one that knows nothing yet).
        seed: Seeds faults and speech recognition; the same seed and calls give the same report.
        name: The session's name in the report (``scenario``) and the video's title card.
        description: The video's subtitle.
        video: A recorder to film the session with, if any.
        on_step: Called after every chunk of physics steps, at least every 32 ms of sim (a
            viewer hooks in here).
        pace: None runs as fast as possible; 1.0 keeps sim time at wall time, 0.5 half speed.
        log: Called with each transcript event as it happens.
        trials: How many trials are planned, for the video's "Trial i/n" caption.
        perception: ``state`` (read off the simulation) or ``vision`` (Leo's eye camera).
    """

    def __init__(
        self,
        *,
        learner: Learner | None = None,
        seed: int = 0,
        name: str = "live",
        description: str = "",
        video: VideoRecorder | None = None,
        on_step: StepCallback | None = None,
        pace: float | None = None,
        log: Callable[[Event], None] | None = None,
        trials: int | None = None,
        perception: str = "state",
    ) -> None:
        check_session(pace, seed)
        check_perception(perception)
        self._learner = learner if learner is not None else DefaultLearner()
        self.seed = seed
        self.name = name
        self.video = video
        self._on_step = on_step
        self._pacer = Pacer(pace) if pace is not None else None
        self._log = log
        self._planned = trials
        self._events: list[Event] = []
        self._trials: list[dict] = []
        self._index = 0
        self._open: _Trial | None = None
        self._world: World | None = None
        self._leo: LeoState | None = None
        self._focus: str | None = None
        self._busy = 0.0
        self.agent = Agent(self._learner, Recognizer(0.0, seed), self._event, perception)
        self._dynamics = Dynamics(mujoco.MjModel.from_xml_path(str(LEO_XML)))
        if video is not None:
            video.captions.title = name
            video.captions.subtitle = description

    # -- state ----------------------------------------------------------------------------

    @property
    def learner(self) -> Learner:
        return self._learner

    @property
    def events(self) -> list[Event]:
        """The whole transcript so far."""
        return self._events

    @property
    def trial_index(self) -> int:
        """The number of the open (or last) trial, from 1; 0 before the first."""
        return self._index

    @property
    def in_trial(self) -> bool:
        """Whether a trial is open (``say`` needs one)."""
        return self._open is not None

    @property
    def world(self) -> World | None:
        """The open (or last) trial's world."""
        return self._world

    @property
    def time(self) -> float:
        """Sim time now (s)."""
        return float(self._world.data.time) if self._world is not None else 0.0

    @property
    def question(self) -> str | None:
        """The words of the question Leo waits on (its answer is the teacher's next turn)."""
        return self.agent.question_text

    @property
    def question_about(self) -> str | None:
        """The feature the question Leo waits on is about ("color", "location"), if any."""
        return self.agent.question.feature if self.agent.question is not None else None

    @property
    def suggestions(self) -> tuple[str, ...]:
        """After words Leo could not parse in the last turn: the nearest phrases it knows."""
        return tuple(self.agent.suggestions)

    def lag(self) -> float:
        """How late on the paced wall clock an event logged now is (s; 0 when not paced)."""
        return self._pacer.lag(self.time) if self._pacer is not None else 0.0

    @property
    def feedback_pending(self) -> bool:
        """Whether Leo executed a task and waits for "Good!" or "Not quite"."""
        return self._open is not None and self.agent.feedback_pending

    def beliefs(self, task: str | None = None, top: int = 5) -> Beliefs:
        """Leo's beliefs about a task (default: the task in focus), with ``top`` runners-up."""
        if isinstance(top, bool) or not isinstance(top, int) or top < 0:
            raise LiveSessionError("top", f"must be a whole number >= 0, got {top!r}")
        name = task if task is not None else self._focus
        if name is None or not self._learner.knows(name):
            return Beliefs(name, None, None, [])
        return Beliefs(
            task=name,
            best=self._learner.summary(name)["best_hypothesis"],
            confidence=self._acting_confidence(name),
            top=self._learner.top(name, top),
            posterior_share=self._learner.best(name)[1],
        )

    def _acting_confidence(self, task: str) -> float | None:
        """The confidence Leo would act on for a known task among the buttons it sees now."""
        if self._world is None:
            return None
        return self._learner.choose(task, self.agent.beliefs())[1]

    def world_beliefs(self) -> list[dict]:
        """Perception's feature dict of every button, in slot order (empty before a trial)."""
        return list(self.agent.beliefs().values()) if self._world is not None else []

    def true_beliefs(self) -> list[dict]:
        """The feature dict of every button as the simulation has it (labels as taught), in
        slot order: what the teacher and the report judge by (with ``state`` perception, the
        same as :meth:`world_beliefs`)."""
        if self._world is None:
            return []
        labels = self.agent.perception.labels if self.agent.perception is not None else {}
        return list(Perception(self._world, dict(labels)).beliefs().values())

    def buttons(self) -> list[dict]:
        """``{"color", "state"}`` of every button now, in slot order."""
        world = self._world
        if world is None:
            return []
        return [
            {"color": b.color, "state": "ON" if world.is_on(i) else "OFF"}
            for i, b in enumerate(world.buttons)
        ]

    # -- the teacher's turns ----------------------------------------------------------------

    def new_trial(
        self,
        buttons: Sequence[ButtonSpec],
        *,
        task: str | None = None,
        goal: GoalSpec | None = None,
        fault_rate: float = 0.0,
        fail_presses: Sequence[int] = (),
        speech_failure_rate: float = 0.0,
        viewing: Viewing | None = None,
        pointing_error: float = 0.0,
    ) -> Turn:
        """Set up a new world of buttons (an open trial is ended first, its entry kept).

        ``task`` is the trial's task in the report (default: the first task its words name),
        ``goal`` the teacher's ground truth, judged into ``goal_achieved`` at the end.
        ``viewing`` dims the light or the LEDs or covers buttons, ``pointing_error`` turns the
        teacher's pointing that many degrees off (perceptual trouble, for ``vision``).
        """
        buttons = checked_buttons(buttons)
        if task is not None and not (isinstance(task, str) and TASK_NAME.fullmatch(task)):
            raise LiveSessionError("task", f"{task!r} is not a task name like buttons-on")
        if goal is not None and not isinstance(goal, GoalSpec):
            raise LiveSessionError("goal", f"must be a GoalSpec or None, got {goal!r}")
        check_rate("fault_rate", fault_rate)
        check_rate("speech_failure_rate", speech_failure_rate)
        fail_presses = checked_presses(fail_presses)
        viewing = checked_viewing(viewing, len(buttons))
        check_pointing_error(pointing_error)
        with self._turn() as start:
            if self._open is not None:
                self._close()
            self._index += 1
            seed = self.seed * 1000 + self._index
            world = World(buttons, FaultModel(fault_rate, seed, fail_presses), self._leo, viewing)
            stops = [self.video.next_frame_time] if self.video is not None else []
            body = Body(world, self._dynamics, self._callbacks(world), stops)
            self._world = world
            self.agent.enter(body, float(pointing_error), seed)
            self.agent.recognizer = Recognizer(speech_failure_rate, seed)
            if task is not None:
                self._focus = task
            self._open = _Trial(self._index, task, goal, world, self.buttons(), start)
            layout = ", ".join(f"{b.color}:{b.state}" for b in buttons)
            self._event(Event(body.time, Who.SYSTEM, Kind.TRIAL, f"trial {self._index}: {layout}"))
            body.wait(SETTLE)
            self.agent.looking.survey()  # with vision: Leo looks over the table
            self.agent.make_eye_contact()
        return self._result(start)

    def say(self, text: str, point: int | None = None, heard: str | None = None, *,
            repeat: bool = False) -> Turn:
        """The teacher says ``text``, pointing at slot ``point``; Leo answers and acts.

        Words Leo cannot parse get one hand-to-ear, and the turn comes back at once with the
        nearest phrases it understands (``Turn.suggestions``): a person rephrases. ``repeat``
        is a scripted teacher's policy (:meth:`teach`): the words said again, up to 5 times.
        ``heard`` is what the speech recogniser makes of the first attempt (a mumble, say).
        """
        trial = self._require_trial("say")
        check_text("text", text)
        if heard is not None:
            check_text("heard", heard)
        slots = trial.world.n_buttons
        if point is not None and (
            isinstance(point, bool) or not isinstance(point, int) or not 0 <= point < slots
        ):
            raise LiveSessionError("point", f"{point!r} is not a button here (0 to {slots - 1})")
        with self._turn() as start:
            self._name_task(trial, text)
            self.agent.hear(Utterance(text, point, heard), repair=not repeat)
        return self._result(start)

    def teach(self, teacher: Teacher, max_turns: int = MAX_TURNS) -> list[Turn]:
        """Let a teacher speak until it has nothing more to say this trial."""
        trial = self._require_trial("teach")
        turns: list[Turn] = []
        while True:
            utterance = teacher.next_utterance(self._view(trial))
            if utterance is None and self.agent.question is None:
                return turns
            if len(turns) == max_turns:
                raise LiveSessionError("teacher", f"said more than {max_turns} things in a row")
            if utterance is None:  # no answer to Leo's question: it acts on its best guess
                turns.append(self.pass_turn())
            else:
                turns.append(self.say(utterance.text, utterance.point, utterance.heard,
                                      repeat=True))

    def pass_turn(self, missed: str | None = None) -> Turn:
        """The teacher says nothing: a question waits unanswered, then Leo acts on its best
        guess, and a learner that explores goes on with its attempt; ``missed``: Leo's ears
        caught something they could not make out (a microphone): hand to ear."""
        self._require_trial("pass_turn")
        with self._turn() as start:
            self.agent.missed(missed) if missed is not None else self.agent.silence()
        return self._result(start)

    def end_trial(self) -> dict:
        """Close the open trial; returns its report entry."""
        self._require_trial("end_trial")
        with self._turn():
            return self._close()

    def report(self) -> dict:
        """The session's report (stable keys of the DESIGN) with its transcript."""
        learner = self._learner
        tasks = {
            name: {
                "best_hypothesis": learner.summary(name)["best_hypothesis"],
                "confidence": round(learner.best(name)[1], 4),
                "examples": learner.examples(name),
            }
            for name in learner.tasks
        }
        sim = self.time
        return {
            "scenario": self.name,
            "seed": self.seed,
            "sim_time_s": round(sim, 3),
            "wall_time_s": round(self._busy, 3),
            "real_time_factor": round(sim / self._busy, 2) if self._busy else None,
            "trials": list(self._trials),
            "tasks": tasks,
            "transcript": [
                {"time": round(e.time, 3), "who": e.who, "kind": e.kind, "text": e.text}
                for e in self._events
            ],
        }

    # -- helpers --------------------------------------------------------------------------

    @contextlib.contextmanager
    def _turn(self) -> Iterator[int]:
        """One call: yields where its events start; paces it and counts its wall time."""
        start = time.perf_counter()
        self.agent.suggestions = []
        if self._pacer is not None:
            self._pacer.restart(self.time)
        try:
            yield len(self._events)
        finally:
            self._busy += time.perf_counter() - start

    def _result(self, start: int) -> Turn:
        return Turn(self._events[start:], self.buttons(), self.beliefs(),
                    self.agent.question_text, tuple(self.agent.suggestions))

    def _callbacks(self, world: World) -> list[StepCallback]:
        callbacks = []
        if self.video is not None:
            self.video.use(world.model)
            shown = f"/{self._planned}" if self._planned else ""
            self.video.captions.trial = f"Trial {self._index}{shown}"
            callbacks.append(self.video.on_step)
        if self._on_step is not None:
            callbacks.append(self._on_step)
        if self._pacer is not None:
            callbacks.append(self._pacer.on_step)
        return callbacks

    def _require_trial(self, call: str) -> _Trial:
        if self._open is None:
            raise LiveSessionError("trial", f"{call}: no trial is open; start one with new_trial")
        return self._open

    def _view(self, trial: _Trial) -> TeacherView:
        return TeacherView(
            events=self._events[trial.first_event:],
            beliefs=self.true_beliefs(),
            question=self.agent.question_text,
            feedback_pending=self.agent.feedback_pending,
            asked=self.agent.question,
        )

    def _name_task(self, trial: _Trial, text: str) -> None:
        """Bring a task the words name into focus; the first one is the trial's task."""
        try:
            act = parse(text)
        except ParseError:
            return
        if isinstance(act, CanYou):
            act = act.act
        if isinstance(act, BeginTask | EndTask | DoTask) and act.task is not None:
            self._focus = act.task
            if trial.task is None:
                trial.task = act.task

    def _close(self) -> dict:
        trial = self._open
        assert trial is not None
        abandoned = self._learner.abandon()  # a lesson never said to be done is not learned
        for name in abandoned:
            self.agent.say(f"I stop learning {name}: nobody said it was done, so I keep "
                           "nothing of it.")
        beliefs = self.true_beliefs()
        judged = trial.goal is not None and trial.goal.selects(beliefs)
        if trial.goal is not None and not judged:
            where = ", ".join(f"{k}={v}" for k, v in sorted(trial.goal.where.items()))
            self._event(Event(self.time, Who.SYSTEM, Kind.WARNING,
                              f"the goal of {trial.task} selects no object here ({where}): "
                              "it is not judged"))
        entry = {
            "index": trial.index,
            "task": trial.task,
            "buttons_before": trial.before,
            "buttons_after": self.buttons(),
            "leo_actions": [action.to_json() for action in self.agent.actions],
            "goal_achieved": trial.goal.achieved(beliefs) if judged else None,
            "best_hypothesis": None,
            "confidence": _rounded(self.agent.confidence),
            "posterior_share": None,
            "questions": list(self.agent.questions),
            "not_understood": list(self.agent.not_understood),
            "abandoned_lessons": abandoned,
            "top_hypotheses": [],
        }
        if trial.task is not None and self._learner.knows(trial.task):
            entry["best_hypothesis"] = self._learner.summary(trial.task)["best_hypothesis"]
            entry["posterior_share"] = round(self._learner.best(trial.task)[1], 4)
            entry["top_hypotheses"] = [  # for `leo plot`: the posterior after each trial
                {"hypothesis": hypothesis, "posterior": round(p, 4)}
                for hypothesis, p in self.beliefs(trial.task).top
            ]
        if self.agent.vision:
            entry["vision"] = self.agent.looking.record(beliefs)
        self._trials.append(entry)
        self._event(Event(self.time, Who.SYSTEM, Kind.RESULT, self._result_line(trial)))
        self._leo = trial.world.leo()
        self._open = None
        return entry

    def _result_line(self, trial: _Trial) -> str:
        if trial.task is None or not self._learner.knows(trial.task):
            return f"trial {trial.index} done"
        hypothesis, share = self._learner.best(trial.task)
        shown = HypothesisSummary.of(hypothesis.describe()).goal_words()
        return (f"trial {trial.index} done; best hypothesis for {trial.task}: "
                f"[{hypothesis.executable}] {shown}, posterior share {share:.2f}")

    def _event(self, event: Event) -> None:
        self._events.append(event)
        if self._log is not None:
            self._log(event)
        if self.video is not None:
            self._caption(event)

    def _caption(self, event: Event) -> None:
        captions = self.video.captions
        captions.show(event)
        task = self._open.task if self._open is not None else None
        if task is not None and self._learner.knows(task):
            # What Leo would do here, and how sure it would be: a pair that matches its cues.
            hypothesis, confidence = self._learner.choose(task, self.agent.beliefs())
            goal = HypothesisSummary.of(hypothesis.describe()).goal
            shown = " & ".join(" ".join(b.values()) for b in goal if b) or "just do it"
            captions.hypothesis = f"{task}: {hypothesis.executable} until {shown}"
            captions.confidence = confidence


def _rounded(value: float | None) -> float | None:
    return None if value is None else round(value, 4)
