"""Leo's gesture library: presses, points, gaze shifts and facial and ear expressions.

A gesture is a list of joint-space keyframes on a joint subset. Task-space gestures (press,
point, gaze, hand to ear) solve their keyframes with the IK (`control.ik`) from the current
posture; expressions are joint keyframes directly. `motion` times gestures with ruckig
(`control.trajectory`) and runs them in parallel on disjoint joint sets (gaze while pressing,
ears while nodding); the runner then tracks that motion in physics, so a button moves only
because the fingertip pushes it.

Every gesture function takes the scene's model and a joint vector (`data.qpos`); it reads them
and never writes. Bad targets raise before anything moves.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from control import ik
from control.collision import check_path
from control.errors import InvalidTargetError, UnknownButtonError
from control.limits import N_JOINTS, joint_limits
from control.trajectory import Motion, Part, plan
from description.joints import GROUP_OF, JOINT_GROUPS, arm_joints, hand_joints
from description.scene import PLUNGER_TRAVEL, button_part

UP = np.array([0.0, 0.0, 1.0])
"""The world's vertical."""
PRESS_OVERTRAVEL = 0.002
"""How far below the fully pressed cap top the fingertip aims (m), so the press bottoms out."""
APPROACH_HEIGHT = 0.04
"""Height above the cap top from which the fingertip descends (m)."""
CONTACT_HEIGHT = 0.004
"""Height above the cap top where the fast approach stops and the press stroke starts (m)."""
CAP_RADIUS = 0.017
"""Radius of a button's cap (m)."""
PRESS_HOLD = 0.15
"""Time the cap is held down (s)."""
POINT_REACH = 0.24
"""Distance from the shoulder to the fingertip along the pointing ray (m): the arm out."""
MIN_POINT_DISTANCE = 0.15
"""Targets nearer the shoulder than this (m) are touched, not pointed at."""
FIST: dict[str, float] = {
    "thumb_abduct": 0.9, "thumb_flex": 1.2, "middle_flex": 1.4, "middle_curl": 1.5,
    "ring_flex": 1.4, "ring_curl": 1.5,
}
"""The fingers curled away so only the index touches or points."""
PERK_EARS = {"ear_pitch_l": 0.6, "ear_pitch_r": 0.6, "ear_yaw_l": 0.2, "ear_yaw_r": 0.2}
"""Ears pricked: tips up and forward (positive ear pitch raises a tip, positive yaw turns it
forward)."""
DROOP_EARS = {"ear_pitch_l": -0.7, "ear_pitch_r": -0.7, "ear_yaw_l": -0.2, "ear_yaw_r": -0.2}
"""Ears drooping: tips down and back."""


def _mouth_curve(angle: float) -> dict[str, float]:
    """The side lips turned about the mouth corners' raise axes by `angle` (rad; positive up),
    so that with the corners raised as far the mouth is one curved line."""
    return {"lip_upper_l": angle, "lip_upper_r": angle, "lip_lower_l": -angle,
            "lip_lower_r": -angle}


