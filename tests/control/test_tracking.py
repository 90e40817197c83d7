"""Computed-torque tracking in physics: full-body, face, ear and composed moves from `home`.

Every move runs in the 3-button scene from the `home` keyframe; over the whole motion (and a
short settle) every joint must track within 0.5 degrees RMS and 2 degrees max, the reference
must keep each joint's limits, no joint may leave its range, no torque may saturate, and the
joints a move does not name must hold.
"""

import copy
import math

import mujoco
import numpy as np
import pytest

from control.errors import TrackingError
from control.limits import N_JOINTS
from control.runner import SHOWCASE_POSES, Runner, pose
from control.runner import ready_pose as ready
from control.tracking import Gains, Tracker
from control.trajectory import Motion, Part, plan

RMS_DEG = 0.5
MAX_DEG = 2.0
HOLD_DEG = 0.05
"""Largest drift of a joint the move does not name (degrees)."""
SETTLE = 0.2

FACE = [
    {"brow_inner_l": 0.35, "brow_inner_r": 0.35, "brow_outer_l": -0.2, "brow_outer_r": -0.2,
     "lid_upper_l": 1.05, "lid_upper_r": 1.05, "lid_lower_l": 0.7, "lid_lower_r": 0.7,
     "jaw": 0.4, "lip_upper_c": 0.25, "corner_raise_l": 0.3, "corner_raise_r": 0.3,
     "corner_pull_l": 0.25, "corner_pull_r": 0.25, "snout": 0.2},
    {"eye_pan_l": 0.6, "eye_pan_r": 0.6, "eye_tilt_l": 0.3, "eye_tilt_r": 0.3,
     "lip_lower_l": -0.25, "lip_lower_c": -0.25, "lip_lower_r": -0.25, "lip_upper_l": 0.2,
     "lip_upper_r": 0.2, "brow_outer_l": 0.3, "brow_outer_r": 0.3},
    {"eye_pan_l": -0.6, "eye_pan_r": -0.6},
]
EARS = [
    {"ear_pitch_l": 0.8, "ear_pitch_r": 0.8, "ear_yaw_l": 0.4, "ear_yaw_r": 0.4},
    {"ear_pitch_l": -0.9, "ear_pitch_r": -0.9, "ear_yaw_l": -0.6, "ear_yaw_r": -0.6},
]


def through(model, limits, changes):
    """From `home` through poses (changes from `home`) and back to `home`."""
    q0 = ready(model)
    return plan(q0, [pose(model, c) for c in changes] + [q0], limits)


def ears_while_nodding(model, limits):
    """A nod with the ears perking and drooping in parallel, started later."""
    q0 = ready(model)
    head = limits.subset(["neck_pitch", "head_pitch"])
    ears = limits.subset(["ear_pitch_l", "ear_pitch_r"])
    nod = plan(q0[head.joints], [[0.25, 0.35], [-0.1, -0.2], q0[head.joints]], head)
    perk = plan(q0[ears.joints], [[0.8, 0.8], [-0.5, -0.5], q0[ears.joints]], ears)
    return Motion(q0, [Part(nod), Part(perk, start=0.15)])


MOVES = {
    "full_body_arms_up": lambda m, lim: through(m, lim, [SHOWCASE_POSES["arms_up_head_turned"]]),
    "full_body_lean": lambda m, lim: through(m, lim, [SHOWCASE_POSES["lean_and_look"]]),
    "full_body_3_waypoints": lambda m, lim: through(m, lim, list(SHOWCASE_POSES.values())),
    "face_only": lambda m, lim: through(m, lim, FACE),
    "ears_only": lambda m, lim: through(m, lim, EARS),
    "ears_while_nodding": ears_while_nodding,
}


@pytest.fixture(scope="module")
def runner(scene3, dynamics) -> Runner:
    return Runner(scene3, Tracker(scene3, dynamics))


@pytest.fixture(scope="module", params=sorted(MOVES))
def executed(request, scene3, limits, runner):
    """(reference, log) of each move run from `home`."""
    data = mujoco.MjData(scene3)
    mujoco.mj_resetDataKeyframe(scene3, data, scene3.key("home").id)
    mujoco.mj_forward(scene3, data)
    reference = MOVES[request.param](scene3, limits)
    return reference, runner.run(data, reference, settle=SETTLE)


def test_every_joint_tracks_within_half_a_degree_rms_and_two_max(executed):
    _, log = executed
    rms, worst = log.rms_error_deg(), log.max_error_deg()
    assert rms.max() <= RMS_DEG, f"{log.joint_names[int(np.argmax(rms))]}: {rms.max():.3f} deg"
    assert worst.max() <= MAX_DEG, f"{log.joint_names[int(np.argmax(worst))]}: {worst.max():.3f}"


