"""The IK on its own, kinematically: reduced model, press/point/gaze solves, errors, speed."""

import subprocess
import sys

import mink
import mujoco
import numpy as np
import pytest

from control import ik
from control.errors import InvalidTargetError, UnreachableTargetError
from description.joints import JOINT_NAMES, arm_joints
from description.scene import PLUNGER_TRAVEL


def _random_pose(model: mujoco.MjModel, seed: int) -> np.ndarray:
    rng = np.random.default_rng(seed)
    q = np.zeros(model.nq)
    q[:65] = rng.uniform(*model.jnt_range[:65].T)
    return q


def _press_ik(model: mujoco.MjModel, qpos: np.ndarray, button: int, **kw) -> tuple:
    data = mujoco.MjData(model)
    data.qpos[:] = qpos
    mujoco.mj_kinematics(model, data)
    top = data.site(f"button{button}_cap_top").xpos.copy()
    side = "l" if top[1] > 0 else "r"
    joints = (*arm_joints(side), f"index_flex_{side}", f"index_curl_{side}")
    solver = ik.IK(model, qpos, joints, **kw)
    tip = f"index_tip_{side}"
    return solver, tip, top


def test_reduced_model_matches_full_kinematics(scene3: mujoco.MjModel) -> None:
    q = _random_pose(scene3, 0)
    reduced = ik.ReducedModel(scene3, q, arm_joints("l"))
    assert reduced.model.nq == 7
    full = mujoco.MjData(scene3)
    full.qpos[:] = q
    mujoco.mj_kinematics(scene3, full)
    small = mujoco.MjData(reduced.model)
    small.qpos[:] = reduced.reduce(q)
    mujoco.mj_kinematics(reduced.model, small)
    for site in ("index_tip_l", "index_tip_r", "gaze_l", "gaze_r", "head_gaze", "palm_r"):
        np.testing.assert_allclose(small.site(site).xpos, full.site(site).xpos, atol=1e-9)
        np.testing.assert_allclose(small.site(site).xmat, full.site(site).xmat, atol=1e-9)
    np.testing.assert_allclose(small.geom("table_top").xpos, full.geom("table_top").xpos)
    np.testing.assert_array_equal(reduced.expand(small.qpos, q), q)


@pytest.mark.parametrize("solver", ik.SOLVERS)
def test_press_keyframe_with_each_solver(
    scene3: mujoco.MjModel, ready_data: mujoco.MjData, solver: str
) -> None:
    ik_, tip, top = _press_ik(scene3, ready_data.qpos, 0, options=ik.IKOptions(solver=solver))
    goal = top - (0.0, 0.0, PLUNGER_TRAVEL)
    q = ik_.solve([ik.reach(tip, goal), ik.align(tip, (0, 0, -1))])
    data = mujoco.MjData(scene3)
    data.qpos[:] = q
    mujoco.mj_kinematics(scene3, data)
    assert np.linalg.norm(data.site(tip).xpos - goal) < 1e-3
    moved = np.flatnonzero(np.abs(q - ready_data.qpos) > 1e-12)
    assert {scene3.joint(i).name for i in moved} <= set(ik_.joints)


def test_gaze_keyframe_aims_both_eyes(scene3: mujoco.MjModel, ready_data: mujoco.MjData) -> None:
    joints = ("neck_yaw", "neck_pitch", "neck_roll", "head_pitch", *(
        j for j in JOINT_NAMES if j.startswith("eye_")))
    solver = ik.IK(scene3, ready_data.qpos, joints)
    goal = ready_data.site("button2_cap_top").xpos.copy()
    q = solver.solve([ik.look_at("gaze_l", goal), ik.look_at("gaze_r", goal)])
    data = mujoco.MjData(scene3)
    data.qpos[:] = q
    mujoco.mj_kinematics(scene3, data)
    for eye in ("gaze_l", "gaze_r"):
        sight = data.site(eye).xmat.reshape(3, 3)[:, 0]
        assert ik.angle_deg(sight, goal - data.site(eye).xpos) < 0.5


def test_unreachable_target_reports_residual_and_rolls_back(
    scene3: mujoco.MjModel, ready_data: mujoco.MjData
) -> None:
    solver, tip, top = _press_ik(scene3, ready_data.qpos, 0)
    before = solver.configuration.q
    with pytest.raises(UnreachableTargetError, match=r"index_tip_l position off by \d+\.\d+ mm"):
        solver.solve([ik.reach(tip, top + np.array([0.6, 0.0, 0.0]))], "far press")
    np.testing.assert_array_equal(solver.configuration.q, before)


def test_nan_targets_and_states_are_refused(scene3: mujoco.MjModel) -> None:
    with pytest.raises(InvalidTargetError, match="not finite"):
        ik.reach("index_tip_l", (0.2, np.nan, 0.7))
    with pytest.raises(InvalidTargetError, match="not finite"):
        ik.look_at("gaze_l", (np.inf, 0.0, 1.0))
    bad = np.full(scene3.nq, np.nan)
    with pytest.raises(InvalidTargetError, match="finite"):
        ik.IK(scene3, bad, arm_joints("l"))


