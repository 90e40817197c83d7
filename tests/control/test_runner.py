"""The runner in physics: a joint-space press pushes a plunger by contact, and the log shows it."""

import mujoco
import numpy as np
import pytest

from control.limits import N_JOINTS
from control.runner import (
    CHUNK_STEPS,
    SHOWCASE_POSES,
    RunError,
    Runner,
    pose,
    ready_pose,
)
from control.trajectory import plan
from description.scene import PLUNGER_TRAVEL

PRESS_JOINTS = (
    "shoulder_pitch_r", "shoulder_roll_r", "shoulder_yaw_r", "elbow_r", "forearm_roll_r",
    "wrist_pitch_r", "wrist_yaw_r", "index_flex_r", "index_curl_r",
)
BUTTON = 2
"""The rightmost button of three, in front of Leo's right hand."""


def fingertip_ik(model, q, target):
    """Joint positions putting index_tip_r at target, finger pointing down (damped LSQ)."""
    scratch = mujoco.MjData(model)
    scratch.qpos[:N_JOINTS] = q
    site = model.site("index_tip_r").id
    dofs = [model.joint(n).id for n in PRESS_JOINTS]
    low, high = model.jnt_range[dofs].T
    jac_pos, jac_rot = np.zeros((3, model.nv)), np.zeros((3, model.nv))
    for _ in range(100):
        mujoco.mj_kinematics(model, scratch)
        mujoco.mj_comPos(model, scratch)
        mujoco.mj_jacSite(model, scratch, jac_pos, jac_rot, site)
        finger = scratch.site_xmat[site].reshape(3, 3)[:, 0]
        error = np.concatenate([target - scratch.site_xpos[site], np.cross(finger, [0, 0, -1])])
        jac = np.vstack([jac_pos, jac_rot])[:, dofs]
        step = jac.T @ np.linalg.solve(jac @ jac.T + 1e-4 * np.eye(6), error)
        scratch.qpos[dofs] = np.clip(scratch.qpos[dofs] + step, low, high)
    assert np.linalg.norm(error) < 1e-8
    return scratch.qpos[:N_JOINTS].copy()


@pytest.fixture(scope="module")
def press(scene3, limits, dynamics):
    """A press of button 2 with the right index finger: above, 9 mm into the cap, back."""
    data = mujoco.MjData(scene3)
    mujoco.mj_resetDataKeyframe(scene3, data, scene3.key("home").id)
    mujoco.mj_forward(scene3, data)
    cap = data.site(f"button{BUTTON}_cap_top").xpos.copy()
    q0 = ready_pose(scene3)
    above = fingertip_ik(scene3, q0, cap + np.array([0.0, 0.0, 0.03]))
    down = fingertip_ik(scene3, above, cap - np.array([0.0, 0.0, 0.9 * PLUNGER_TRAVEL]))
    trajectory = plan(q0, [above, down, above, q0], limits, hold=[0.0, 0.2, 0.0, 0.0])
    steps = []
    runner = Runner(scene3, dynamics=dynamics)
    log = runner.run(
        data, trajectory, settle=0.1, sites=["index_tip_r"],
        on_step=lambda m, d: steps.append(d.time),
    )
    return trajectory, log, steps


def test_the_fingertip_pushes_the_plunger_most_of_its_travel(press):
    _, log, _ = press
    travel = log.max_travel_fraction()
    assert set(travel) == {0, 1, 2}
    assert travel[BUTTON] >= 0.7
    assert travel[0] == travel[1] == 0.0
    assert log.plunger_travel[-1, BUTTON] == pytest.approx(0.0, abs=5e-4), "the cap returns"


def test_only_the_pressing_finger_touches_only_its_cap(press):
    _, log, _ = press
    assert log.touched() == {("index_tip_r_collision", f"button{BUTTON}_cap")}
    forces = np.array([c.normal_force for c in log.contacts])
    assert forces.max() > 1.0, "the spring pushes back with about 1-3.5 N"
    times = np.array([c.time for c in log.contacts])
    assert np.all(np.diff(times) >= 0.0)
    assert all(c.position.shape == (3,) for c in log.contacts)


def test_tracking_holds_under_the_contact_load(press):
    _, log, _ = press
    assert log.rms_error_deg().max() <= 0.5
    assert log.max_error_deg().max() <= 2.0
    assert log.task_error("index_tip_r").max() < 2e-3


def test_on_step_follows_every_chunk_of_a_servo_run(press, scene3):
    """In C, on_step comes after each chunk of at most CHUNK_STEPS steps, and at the end."""
    _, log, steps = press
    h = scene3.opt.timestep
    gaps = np.diff([log.time[0], *steps])
    assert gaps.max() == pytest.approx(CHUNK_STEPS * h) and gaps.min() > 0.0
    assert steps[-1] == pytest.approx(log.time[-1] + h)
    np.testing.assert_allclose(np.diff(log.time), h, atol=1e-12)


