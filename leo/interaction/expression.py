"""Leo's expressions that are built from the home keyframe: ears back, upright, hand to ear.

The gestures of control/ are posed from a start posture; these return Leo part of the way home
(the ears, the torso after a lean), and list the ways the hand-to-ear cue may be performed.
"""

from __future__ import annotations

from collections.abc import Callable

import mujoco
import numpy as np

from control import gestures as g
from control.errors import ControlError
from description.joints import JOINT_GROUPS
from leo.sim.body import Body

HAND_TO_EAR_LEAN = 0.12
"""Forward lean of the torso while the hand is at the ear (rad)."""
EARS = ("ear_yaw_l", "ear_pitch_l", "ear_yaw_r", "ear_pitch_r")

Way = tuple[str, Callable[[], list[g.Gesture]]]
"""How a cue is performed (in words, for the transcript) and its gestures, posed when asked."""


def ears_back(model: mujoco.MjModel, qpos: np.ndarray) -> g.Gesture:
    """The ears back to the home keyframe."""
    return g.joint_gesture("ears back", model, qpos, [g.home(model, EARS)])


def upright(model: mujoco.MjModel, qpos: np.ndarray) -> g.Gesture:
    """Ears, torso and shoulders back to the home keyframe, after a lean."""
    pose = g.home(model, (*EARS, *g.LEAN_JOINTS))
    return g.joint_gesture("upright", model, qpos, [pose])


def hand_to_ear(body: Body, model: mujoco.MjModel, qpos: np.ndarray) -> str | None:
    """Perform the hand-to-ear cue the first way Leo can plan and move through safely
    (:func:`hand_to_ear_ways`); returns how, if not the first way (None for the first)."""
    for number, (how, gestures) in enumerate(hand_to_ear_ways(model, qpos)):
        try:
            body.perform(gestures())
        except ControlError:
            continue
        return how if number else None
    return "could not be performed in any way"


def hand_to_ear_ways(model: mujoco.MjModel, qpos: np.ndarray) -> list[Way]:
    """The ways to perform the hand-to-ear cue, in the order to try them: the right hand, then
    the left, each from the current posture, then with the head back to the teacher (a head
    turned to a far button takes the ear out of reach), each with the forward lean, then
    without it (a leaning hand may brush an outer button); else the lean alone, without an arm.

    ``qpos`` is the live state (``data.qpos``): each way is posed from it when it is tried.
    """
    facing = g.home(model, ("torso_yaw", "torso_roll", *JOINT_GROUPS["neck"]))
    arms = g.home(model, (*g.arm_joints("l"), *g.arm_joints("r")))

    def way(side: str, turn: bool, lean: bool) -> Callable[[], list[g.Gesture]]:
        def gestures() -> list[g.Gesture]:
            start = qpos.copy()
            for joint, value in ({**arms, **facing} if turn else {}).items():
                start[model.joint(joint).qposadr[0]] = value
            other = "l" if side == "r" else "r"
            found = [g.hand_to_ear(model, start, side)]
            if lean:
                found.append(g.lean_forward(model, start, HAND_TO_EAR_LEAN, (other,)))
            if turn:
                found.append(g.joint_gesture("faces the teacher", model, qpos, [facing]))
            return found
        return gestures

    ways: list[Way] = [
        (f"with the {'right' if side == 'r' else 'left'} hand"
         + (", facing the teacher" if turn else "") + ("" if lean else ", not leaning"),
         way(side, turn, lean))
        for side in ("r", "l") for turn in (False, True) for lean in (True, False)
    ]
    ways.append(("without the arm: neither hand can reach an ear",
                 lambda: [g.lean_forward(model, qpos, HAND_TO_EAR_LEAN)]))
    return ways