def test_collision_avoidance_keeps_the_hand_off_the_table(
    scene3: mujoco.MjModel, ready_data: mujoco.MjData
) -> None:
    hand = ik.hand_geoms(scene3, "l")
    solver, tip, top = _press_ik(scene3, ready_data.qpos, 0, avoid=[(hand, ("table_top",))])
    goal = top * (1.0, 1.0, 0.0) + (0.05, 0.0, 0.62)  # below the table surface
    with pytest.raises(UnreachableTargetError):
        solver.solve([ik.reach(tip, goal)], "through the table")
    small = mujoco.MjData(solver.reduced.model)
    small.qpos[:] = solver.configuration.q
    mujoco.mj_kinematics(solver.reduced.model, small)
    assert small.site(tip).xpos[2] > 0.66


def test_bounded_step_is_minks_step(scene3: mujoco.MjModel, ready_data: mujoco.MjData) -> None:
    """The IK's own QP (limits as bounds, inactive collision rows dropped) gives the step
    mink.solve_ik gives on the same tasks and limits, tick by tick down onto a button cap,
    with joints on their speed limits and collision rows active."""
    side = "l" if ready_data.site("button0_cap_top").xpos[1] > 0 else "r"  # as _press_ik
    hand = ik.hand_geoms(scene3, side)
    solver, tip, top = _press_ik(
        scene3, ready_data.qpos, 0, avoid=[(hand, ik.obstacle_geoms(scene3))]
    )
    opts = solver.options
    step = ik.BoundedStep(solver.reduced.model, solver.limits, opts.dt)
    tasks = [ik.reach(tip, top - (0.0, 0.0, 0.01)).task, ik.align(tip, (0, 0, -1)).task,
             solver.posture]
    (velocity,) = [lim for lim in solver.limits if isinstance(lim, mink.VelocityLimit)]
    collision = solver.limits[-1]
    worst, fast, near = 0.0, 0, 0
    for _ in range(120):
        want = mink.solve_ik(solver.configuration, tasks, opts.dt, "daqp",
                             damping=opts.damping, limits=solver.limits)
        got = step.velocity(solver.configuration, tasks, opts.damping)
        worst = max(worst, float(np.abs(got - want).max()))
        fast += bool(np.any(np.abs(want) > 0.999 * velocity.limit))
        rows = collision.compute_qp_inequalities(solver.configuration, opts.dt)
        near += bool(np.isfinite(rows.h).any())
        solver.configuration.integrate_inplace(want, opts.dt)
    print(f"largest difference {worst:.2e} rad/s; {fast} ticks at a speed limit, {near} with "
          "collision rows")
    assert worst < 1e-8
    assert fast >= 10 and near >= 10


def test_ik_set_up_is_reused_and_reposed(scene3: mujoco.MjModel) -> None:
    """A second IK on the same joints takes the first one's reduced model and mink set-up once
    the first is gone, re-frozen at its own posture (kinematics as the full model's there);
    two live IKs never share one."""
    first = ik.IK(scene3, _random_pose(scene3, 1), arm_joints("r"))
    model = first.reduced.model
    del first
    q = _random_pose(scene3, 2)
    second = ik.IK(scene3, q, arm_joints("r"))
    assert second.reduced.model is model
    full = mujoco.MjData(scene3)
    full.qpos[:] = q
    mujoco.mj_kinematics(scene3, full)
    small = second.configuration.data
    for site in ("index_tip_r", "palm_r", "gaze_l", "head_gaze"):
        np.testing.assert_allclose(small.site(site).xpos, full.site(site).xpos, atol=1e-9)
        np.testing.assert_allclose(small.site(site).xmat, full.site(site).xmat, atol=1e-9)
    np.testing.assert_allclose(small.geom("button1_cap").xpos, full.geom("button1_cap").xpos,
                               atol=1e-9)
    third = ik.IK(scene3, q, arm_joints("r"))
    assert third.reduced.model is not second.reduced.model


def test_each_ik_reports_its_set_up_time_to_the_listeners(scene3: mujoco.MjModel) -> None:
    """The timing hook `leo bench` uses: every IK built calls each listener with its own
    `setup_s` while the listener is in the list, and not after."""
    heard: list[float] = []
    ik.IK.setup_listeners.append(heard.append)
    try:
        fresh = ik.IK(scene3, _random_pose(scene3, 3), arm_joints("l"))
        fresh_s = fresh.setup_s
        del fresh
        reused = ik.IK(scene3, _random_pose(scene3, 4), arm_joints("l"))
    finally:
        ik.IK.setup_listeners.remove(heard.append)
    assert heard == [fresh_s, reused.setup_s]
    assert fresh_s > 0.0 and reused.setup_s > 0.0
    ik.IK(scene3, _random_pose(scene3, 5), arm_joints("l"))
    assert len(heard) == 2  # removed: no longer called


RACE = """
import threading
from control import ik

barrier = threading.Barrier(6)
errors = []


def read():
    barrier.wait()
    try:
        ik.mink.PostureTask, ik.mink.Configuration, ik.mink.solve_ik
    except Exception as error:
        errors.append(repr(error))


threads = [threading.Thread(target=read) for _ in range(6)]
for thread in threads:
    thread.start()
for thread in threads:
    thread.join()
print(errors)
"""


def test_threads_reading_mink_at_once_each_see_the_whole_module() -> None:
    """mink loads at its first use, in whichever thread: six of them at once (as tabs of
    leo serve do) all find `PostureTask`, in a fresh process where mink is not yet loaded."""
    done = subprocess.run([sys.executable, "-c", RACE], capture_output=True, text=True,
                          timeout=120, check=True)
    assert done.stdout.strip() == "[]", done.stdout + done.stderr
