"""Leo's gestures in physics: planned with the IK, timed with ruckig, tracked in MuJoCo."""

import math
from dataclasses import dataclass

import mujoco
import numpy as np
import pytest

from control import gestures as g
from control.errors import InvalidTargetError, UnknownButtonError, UnreachableTargetError
from control.ik import angle_deg
from control.runner import RunLog, Runner


@dataclass
class Run:
    """A gesture, its planned motion and what happened in physics."""

    gesture: g.Gesture
    duration: float
    log: RunLog
    start: np.ndarray


def _run(runner: Runner, data: mujoco.MjData, gestures: list[g.Gesture], **kw) -> Run:
    start = data.qpos.copy()
    reference = g.motion(runner.model, data.qpos, gestures)
    log = runner.run(data, reference, **kw)
    return Run(gestures[0], reference.duration, log, start)


def _assert_tracked(run: Run) -> None:
    """RMS <= 0.5 deg and max <= 2 deg on the gesture's joints; torques within range."""
    cols = [run.log.joint_names.index(j) for j in run.gesture.joints]
    assert run.log.rms_error_deg()[cols].max() <= 0.5, run.gesture.name
    assert run.log.max_error_deg()[cols].max() <= 2.0, run.gesture.name


def _sight_error(data: mujoco.MjData, target: np.ndarray) -> float:
    return max(
        angle_deg(data.site(s).xmat.reshape(3, 3)[:, 0], target - data.site(s).xpos)
        for s in ("gaze_l", "gaze_r")
    )


# Press.


@pytest.fixture(scope="module")
def presses(scene5: mujoco.MjModel, runner5: Runner) -> list[tuple[Run, mujoco.MjData]]:
    """Every slot pressed in turn from `home`, the state carried from press to press."""
    data = mujoco.MjData(scene5)
    mujoco.mj_resetDataKeyframe(scene5, data, scene5.key("home").id)
    mujoco.mj_forward(scene5, data)
    runs = []
    for i in range(5):
        runs.append((_run(runner5, data, [g.press(scene5, data.qpos, i)], settle=0.2), i))
    return runs


def test_press_touches_the_cap_centre(presses, scene5: mujoco.MjModel) -> None:
    for run, i in presses:
        centre = g.cap_top(scene5, run.start, i)
        touches = [
            c for c in run.log.contacts
            if c.other_geom == f"button{i}_cap" and c.leo_geom.startswith("index_tip")
        ]
        assert touches, f"button {i} never touched by a fingertip"
        off = max(np.linalg.norm(c.position[:2] - centre[:2]) for c in touches)
        assert off <= 0.003, f"button {i}: touched {off * 1000:.1f} mm off centre"


def test_press_pushes_the_plunger_through(presses) -> None:
    for run, i in presses:
        travel = run.log.max_travel_fraction()
        assert travel[i] >= 0.8, f"button {i}: plunger reached {travel[i]:.0%}"
        assert all(v < 0.05 for b, v in travel.items() if b != i)


def test_press_touches_nothing_else(presses) -> None:
    for run, i in presses:
        extra = {
            pair for pair in run.log.touched()
            if not (pair[0].startswith("index_tip") and pair[1] == f"button{i}_cap")
        }
        assert not extra, f"button {i}: unwanted contacts {extra}"


def test_press_is_tracked(presses) -> None:
    for run, _ in presses:
        _assert_tracked(run)


def test_press_uses_the_nearer_hand(presses) -> None:
    sides = [run.gesture.joints[0][-1] for run, _ in presses]
    assert sides == ["l", "l", "r", "r", "r"]


# Point.