def test_reference_respects_velocity_acceleration_and_jerk_limits(executed, scene3, limits):
    _, log = executed
    assert np.all(np.abs(log.qd_ref) <= limits.velocity * (1 + 1e-9) + 1e-9)
    assert np.all(np.abs(log.qdd_ref) <= limits.acceleration * (1 + 1e-9) + 1e-9)
    jerk = np.diff(log.qdd_ref, axis=0) / scene3.opt.timestep
    assert np.all(np.abs(jerk) <= limits.jerk * (1 + 1e-6) + 1e-6)


def test_no_joint_leaves_its_range(executed, limits):
    _, log = executed
    soft = np.radians(0.02)  # a joint driven onto its (soft) limit sinks a little into it
    for q in (log.q, log.q_ref):
        assert np.all(q >= limits.lower - soft) and np.all(q <= limits.upper + soft)


def test_torques_stay_inside_the_force_ranges_unsaturated(executed, runner):
    _, log = executed
    bound = np.where(log.tau >= 0.0, runner.tracker.upper, -runner.tracker.lower)
    assert np.max(np.abs(log.tau) / bound) < 1.0


def test_joints_outside_the_move_hold(executed):
    _, log = executed
    idle = np.ptp(log.q_ref, axis=0) == 0.0
    assert idle.any()
    drift = np.degrees(np.max(np.abs(log.q[:, idle] - log.q_ref[0, idle]), axis=0))
    assert drift.max() <= HOLD_DEG


def test_free_moves_touch_nothing(executed):
    assert executed[1].contacts == ()


def test_the_run_lasts_the_motion_and_ends_on_its_last_pose(executed, scene3):
    reference, log = executed
    steps = math.ceil((reference.duration + SETTLE) / scene3.opt.timestep - 1e-9)
    assert len(log.time) == steps
    np.testing.assert_allclose(log.q[-1], reference.sample(reference.duration)[0], atol=1e-3)


def test_commanded_acceleration_is_realised_exactly(scene3, dynamics, ready_data):
    """With the damping and its implicit integration compensated, qacc equals the command
    (dry friction off: a constraint, whose force the law only feeds forward)."""
    frictionless = copy.copy(scene3)
    frictionless.dof_frictionloss[:] = 0.0
    rng = np.random.default_rng(0)
    ready_data.qvel[:N_JOINTS] = rng.normal(scale=0.3, size=N_JOINTS)
    mujoco.mj_forward(frictionless, ready_data)
    qd = ready_data.qvel[:N_JOINTS].copy()
    qdd = rng.normal(scale=5.0, size=N_JOINTS)
    tracker = Tracker(frictionless, dynamics, kp=0.0, kd=0.0)
    tracker.tick(ready_data, ready_data.qpos[:N_JOINTS].copy(), qd, qdd)
    mujoco.mj_step(frictionless, ready_data)
    realised = (ready_data.qvel[:N_JOINTS] - qd) / scene3.opt.timestep
    np.testing.assert_allclose(realised, qdd, atol=1e-6)


def test_tick_drives_each_joint_through_its_own_motor(scene3, dynamics, ready_data):
    tracker = Tracker(scene3, dynamics)
    q_ref = ready(scene3) + 0.01
    tau = tracker.tick(ready_data, q_ref, np.zeros(N_JOINTS), np.zeros(N_JOINTS))
    mujoco.mj_forward(scene3, ready_data)
    np.testing.assert_allclose(ready_data.qfrc_actuator[:N_JOINTS], tau, atol=1e-12)


def test_torques_are_clipped_to_the_force_ranges(scene3, dynamics, ready_data):
    tracker = Tracker(scene3, dynamics)
    far = ready(scene3) + 10.0
    tau = tracker.tick(ready_data, far, np.zeros(N_JOINTS), np.zeros(N_JOINTS))
    assert np.all((tau == tracker.upper) | (tau == tracker.lower))
    np.testing.assert_array_equal(tracker.upper, scene3.actuator_forcerange[:N_JOINTS, 1])


def test_gains_are_checked(scene3, dynamics):
    with pytest.raises(TrackingError, match="kp must be finite and non-negative"):
        Tracker(scene3, dynamics, kp=-1.0)
    gains = Gains.critical(omega=10.0, zeta=0.5)
    assert gains.kp[0] == 100.0 and gains.kd[0] == 10.0