EXPRESSIONS: dict[str, dict[str, float]] = {
    "neutral": {j: 0.0 for g in ("brows", "mouth") for j in JOINT_GROUPS[g]}
    | {"lid_upper_l": 0.0, "lid_upper_r": 0.0, "lid_lower_l": 0.0, "lid_lower_r": 0.0}
    | {"ear_pitch_l": 0.1, "ear_pitch_r": 0.1, "ear_yaw_l": 0.0, "ear_yaw_r": 0.0},
    "happy": {
        **_mouth_curve(0.3), "corner_raise_l": 0.32, "corner_raise_r": 0.32,
        "corner_pull_l": 0.05, "corner_pull_r": 0.05,
        "brow_inner_l": 0.15, "brow_inner_r": 0.15, "brow_outer_l": 0.15, "brow_outer_r": 0.15,
        "lid_lower_l": 0.3, "lid_lower_r": 0.3, "ear_pitch_l": 0.45, "ear_pitch_r": 0.45,
        "ear_yaw_l": 0.15, "ear_yaw_r": 0.15, "jaw": 0.03, "snout": 0.12,
    },
    "sad": {
        **_mouth_curve(-0.3), "corner_raise_l": -0.32, "corner_raise_r": -0.32,
        "brow_inner_l": 0.4, "brow_inner_r": 0.4, "brow_outer_l": -0.3, "brow_outer_r": -0.3,
        "lid_upper_l": 0.4, "lid_upper_r": 0.4, "ear_pitch_l": -0.6, "ear_pitch_r": -0.6,
        "ear_yaw_l": -0.25, "ear_yaw_r": -0.25, "lip_lower_c": 0.1,
    },
    "surprise": {
        "brow_inner_l": 0.45, "brow_inner_r": 0.45, "brow_outer_l": 0.45, "brow_outer_r": 0.45,
        "lid_upper_l": -0.25, "lid_upper_r": -0.25, "lid_lower_l": -0.2, "lid_lower_r": -0.2,
        "jaw": 0.35, "lip_upper_c": 0.15, "ear_pitch_l": 0.5, "ear_pitch_r": 0.5,
        "ear_yaw_l": 0.1, "ear_yaw_r": 0.1,
    },
    "uncertain": {
        "brow_inner_l": 0.35, "brow_inner_r": 0.1, "brow_outer_l": -0.2, "brow_outer_r": 0.2,
        "corner_raise_l": -0.2, "corner_raise_r": 0.12, "corner_pull_l": -0.15,
        "lip_upper_l": -0.2, "lip_lower_l": 0.2, "lip_upper_r": 0.12, "lip_lower_r": -0.12,
        "ear_pitch_l": 0.3, "ear_pitch_r": -0.4, "ear_yaw_l": 0.2, "ear_yaw_r": -0.2,
        "lid_upper_l": 0.25, "lid_upper_r": 0.1,
    },
    "attentive": {
        "brow_inner_l": 0.45, "brow_inner_r": 0.45, "brow_outer_l": -0.05, "brow_outer_r": -0.05,
        "lid_upper_l": -0.25, "lid_upper_r": -0.25, "lid_lower_l": -0.1, "lid_lower_r": -0.1,
        "ear_pitch_l": 0.3, "ear_pitch_r": 0.3, "ear_yaw_l": 0.55, "ear_yaw_r": 0.55,
        "jaw": 0.06, "lip_upper_c": 0.08,
    },
}
"""Facial expressions: target values of brows, lids, ears and mouth (unnamed joints hold).

Signs: positive brows, lips (upper), corner raise and snout go up; positive lower lips and jaw go
down (open); positive corner pull draws the corner back and out; positive lids close."""
NOD_DEPTH = {"subtle": 0.1, "full": 0.22}
"""How far neck pitch and head pitch each dip in a nod (rad)."""
SHAKE_ANGLE = 0.25
"""Neck yaw amplitude of a head shake (rad)."""
LEAN_ANGLE = 0.2
"""Torso pitch of a forward lean (rad)."""
HAND_TO_EAR = (0.02, 0.12, 0.03)
"""Palm position beside the ear in the head's frame (m, Leo's left; y mirrored for the right)."""
GAZE_HEAD_SHARE = 0.25
"""Weight of the head's own aim in a gaze, relative to the eyes': eyes lead, the neck follows."""


@dataclass(frozen=True)
class Keyframe:
    """Positions of a gesture's joints, reached at rest, then held for `hold` seconds."""

    q: np.ndarray
    hold: float = 0.0