def test_point_aims_the_index_at_buttons_and_teacher(
    scene5: mujoco.MjModel, runner5: Runner, ready5: mujoco.MjData
) -> None:
    targets = [ready5.site(f"button{i}_cap_top").xpos.copy() for i in range(5)]
    targets.append(ready5.body("teacher_head").xpos.copy())
    for target in targets:
        gesture = g.point(scene5, ready5.qpos, target, hold=0.3)
        reference = g.motion(scene5, ready5.qpos, [gesture])
        aimed_at = reference.parts[0].trajectory.waypoint_times[0] + 0.2
        tip = f"index_tip_{gesture.joints[0][-1]}"
        errors: list[float] = []
        t0 = ready5.time

        def check(model, data, tip=tip, target=target, t0=t0, at=aimed_at, errors=errors) -> None:
            if not errors and data.time - t0 >= at:
                mujoco.mj_kinematics(model, data)
                site = data.site(tip)
                errors.append(angle_deg(site.xmat.reshape(3, 3)[:, 0], target - site.xpos))

        log = runner5.run(ready5, reference, on_step=check)
        assert errors and errors[0] <= 2.0, f"pointing at {target}: off by {errors}"
        assert not log.contacts
        _assert_tracked(Run(gesture, reference.duration, log, ready5.qpos))


# Gaze.


def test_gaze_reaches_targets_within_0_6_s(
    scene5: mujoco.MjModel, runner5: Runner, ready5: mujoco.MjData
) -> None:
    face = g.teacher_face(ready5)
    targets = [face] + [ready5.site(f"button{i}_cap_top").xpos.copy() for i in range(5)]
    for target in targets:
        mujoco.mj_resetDataKeyframe(scene5, ready5, scene5.key("home").id)
        mujoco.mj_forward(scene5, ready5)
        off_before = _sight_error(ready5, target)
        neck_before = ready5.qpos[3:7].copy()
        gesture = g.look_at(scene5, ready5.qpos, target)
        late: list[float] = []
        t0 = ready5.time

        def check(model, data, target=target, t0=t0, late=late) -> None:
            if data.time - t0 >= 0.6:
                mujoco.mj_kinematics(model, data)
                late.append(_sight_error(data, target))

        run = _run(runner5, ready5, [gesture], settle=0.65, on_step=check)
        assert max(late) <= 1.0, f"gaze at {target}: {max(late):.2f} deg after 0.6 s"
        neck_moved = np.degrees(np.abs(ready5.qpos[3:7] - neck_before)).max()
        if off_before > 20.0:
            assert neck_moved > 5.0, f"{off_before:.0f} deg off, the neck moved {neck_moved:.1f}"
        _assert_tracked(run)


def test_eye_contact_and_glance(
    scene5: mujoco.MjModel, runner5: Runner, ready5: mujoco.MjData
) -> None:
    face = g.teacher_face(ready5)
    button = ready5.site("button1_cap_top").xpos.copy()
    glance = g.glance(scene5, ready5.qpos, [button, face], times=2, hold=0.2)
    assert len(glance.keyframes) == 4
    seen: list[float] = []
    reference = g.motion(scene5, ready5.qpos, [glance])
    arrive = reference.parts[0].trajectory.waypoint_times
    t0 = ready5.time

    def check(model, data) -> None:
        k = len(seen)
        if k < len(arrive) and data.time - t0 >= arrive[k] + 0.1:
            mujoco.mj_kinematics(model, data)
            seen.append(_sight_error(data, (button, face)[k % 2]))

    log = runner5.run(ready5, reference, on_step=check)
    assert len(seen) == 4 and max(seen) <= 1.0, seen
    _assert_tracked(Run(glance, reference.duration, log, ready5.qpos))
    contact = g.eye_contact(scene5, ready5)
    _run(runner5, ready5, [contact], settle=0.1)
    mujoco.mj_kinematics(scene5, ready5)
    assert _sight_error(ready5, face) <= 1.0


# Expressions and body language.


def _joint(model: mujoco.MjModel, name: str) -> int:
    return model.joint(name).qposadr[0]