def test_a_servo_run_stops_where_next_stop_asks(scene3, dynamics, ready_data):
    """A video's frames at 30 fps: on_step sees the first step at or after each frame time."""
    frames = iter(np.arange(1, 100) / 30.0)
    wanted = [next(frames)]
    seen = []

    def on_step(model, data):
        seen.append(data.time)
        if data.time >= wanted[-1] - 1e-9:
            wanted.append(next(frames))

    Runner(scene3, dynamics=dynamics).hold(ready_data, 0.5, on_step=on_step,
                                           next_stop=lambda: wanted[-1])
    h = scene3.opt.timestep
    for frame in wanted[:-1]:
        first = min(t for t in seen if t >= frame - 1e-9)
        assert first - frame < h, f"frame at {frame:.4f} s seen only at {first:.4f} s"


def test_on_step_follows_every_physics_step_of_the_exact_law(scene3, dynamics, ready_data):
    steps = []
    log = Runner(scene3, dynamics=dynamics, law="exact").hold(
        ready_data, 0.1, on_step=lambda m, d: steps.append(d.time))
    assert len(steps) == len(log.time) == 50
    np.testing.assert_allclose(np.array(steps) - log.time, scene3.opt.timestep, atol=1e-12)


def test_hold_keeps_the_pose(scene3, dynamics, ready_data):
    runner = Runner(scene3, dynamics=dynamics)
    log = runner.hold(ready_data, 0.5)
    assert len(log.time) == 250
    assert log.max_error_deg().max() < 0.01
    assert log.buttons == (0, 1, 2)


def test_a_subset_trajectory_runs_with_the_rest_held(scene3, limits, dynamics, ready_data):
    runner = Runner(scene3, dynamics=dynamics)
    jaw = limits.subset(["jaw"])
    q0 = ready_pose(scene3)
    log = runner.run(ready_data, plan(q0[jaw.joints], [[0.4], [0.0]], jaw), settle=0.05)
    j = scene3.joint("jaw").id
    assert log.q_ref[:, j].max() == pytest.approx(0.4)
    others = np.delete(np.arange(N_JOINTS), j)
    assert np.ptp(log.q_ref[:, others], axis=0).max() == 0.0
    assert log.max_error_deg().max() <= 2.0


def test_a_reference_away_from_the_robot_is_refused(scene3, limits, dynamics, ready_data):
    runner = Runner(scene3, dynamics=dynamics)
    elsewhere = pose(scene3, {"neck_yaw": 0.8})
    with pytest.raises(RunError, match=r"45\.8 degrees away from neck_yaw"):
        runner.run(ready_data, plan(elsewhere, [ready_pose(scene3)], limits))
    assert ready_data.time == 0.0
    with pytest.raises(RunError, match="was not tracked"):
        runner.hold(ready_data, 0.01).task_error("index_tip_r")


@pytest.mark.parametrize("law", ["planned", "servo"])
def test_a_run_tracks_as_tightly_as_the_exact_law(scene3, limits, dynamics, law):
    """The planned law (Tracker.plan) and the servos in C against Tracker.tick, per step."""
    q0 = ready_pose(scene3)
    move = plan(q0, [pose(scene3, SHOWCASE_POSES["arms_up_head_turned"]), q0], limits)
    logs = []
    for each in ("exact", law):
        data = mujoco.MjData(scene3)
        mujoco.mj_resetDataKeyframe(scene3, data, scene3.key("home").id)
        mujoco.mj_forward(scene3, data)
        logs.append(Runner(scene3, dynamics=dynamics, law=each).run(data, move, settle=0.1))
    exact, other = logs
    assert other.rms_error_deg().max() <= 0.5 and other.max_error_deg().max() <= 2.0
    assert np.degrees(np.abs(other.q - exact.q).max()) < 0.05
    np.testing.assert_allclose(other.time, exact.time)
    q, soft = other.q, np.radians(0.02)  # a joint driven onto its (soft) limit sinks into it
    assert np.all(q >= limits.lower - soft) and np.all(q <= limits.upper + soft)


def test_a_servo_run_keeps_the_inputs_the_caller_set(scene3, dynamics, ready_data):
    """Mocap poses and applied forces hold through a run (mujoco.rollout resets what it is not
    given): a joint pushed by qfrc_applied is pushed as it would be under the exact law."""
    ready_data.mocap_quat[0] = [0.0, 1.0, 0.0, 0.0]
    j = scene3.joint("jaw").id
    ends = []
    for law in ("servo", "exact"):
        data = mujoco.MjData(scene3)
        mujoco.mj_resetDataKeyframe(scene3, data, scene3.key("home").id)
        data.qfrc_applied[j] = 0.05
        Runner(scene3, dynamics=dynamics, law=law).hold(data, 0.1)
        assert data.qfrc_applied[j] == 0.05
        ends.append(data.qpos[j])
    pushed = [abs(end - ready_pose(scene3)[j]) for end in ends]
    assert min(pushed) > 5e-3 and abs(pushed[0] - pushed[1]) < 0.1 * pushed[1]
    Runner(scene3, dynamics=dynamics).hold(ready_data, 0.05)
    np.testing.assert_array_equal(ready_data.mocap_quat[0], [0.0, 1.0, 0.0, 0.0])