@dataclass(frozen=True)
class Gesture:
    """Keyframes on a joint subset, started `start` seconds into the motion they join."""

    name: str
    joints: tuple[str, ...]
    keyframes: tuple[Keyframe, ...]
    start: float = 0.0
    allowed: tuple[tuple[str, str], ...] = ()
    """Geom pairs that may touch on the way (a pressing fingertip and its cap)."""

    def at(self, start: float) -> Gesture:
        """The same gesture, started `start` seconds in."""
        return Gesture(self.name, self.joints, self.keyframes, start, self.allowed)

    def final(self) -> dict[str, float]:
        """Joint values at the end of the gesture."""
        return dict(zip(self.joints, self.keyframes[-1].q.tolist(), strict=True))


def motion(model: mujoco.MjModel, qpos: np.ndarray, gestures: Sequence[Gesture]) -> Motion:
    """Time gestures with ruckig and run them in parallel on Leo's body held at `qpos`.

    Gestures on the same joints must follow each other (set their `start` with `Gesture.at`).
    The whole path is checked at the control rate before it is returned: a motion that would
    bring Leo into contact with the world or itself (other than a gesture's `allowed` pairs)
    raises CollisionError.
    """
    limits = joint_limits(model)
    base = np.asarray(qpos[:N_JOINTS], dtype=float)
    held = base.copy()
    parts = []
    for gesture in sorted(gestures, key=lambda g: g.start):
        sub = limits.subset(gesture.joints)
        # A joint resting on its stop may read a hair outside its range.
        waypoints = np.clip([k.q for k in gesture.keyframes], sub.lower, sub.upper)
        trajectory = plan(
            held[sub.joints], waypoints, sub, hold=[k.hold for k in gesture.keyframes]
        )
        held[sub.joints] = trajectory.q_end
        parts.append(Part(trajectory, gesture.start))
    planned = Motion(base, parts)
    allowed = [pair for gesture in gestures for pair in gesture.allowed]
    what = " + ".join(gesture.name for gesture in gestures)
    check_path(model, planned, qpos, allowed, what)
    return planned


def _joint_ids(model: mujoco.MjModel, joints: Sequence[str]) -> np.ndarray:
    return np.array([model.joint(j).qposadr[0] for j in joints])


def _checked_qpos(model: mujoco.MjModel, qpos: np.ndarray) -> np.ndarray:
    q = np.array(qpos, dtype=float)
    if q.shape != (model.nq,) or not np.all(np.isfinite(q)):
        raise InvalidTargetError(f"joint state must be {model.nq} finite numbers")
    return q


def _point(value: Sequence[float] | np.ndarray, what: str) -> np.ndarray:
    p = np.asarray(value, dtype=float).reshape(-1)
    if p.shape != (3,) or not np.all(np.isfinite(p)):
        raise InvalidTargetError(f"{what} must be 3 finite numbers, got {np.asarray(value)}")
    return p


def joint_gesture(
    name: str, model: mujoco.MjModel, qpos: np.ndarray, poses: Sequence[Mapping[str, float]],
    holds: Sequence[float] | None = None,
) -> Gesture:
    """A gesture through joint poses (joint -> value), each reached from the previous one.

    Joints a pose leaves out keep their previous value; values are clipped to the joint range.
    """
    joints = tuple(dict.fromkeys(j for pose in poses for j in pose))
    unknown = [j for j in joints if j not in GROUP_OF]
    if unknown:
        raise InvalidTargetError(f"{name}: not Leo's joints: {unknown}")
    ids = _joint_ids(model, joints)
    low, high = model.jnt_range[[model.joint(j).id for j in joints]].T
    q = np.array(qpos, dtype=float)[ids]
    frames = []
    for i, pose in enumerate(poses):
        q = q.copy()
        for j, value in pose.items():
            q[joints.index(j)] = value
        if not np.all(np.isfinite(q)):
            raise InvalidTargetError(f"{name}: pose {i} is not finite")
        hold = holds[i] if holds is not None else 0.0
        frames.append(Keyframe(np.clip(q, low, high), hold))
    return Gesture(name, joints, tuple(frames))