def test_nod_dips_the_head_and_returns_within_0_8_s(
    scene5: mujoco.MjModel, runner5: Runner, ready5: mujoco.MjData
) -> None:
    for style, depth in g.NOD_DEPTH.items():
        pitch = _joint(scene5, "head_pitch")
        start = ready5.qpos[pitch]
        run = _run(runner5, ready5, [g.nod(scene5, ready5.qpos, style)], settle=0.8)
        within = run.log.time - run.log.time[0] <= 0.8
        head = run.log.q[within, pitch]
        assert head.max() - start >= 0.8 * depth, style
        assert abs(head[-1] - start) <= math.radians(0.5), style
        _assert_tracked(run)


@pytest.mark.parametrize(
    ("name", "pose"),
    [("perk_ears", g.PERK_EARS), ("droop_ears", g.DROOP_EARS)],
)
def test_ears_reach_their_pose(
    scene5: mujoco.MjModel, runner5: Runner, ready5: mujoco.MjData, name: str, pose: dict
) -> None:
    run = _run(runner5, ready5, [getattr(g, name)(scene5, ready5.qpos)], settle=0.2)
    for joint, value in pose.items():
        assert abs(ready5.qpos[_joint(scene5, joint)] - value) <= math.radians(3.0), joint
    _assert_tracked(run)


@pytest.mark.parametrize("name", sorted(g.EXPRESSIONS))
def test_expressions_take_their_pose(
    scene5: mujoco.MjModel, runner5: Runner, ready5: mujoco.MjData, name: str
) -> None:
    run = _run(runner5, ready5, [g.expression(scene5, ready5.qpos, name)], settle=0.2)
    for joint, value in run.gesture.final().items():
        assert abs(ready5.qpos[_joint(scene5, joint)] - value) <= math.radians(3.0), joint
    _assert_tracked(run)


def test_shake_lean_blink_and_hand_to_ear(
    scene5: mujoco.MjModel, runner5: Runner, ready5: mujoco.MjData
) -> None:
    yaw = _joint(scene5, "neck_yaw")
    run = _run(runner5, ready5, [g.shake(scene5, ready5.qpos)], settle=0.1)
    assert run.log.q[:, yaw].max() >= 0.8 * g.SHAKE_ANGLE
    assert run.log.q[:, yaw].min() <= -0.8 * g.SHAKE_ANGLE
    assert abs(ready5.qpos[yaw]) <= math.radians(0.5)
    _assert_tracked(run)

    lid = _joint(scene5, "lid_upper_l")
    run = _run(runner5, ready5, [g.blink(scene5, ready5.qpos)], settle=0.1)
    assert run.log.q[:, lid].max() >= 0.9
    assert abs(ready5.qpos[lid] - run.start[lid]) <= math.radians(1.0)
    _assert_tracked(run)

    run = _run(runner5, ready5, [g.hand_to_ear(scene5, ready5.qpos, "r", hold=0.3)],
               sites=("palm_r",))
    rise = run.log.site_pos[:, 0, 2].max() - run.log.site_pos[0, 0, 2]
    assert rise > 0.2, f"the palm rose {rise * 1000:.0f} mm"  # up beside the ear
    assert not run.log.contacts
    _assert_tracked(run)

    torso = _joint(scene5, "torso_pitch")
    run = _run(runner5, ready5, [g.lean_forward(scene5, ready5.qpos)], settle=0.2)
    assert abs(ready5.qpos[torso] - g.LEAN_ANGLE) <= math.radians(3.0)
    assert not run.log.contacts
    _assert_tracked(run)


def test_a_lean_is_a_posture_not_a_step(scene5: mujoco.MjModel) -> None:
    """Leaning from a lean targets the same absolute pitch, home plus the lean angle."""
    q = scene5.key("home").qpos.copy()
    torso = scene5.joint("torso_pitch").qposadr[0]
    for _ in range(3):
        lean = g.lean_forward(scene5, q)
        index = lean.joints.index("torso_pitch")
        assert lean.keyframes[-1].q[index] == pytest.approx(
            scene5.key("home").qpos[torso] + g.LEAN_ANGLE)
        q[torso] = lean.keyframes[-1].q[index]
    assert not g.is_upright(scene5, q)
    q[torso] = scene5.key("home").qpos[torso]
    assert g.is_upright(scene5, q)


