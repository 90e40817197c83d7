"""The teacher across the table: a body that points, and the teachers that choose its words.

A :class:`Teacher` is any policy that hears Leo and chooses the next utterance from a
:class:`TeacherView` of the trial (its transcript, the world as perceived, a pending question or
feedback); the live session's ``teach`` lets one speak until it returns None. The scripted
teacher says a trial's ``say`` list. The automatic teacher of ``feedback = "auto"`` judges the
world against the scenario's ground-truth goal after Leo's attempt: "Good!", or "Not quite" and
then it leads Leo through what remains, pointing at each button still wrong and asking Leo to
press it, and closes with "Good!".
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import mujoco
import numpy as np

from description.scene import button_part
from leo.interaction.answers import goal_answer
from leo.scenarios.scenario import Trial
from leo.sim.world import World
from leo.vocabulary.dialog import phrase
from leo.vocabulary.goal import GoalSpec
from leo.vocabulary.transcript import Event
from leo.vocabulary.utterance import Utterance

if TYPE_CHECKING:
    from learning.questions.question import Question

_REST_QUAT = np.array([np.cos(np.pi / 4), 0.0, np.sin(np.pi / 4), 0.0])  # arm hangs down


class TeacherBody:
    """The teacher's mocap head and pointing arm in one trial's world.

    The head's face looks along its body's -x axis; the arm's pointing ray is its x axis.
    ``pointing_error`` (degrees) turns every pointing ray off the target, towards a side
    drawn from ``seed`` each time, as a sloppy teacher points: the angle between the ray and
    the line from the fingertip to the target is the error (as a person's pointing error is
    measured, from the hand).
    """

    def __init__(self, world: World, pointing_error: float = 0.0, seed: int = 0) -> None:
        self._data = world.data
        self._world = world
        self.pointing_error = pointing_error
        self._rng = np.random.default_rng(seed)
        self._arm = world.model.body("teacher_arm").mocapid[0]
        self._head = world.model.body("teacher_head").mocapid[0]
        self.rest()

    def point_at(self, button: int) -> None:
        """Aim the arm's ray at a button's cap, and look at it."""
        target = self._data.site(button_part(button, "cap_top")).xpos.copy()
        ray = target - self._data.mocap_pos[self._arm]
        if self.pointing_error:
            ray = self._off_target(ray, np.radians(self.pointing_error),
                                   self._rng.uniform(0, 2 * np.pi))
        self._data.mocap_quat[self._arm] = _quat_x_towards(ray)
        self._look_at(target)

    def _off_target(self, ray: np.ndarray, error: float, side: float) -> np.ndarray:
        """The arm's direction whose ray misses the target (``ray`` from the shoulder) by the
        angle ``error`` seen from the fingertip, towards ``side`` (bisection on the turn at
        the shoulder, which is smaller: the fingertip is nearer the target)."""
        reach = float(self._world.model.site("teacher_fingertip").pos[0])
        low, high = 0.0, error
        for _ in range(40):
            turn = (low + high) / 2
            direction = _turned(ray, turn, side)
            to_target = ray - reach * direction
            seen = np.arccos(np.clip(direction @ to_target / np.linalg.norm(to_target), -1, 1))
            low, high = (turn, high) if seen < error else (low, turn)
        return _turned(ray, (low + high) / 2, side) * np.linalg.norm(ray)

    def rest(self) -> None:
        """Let the arm hang by the teacher's side and look at Leo's face."""
        self._data.mocap_quat[self._arm] = _REST_QUAT
        self._look_at(self._data.site("head_gaze").xpos.copy())

    def _look_at(self, target: np.ndarray) -> None:
        away = self._data.mocap_pos[self._head] - target
        self._data.mocap_quat[self._head] = _quat_x_towards(away)
        mujoco.mj_kinematics(self._world.model, self._data)


def _turned(direction: np.ndarray, angle: float, about: float) -> np.ndarray:
    """A direction turned ``angle`` off itself, towards the side at angle ``about`` around it."""
    d = direction / np.linalg.norm(direction)
    side = np.cross(d, [0.0, 0.0, 1.0])
    side /= np.linalg.norm(side)
    up = np.cross(side, d)
    off = np.cos(about) * side + np.sin(about) * up
    return np.cos(angle) * d + np.sin(angle) * off


def _quat_x_towards(direction: np.ndarray) -> np.ndarray:
    """A quaternion (wxyz) turning the x axis onto a direction, with no roll."""
    d = direction / np.linalg.norm(direction)
    yaw = np.arctan2(d[1], d[0])
    pitch = -np.arcsin(d[2])
    qz = np.array([np.cos(yaw / 2), 0.0, 0.0, np.sin(yaw / 2)])
    qy = np.array([np.cos(pitch / 2), 0.0, np.sin(pitch / 2), 0.0])
    quat = np.zeros(4)
    mujoco.mju_mulQuat(quat, qz, qy)
    return quat


@dataclass(frozen=True)
class TeacherView:
    """What a teacher perceives of the trial before it speaks."""

    events: list[Event]
    """The transcript of this trial so far."""
    beliefs: list[dict[str, str]]
    """The world as perceived now: one feature dict per button, in slot order."""
    question: str | None
    """The question Leo is waiting on, if any."""
    feedback_pending: bool
    """Whether Leo executed a task and waits for "Good!" or "Not quite"."""
    asked: Question | None = None
    """The learner's question behind ``question`` (what it is about), for a teacher that
    answers from a ground truth."""


class Teacher(Protocol):
    """A policy that hears Leo and chooses the teacher's next utterance."""

    def next_utterance(self, view: TeacherView) -> Utterance | None:
        """The next thing to say, or None: nothing more this trial."""
        ...