def _ik_gesture(
    name: str, model: mujoco.MjModel, solver: ik.IK, frames: Sequence[tuple[np.ndarray, float]]
) -> Gesture:
    ids = _joint_ids(model, solver.joints)
    keyframes = tuple(Keyframe(q[ids].copy(), hold) for q, hold in frames)
    return Gesture(name, solver.joints, keyframes)


# Pressing.


def button_count(model: mujoco.MjModel) -> int:
    """How many buttons the scene has."""
    n = 0
    while mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, button_part(n, "cap_top")) >= 0:
        n += 1
    return n


def cap_top(model: mujoco.MjModel, qpos: np.ndarray, button: int) -> np.ndarray:
    """World position of a button's cap top centre at rest (plunger up)."""
    n = button_count(model)
    if not isinstance(button, int | np.integer) or not 0 <= button < n:
        raise UnknownButtonError(button, n)
    data = mujoco.MjData(model)
    data.qpos[:] = qpos
    data.qpos[model.joint(button_part(button, "plunger")).qposadr[0]] = 0.0
    mujoco.mj_kinematics(model, data)
    return data.site(button_part(button, "cap_top")).xpos.copy()


def _button_at(model: mujoco.MjModel, qpos: np.ndarray, point: np.ndarray) -> int | None:
    """The button whose cap top is within a cap radius (horizontally) of a point, if any."""
    for i in range(button_count(model)):
        if np.linalg.norm(cap_top(model, qpos, i)[:2] - point[:2]) < CAP_RADIUS:
            return i
    return None


def nearer_hand(model: mujoco.MjModel, qpos: np.ndarray, point: np.ndarray) -> str:
    """The side ("l" or "r") whose shoulder is nearer a point; Leo's right on a tie."""
    data = mujoco.MjData(model)
    data.qpos[:] = qpos
    mujoco.mj_kinematics(model, data)
    d = {s: np.linalg.norm(data.body(f"shoulder_pitch_{s}_link").xpos - point) for s in "lr"}
    return "l" if d["l"] < d["r"] - 1e-6 else "r"


def _fist(side: str, qpos: np.ndarray, model: mujoco.MjModel, index: float = 0.0) -> np.ndarray:
    q = np.array(qpos, dtype=float)
    for name, value in FIST.items():
        q[model.joint(f"{name}_{side}").qposadr[0]] = value
    for name in ("index_flex", "index_curl"):
        q[model.joint(f"{name}_{side}").qposadr[0]] = index
    return q


def _hand_avoidance(
    model: mujoco.MjModel, side: str, spare: str | None = None
) -> list[tuple[tuple[str, ...], tuple[str, ...]]]:
    """Hand against the table, the buttons, the body, the head, the ears and the other arm; the
    index may touch button `spare`."""
    hand = ik.hand_geoms(model, side)
    world = ik.obstacle_geoms(model)
    others = tuple(g for g in world if spare is None or not g.startswith(spare))
    other_arm = ik.arm_geoms(model, "r" if side == "l" else "l")
    pairs = [(hand, others), (hand, (*ik.body_geoms(model), *other_arm))]
    if spare is not None:
        not_index = tuple(g for g in hand if not g.startswith("index"))
        pairs.append((not_index, tuple(g for g in world if g.startswith(spare))))
    return pairs