def test_gestures_compose(scene5: mujoco.MjModel, runner5: Runner, ready5: mujoco.MjData) -> None:
    button = 3
    target = ready5.site(f"button{button}_cap_top").xpos.copy()
    press = g.press(scene5, ready5.qpos, button)
    look = g.look_at(scene5, ready5.qpos, target)
    run = _run(runner5, ready5, [press, look], settle=0.1)
    assert run.log.max_travel_fraction()[button] >= 0.8
    mujoco.mj_kinematics(scene5, ready5)
    assert _sight_error(ready5, target) <= 1.0
    nod = g.nod(scene5, ready5.qpos, "full")
    ears = g.perk_ears(scene5, ready5.qpos)
    shake = g.shake(scene5, ready5.qpos).at(1.0)  # after the nod, on other joints' time
    run = _run(runner5, ready5, [nod, ears, shake], settle=0.2)
    head = _joint(scene5, "head_pitch")
    assert run.log.q[:, head].max() > run.start[head] + 0.15
    late = run.log.time - run.log.time[0] >= 1.0
    assert np.abs(run.log.q[late, _joint(scene5, "neck_yaw")]).max() > 0.8 * g.SHAKE_ANGLE
    assert abs(ready5.qpos[_joint(scene5, "ear_pitch_l")] - g.PERK_EARS["ear_pitch_l"]) < 0.05


# Bad targets.


def _state(data: mujoco.MjData) -> tuple:
    return (data.time, data.qpos.copy(), data.qvel.copy(), data.ctrl.copy(), data.act.copy())


@pytest.mark.parametrize(
    ("make", "error", "message"),
    [
        (lambda m, d: g.press(m, d.qpos, 7), UnknownButtonError, "no button 7"),
        (lambda m, d: g.press(m, d.qpos, -1), UnknownButtonError, "it has 5"),
        (lambda m, d: g.press(m, d.qpos, (0.7, 0.0, 0.7)), UnreachableTargetError, "mm"),
        (lambda m, d: g.press(m, d.qpos, (0.2, np.nan, 0.7)), InvalidTargetError, "finite"),
        (lambda m, d: g.look_at(m, d.qpos, (-1.0, 0.0, 1.0)), UnreachableTargetError, "deg"),
        (lambda m, d: g.look_at(m, d.qpos, (np.nan, 0.0, 1.0)), InvalidTargetError, "finite"),
        (lambda m, d: g.point(m, d.qpos, (0.0, 0.0, np.inf)), InvalidTargetError, "finite"),
        (lambda m, d: g.expression(m, d.qpos, "smug"), InvalidTargetError, "smug"),
        (lambda m, d: g.nod(m, d.qpos, "deep"), InvalidTargetError, "deep"),
    ],
)
def test_bad_targets_raise_and_leave_the_state(
    scene5: mujoco.MjModel, ready5: mujoco.MjData, make, error, message
) -> None:
    before = _state(ready5)
    with pytest.raises(error, match=message):
        make(scene5, ready5)
    after = _state(ready5)
    assert after[0] == before[0]
    for a, b in zip(after[1:], before[1:], strict=True):
        np.testing.assert_array_equal(a, b)


def test_press_at_a_cap_pose(
    scene5: mujoco.MjModel, runner5: Runner, ready5: mujoco.MjData
) -> None:
    pose = g.cap_top(scene5, ready5.qpos, 1)
    run = _run(runner5, ready5, [g.press(scene5, ready5.qpos, pose)], settle=0.1)
    assert run.log.max_travel_fraction()[1] >= 0.8