class ScriptedTeacher:
    """Says a trial's ``say`` list in order, whatever Leo does; a question of Leo's it answers
    with the trial's next ``answers`` item, else from ``goal`` (the ground truth, for
    ``feedback = "auto"``), else not at all (None: Leo waits, then acts on its best guess)."""

    def __init__(self, trial: Trial, goal: GoalSpec | None = None) -> None:
        self._lines = iter(trial.say)
        self._answers = iter(trial.answers)
        self._goal = goal

    def next_utterance(self, view: TeacherView) -> Utterance | None:
        if view.question is not None:
            answer = next(self._answers, None)
            if answer is None and self._goal is not None and view.asked is not None:
                truth = goal_answer(self._goal, view.asked, view.beliefs)
                answer = None if truth is None else phrase(truth)
            return None if answer is None else Utterance(answer)
        return next(self._lines, None)


class AutoTeacher:
    """The automatic teacher of one attempt: judges, then leads Leo through what remains.

    It has nothing to say unless Leo waits for feedback on an attempt when it is first asked;
    then it judges the world after each of Leo's turns and returns None once it has closed with
    "Good!". A button that stays wrong after ``max_asks`` requests is given up on, so a faulty
    button cannot loop forever.
    """

    def __init__(
        self, goal: GoalSpec, max_asks: int = 3, start: Sequence[str] | None = None
    ) -> None:
        self.goal = goal
        self.max_asks = max_asks
        self.start = tuple(start) if start is not None else None
        """The buttons' states at the start of the trial: a button the goal is not about that
        Leo changed is led back (None: not judged)."""
        self.led = False
        self._asks: dict[int, int] = {}
        self._started = False
        self._done = False

    def next_utterance(self, view: TeacherView) -> Utterance | None:
        """What the teacher says next, judging the world as it is now."""
        if view.question is not None and view.asked is not None:
            truth = goal_answer(self.goal, view.asked, view.beliefs)
            return None if truth is None else Utterance(phrase(truth))
        if not self._started:
            self._started = True
            self._done = not view.feedback_pending
        return None if self._done else self._judge(view.beliefs)

    def _judge(self, beliefs: Sequence[dict[str, str]]) -> Utterance:
        wrong = self.goal.remaining(beliefs)
        if self.start is not None:
            wrong += self.goal.changed_wrongly(beliefs, self.start)
        remaining = [i for i in wrong if self._asks.get(i, 0) < self.max_asks]
        if not self.led and remaining:
            self.led = True
            return Utterance("Not quite")
        if remaining:
            button = remaining[0]
            self._asks[button] = self._asks.get(button, 0) + 1
            return Utterance("Press this", point=button)
        self._done = True
        return Utterance("Good!")