def press(
    model: mujoco.MjModel, qpos: np.ndarray, button: int | Sequence[float],
    options: ik.IKOptions | None = None,
) -> Gesture:
    """Press a button with the nearer index finger: from above, through the travel, and back.

    `button` is a slot index or a cap-top position (world, m). Keyframes: lift the hand and curl
    the other fingers, hover over the cap, descend to just above it, press to
    `PLUNGER_TRAVEL + PRESS_OVERTRAVEL` below the cap top and hold, rise back over the cap,
    return to the start posture.
    """
    q0 = _checked_qpos(model, qpos)
    if isinstance(button, int | np.integer):
        top = cap_top(model, q0, int(button))
    else:
        top = _point(button, "cap pose")
        button = _button_at(model, q0, top)
    side = nearer_hand(model, q0, top)
    tip = f"index_tip_{side}"
    joints = (*arm_joints(side), f"index_flex_{side}", f"index_curl_{side}")
    start = _fist(side, q0, model)
    spare = None if button is None else button_part(button, "")
    solver = ik.IK(model, start, joints, _hand_avoidance(model, side, spare), options)
    down = -UP

    def at(height: float, tol_mm: float = 1.0) -> list[ik.Target]:
        return [ik.reach(tip, top + height * UP, tol_mm=tol_mm), ik.align(tip, down)]

    tip_start = _site_pos(model, start, tip)
    lift = solver.solve([ik.reach(tip, tip_start + APPROACH_HEIGHT * UP, tol_mm=10.0)], "lift")
    label = f"button {button}" if button is not None else f"the cap at {np.round(top, 3).tolist()}"
    hover = solver.solve(at(APPROACH_HEIGHT), f"hover over {label}")
    contact = solver.solve(at(CONTACT_HEIGHT), f"reach {label}")
    pushed = solver.solve(at(-PLUNGER_TRAVEL - PRESS_OVERTRAVEL), f"press {label}")
    hand = (*joints, *(f"{j}_{side}" for j in FIST))
    frames = [(lift, 0.0), (hover, 0.0), (contact, 0.0), (pushed, PRESS_HOLD), (contact, 0.0),
              (hover, 0.0), (start, 0.0)]
    ids = _joint_ids(model, hand)
    keyframes = [Keyframe(q[ids].copy(), hold) for q, hold in frames]
    back = Keyframe(np.asarray(q0, dtype=float)[ids], 0.0)
    allowed = ()
    if button is not None:
        allowed = ((f"index_tip_{side}_collision", button_part(button, "cap")),)
    return Gesture("press", hand, (*keyframes, back), allowed=allowed)


def _site_pos(model: mujoco.MjModel, qpos: np.ndarray, site: str) -> np.ndarray:
    data = mujoco.MjData(model)
    data.qpos[:] = qpos
    mujoco.mj_kinematics(model, data)
    return data.site(site).xpos.copy()


# Pointing and gaze.


def point(
    model: mujoco.MjModel, qpos: np.ndarray, target: Sequence[float], hold: float = 0.8,
    options: ik.IKOptions | None = None,
) -> Gesture:
    """Point the nearer index finger at a world point, arm out, hold, and return."""
    q0 = _checked_qpos(model, qpos)
    goal = _point(target, "point target")
    side = nearer_hand(model, q0, goal)
    tip = f"index_tip_{side}"
    start = _fist(side, q0, model)
    solver = ik.IK(model, start, arm_joints(side), _hand_avoidance(model, side), options)
    shoulder = _body_pos(model, q0, f"shoulder_pitch_{side}_link")
    ray = goal - shoulder
    distance = float(np.linalg.norm(ray))
    if distance < MIN_POINT_DISTANCE:
        raise InvalidTargetError(f"point target {goal.tolist()} is too close to point at")
    out = shoulder + min(POINT_REACH, 0.6 * distance) * ray / distance
    aimed = solver.solve(
        [ik.look_at(tip, goal, tol_deg=0.5), ik.reach(tip, out, cost=0.2, tol_mm=50.0)],
        f"point at {np.round(goal, 3).tolist()}",
    )
    hand = (*arm_joints(side), *hand_joints(side))
    ids = _joint_ids(model, hand)
    return Gesture(
        "point", hand,
        (Keyframe(aimed[ids], hold), Keyframe(np.asarray(q0, dtype=float)[ids])),
    )


def _body_pos(model: mujoco.MjModel, qpos: np.ndarray, body: str) -> np.ndarray:
    data = mujoco.MjData(model)
    data.qpos[:] = qpos
    mujoco.mj_kinematics(model, data)
    return data.body(body).xpos.copy()


GAZE_JOINTS = (*JOINT_GROUPS["neck"], *JOINT_GROUPS["eyes"])
"""The joints a gaze shift moves: the eyes lead, the neck follows."""


def _gaze_targets(goal: np.ndarray) -> list[ik.Target]:
    return [
        ik.look_at("gaze_l", goal, tol_deg=0.3),
        ik.look_at("gaze_r", goal, tol_deg=0.3),
        ik.look_at("head_gaze", goal, cost=GAZE_HEAD_SHARE, required=False),
    ]


def look_at(
    model: mujoco.MjModel, qpos: np.ndarray, target: Sequence[float], hold: float = 0.0,
    options: ik.IKOptions | None = None,
) -> Gesture:
    """Turn both eyes' lines of sight onto a world point; the neck helps for far targets."""
    return glance(model, qpos, [target], 1, hold, options, name="look")


def glance(
    model: mujoco.MjModel, qpos: np.ndarray, targets: Sequence[Sequence[float]], times: int = 1,
    hold: float = 0.3, options: ik.IKOptions | None = None, name: str = "glance",
) -> Gesture:
    """Look from target to target, `times` rounds, resting `hold` seconds on each."""
    q0 = _checked_qpos(model, qpos)
    goals = [_point(t, "gaze target") for t in targets]
    if times < 1 or not goals:
        raise InvalidTargetError(f"{name}: need at least one target and one round")
    solver = ik.IK(model, q0, GAZE_JOINTS, (), options)
    solved = [solver.solve(_gaze_targets(g), f"look at {np.round(g, 3).tolist()}") for g in goals]
    return _ik_gesture(name, model, solver, [(q, hold) for _ in range(times) for q in solved])


def teacher_face(data: mujoco.MjData) -> np.ndarray:
    """World position of the teacher's face (the `teacher_face` site)."""
    return data.site("teacher_face").xpos.copy()


def eye_contact(model: mujoco.MjModel, data: mujoco.MjData, hold: float = 0.0) -> Gesture:
    """Look the teacher in the face."""
    return look_at(model, data.qpos, teacher_face(data), hold)


# Expressions and body language.


def nod(model: mujoco.MjModel, qpos: np.ndarray, style: str = "subtle") -> Gesture:
    """Dip the head (neck and head pitch) and bring it back; "subtle" or "full"."""
    if style not in NOD_DEPTH:
        raise InvalidTargetError(f"nod style {style!r}: choose one of {sorted(NOD_DEPTH)}")
    q = _current(model, qpos, ("neck_pitch", "head_pitch"))
    depth = NOD_DEPTH[style]
    down = {j: v + depth for j, v in q.items()}
    return joint_gesture(f"{style} nod", model, qpos, [down, q])


def shake(model: mujoco.MjModel, qpos: np.ndarray, times: int = 2) -> Gesture:
    """Shake the head (neck yaw) side to side `times` times and come back."""
    yaw = _current(model, qpos, ("neck_yaw",))["neck_yaw"]
    poses = [{"neck_yaw": yaw + s * SHAKE_ANGLE} for _ in range(times) for s in (1, -1)]
    return joint_gesture("shake", model, qpos, [*poses, {"neck_yaw": yaw}])


def perk_ears(model: mujoco.MjModel, qpos: np.ndarray) -> Gesture:
    """Prick both ears up and forward."""
    return joint_gesture("perk ears", model, qpos, [PERK_EARS])


def droop_ears(model: mujoco.MjModel, qpos: np.ndarray) -> Gesture:
    """Let both ears droop down and back."""
    return joint_gesture("droop ears", model, qpos, [DROOP_EARS])


def lean_forward(
    model: mujoco.MjModel, qpos: np.ndarray, angle: float = LEAN_ANGLE,
    sides: Sequence[str] = ("l", "r"),
) -> Gesture:
    """Lean the torso forward to `angle` from the `home` posture, the shoulders of `sides`
    turning back by as much so those hands stay clear (leave out a side whose arm another
    gesture is moving). The posture is absolute: leaning again from a lean leans no further."""
    joints = ("torso_pitch", *(f"shoulder_pitch_{side}" for side in sides))
    lean = {j: v + angle for j, v in home(model, joints).items()}
    return joint_gesture("lean forward", model, qpos, [lean])


LEAN_JOINTS = ("torso_pitch", "shoulder_pitch_l", "shoulder_pitch_r")
"""The joints a lean moves off `home`."""


def is_upright(model: mujoco.MjModel, qpos: np.ndarray, tolerance: float = 0.01) -> bool:
    """Whether the torso and shoulders are within `tolerance` (rad) of `home` (not leaning)."""
    now = _current(model, qpos, LEAN_JOINTS)
    return all(abs(now[j] - v) <= tolerance for j, v in home(model, LEAN_JOINTS).items())


def home(model: mujoco.MjModel, joints: Sequence[str]) -> dict[str, float]:
    """The `home` keyframe's values of some joints."""
    ready = model.key("home").qpos
    return {j: float(ready[model.joint(j).qposadr[0]]) for j in joints}


def blink(model: mujoco.MjModel, qpos: np.ndarray) -> Gesture:
    """Close and reopen both eyes' lids."""
    lids = _current(model, qpos, JOINT_GROUPS["eyelids"])
    closed = {"lid_upper_l": 1.05, "lid_upper_r": 1.05, "lid_lower_l": 0.45, "lid_lower_r": 0.45}
    return joint_gesture("blink", model, qpos, [closed, lids])


def expression(model: mujoco.MjModel, qpos: np.ndarray, name: str) -> Gesture:
    """Take a facial expression (`EXPRESSIONS`): brows, lids, ears and mouth."""
    if name not in EXPRESSIONS:
        raise InvalidTargetError(f"unknown expression {name!r}; known: {sorted(EXPRESSIONS)}")
    pose = dict(EXPRESSIONS["neutral"]) | EXPRESSIONS[name]
    return joint_gesture(name, model, qpos, [pose])


def hand_to_ear(
    model: mujoco.MjModel, qpos: np.ndarray, side: str = "r", hold: float = 1.0,
    options: ik.IKOptions | None = None,
) -> Gesture:
    """Cup a hand behind the ear ("I did not catch that"), hold, and bring it back."""
    if side not in ("l", "r"):
        raise InvalidTargetError(f"side must be 'l' or 'r', not {side!r}")
    q0 = _checked_qpos(model, qpos)
    data = mujoco.MjData(model)
    data.qpos[:] = q0
    mujoco.mj_kinematics(model, data)
    head = data.body("head_pitch_link")
    lateral = 1.0 if side == "l" else -1.0
    goal = head.xpos + head.xmat.reshape(3, 3) @ np.array(HAND_TO_EAR) * (1.0, lateral, 1.0)
    cupped = _fist(side, q0, model, index=0.6)
    solver = ik.IK(model, cupped, arm_joints(side), _hand_avoidance(model, side), options)
    near = solver.solve([ik.reach(f"palm_{side}", goal, tol_mm=25.0)], "hand to ear")
    hand = (*arm_joints(side), *hand_joints(side))
    ids = _joint_ids(model, hand)
    return Gesture("hand to ear", hand, (Keyframe(near[ids], hold), Keyframe(q0[ids])))


def _current(model: mujoco.MjModel, qpos: np.ndarray, joints: Sequence[str]) -> dict[str, float]:
    q = _checked_qpos(model, qpos)
    return {j: float(q[model.joint(j).qposadr[0]]) for j in joints}
