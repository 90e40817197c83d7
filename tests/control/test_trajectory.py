"""Trajectory planning and composition: waypoints hit at rest, limits kept, idle joints still."""

import numpy as np
import pytest

from control.errors import ControlError, TrajectoryError
from control.limits import GROUP_LIMITS, N_JOINTS, Limits
from control.runner import SHOWCASE_POSES, pose, ready_pose
from control.trajectory import Motion, Part, plan

DT = 0.001


def sampled(reference, dt: float = DT) -> tuple[np.ndarray, ...]:
    """Reference samples on a fine grid through the end: (t, q, qd, qdd)."""
    t = np.arange(0.0, reference.duration + dt, dt)
    q, qd, qdd = (np.array(x) for x in zip(*(reference.sample(s) for s in t), strict=True))
    return t, q, qd, qdd


def assert_within_limits(q, qd, qdd, limits: Limits, dt: float) -> None:
    """Samples respect position range, velocity, acceleration and (finite-difference) jerk."""
    assert np.all(q >= limits.lower - 1e-9) and np.all(q <= limits.upper + 1e-9)
    assert np.all(np.abs(qd) <= limits.velocity * (1 + 1e-9) + 1e-9)
    assert np.all(np.abs(qdd) <= limits.acceleration * (1 + 1e-9) + 1e-9)
    jerk = np.diff(qdd, axis=0) / dt
    assert np.all(np.abs(jerk) <= limits.jerk * (1 + 1e-6) + 1e-6)


@pytest.fixture
def full_body(scene3, limits):
    """ready -> arms up, head turned -> lean and look -> ready."""
    q0 = ready_pose(scene3)
    waypoints = [pose(scene3, p) for p in SHOWCASE_POSES.values()] + [q0]
    return q0, np.array(waypoints), plan(q0, waypoints, limits)


def test_group_limits_rank_face_fast_torso_slow():
    speed = {g: lim.velocity for g, lim in GROUP_LIMITS.items()}
    assert speed["eyes"] >= max(speed["brows"], speed["mouth"], speed["ears"])
    assert min(speed["eyelids"], speed["brows"], speed["mouth"], speed["ears"]) > speed["neck"]
    assert speed["neck"] > speed["arms"] > speed["torso"]
    assert speed["hands"] > speed["arms"]
    assert min(speed.values()) == speed["torso"]


def test_limits_cover_leo_in_mujoco_order(scene3, limits):
    assert len(limits) == N_JOINTS
    assert limits.names == tuple(scene3.joint(i).name for i in range(N_JOINTS))
    np.testing.assert_array_equal(limits.lower, scene3.jnt_range[:N_JOINTS, 0])
    eyes = limits.subset(["eye_pan_l", "eye_tilt_r"])
    assert eyes.joints.tolist() == [scene3.joint("eye_pan_l").id, scene3.joint("eye_tilt_r").id]
    slow = eyes.scaled(0.5)
    np.testing.assert_allclose(slow.jerk, eyes.jerk / 8)
    with pytest.raises(ControlError, match="unknown joint 'tail'"):
        limits.subset(["tail"])


def test_reaches_each_waypoint_at_rest_at_its_time(full_body):
    _, waypoints, trajectory = full_body
    assert len(trajectory.waypoint_times) == len(waypoints)
    assert trajectory.waypoint_times[-1] == pytest.approx(trajectory.duration)
    for t, waypoint in zip(trajectory.waypoint_times, waypoints, strict=True):
        q, qd, qdd = trajectory.sample(t)
        np.testing.assert_allclose(q, waypoint, atol=1e-9)
        np.testing.assert_allclose(qd, 0.0, atol=1e-9)
        np.testing.assert_allclose(qdd, 0.0, atol=1e-9)


def test_holds_the_final_state_after_the_end(full_body):
    q0, _, trajectory = full_body
    for t in (trajectory.duration, trajectory.duration + 0.01, trajectory.duration + 100.0):
        q, qd, qdd = trajectory.sample(t)
        np.testing.assert_array_equal(q, q0)
        assert not qd.any() and not qdd.any()
    q, qd, _ = trajectory.sample(-1.0)
    np.testing.assert_array_equal(q, q0)
    assert not qd.any()


def test_sampled_reference_respects_every_limit(full_body, limits):
    _, q, qd, qdd = sampled(full_body[2])
    assert_within_limits(q, qd, qdd, limits, DT)
    peak = np.max(np.abs(qd), axis=0) / limits.velocity
    assert peak.max() > 0.99, "some joint should move at its velocity limit (time-optimal)"


def test_joints_that_do_not_change_hold_exactly(scene3, limits):
    q0 = ready_pose(scene3)
    nod = pose(scene3, {"head_pitch": 0.3})
    nod_and_ears = pose(scene3, {"head_pitch": 0.3, "ear_pitch_l": 0.6})
    trajectory = plan(q0, [nod, nod_and_ears, q0], limits)
    _, q, _, _ = sampled(trajectory)
    moved = np.flatnonzero(np.ptp(q, axis=0) > 0.0)
    assert moved.tolist() == sorted([scene3.joint("head_pitch").id, scene3.joint("ear_pitch_l").id])
    ear = scene3.joint("ear_pitch_l").id
    first = np.arange(0.0, trajectory.waypoint_times[0], DT)
    assert all(trajectory.sample(t)[0][ear] == q0[ear] for t in first)
    head = scene3.joint("head_pitch").id
    between = np.arange(trajectory.waypoint_times[0], trajectory.waypoint_times[1], DT)
    assert all(trajectory.sample(t)[0][head] == nod[head] for t in between)


def test_hold_rests_on_each_waypoint(scene3, limits):
    q0 = ready_pose(scene3)
    target = pose(scene3, {"jaw": 0.3})
    plain = plan(q0, [target, q0], limits)
    held = plan(q0, [target, q0], limits, hold=[0.25, 0.1])
    assert held.duration == pytest.approx(plain.duration + 0.35)
    t_reach = held.waypoint_times[0]
    for t in np.linspace(t_reach, t_reach + 0.25, 7):
        np.testing.assert_array_equal(held.sample(t)[0], target)


def test_min_duration_stretches_a_segment(scene3, limits):
    q0 = ready_pose(scene3)
    target = pose(scene3, {"ear_pitch_l": 0.5, "ear_pitch_r": 0.5})
    fast = plan(q0, [target], limits)
    slow = plan(q0, [target], limits, min_duration=3 * fast.duration)
    assert slow.duration == pytest.approx(3 * fast.duration)
    np.testing.assert_allclose(slow.q_end, target)


def test_starts_with_a_velocity_and_brakes_within_limits(scene3, limits):
    q0 = ready_pose(scene3)
    qd0 = np.zeros(N_JOINTS)
    qd0[scene3.joint("neck_yaw").id] = 1.5
    trajectory = plan(q0, [q0], limits, qd_start=qd0)
    q, qd, _ = trajectory.sample(0.0)
    np.testing.assert_array_equal(qd, qd0)
    np.testing.assert_allclose(trajectory.q_end, q0, atol=1e-12)
    _, q, qd, qdd = sampled(trajectory)
    assert_within_limits(q, qd, qdd, limits, DT)


def test_subset_plan_covers_only_its_joints(limits):
    ears = limits.subset(["ear_pitch_l", "ear_pitch_r"])
    trajectory = plan([0.1, 0.1], [[0.7, 0.7], [-0.5, -0.5]], ears)
    assert trajectory.names == ("ear_pitch_l", "ear_pitch_r")
    assert trajectory.sample(1.0)[0].shape == (2,)
    one = limits.subset(["jaw"])
    np.testing.assert_allclose(plan([0.0], [0.3, 0.1], one).q_end, [0.1])


@pytest.mark.parametrize(
    ("waypoints", "message"),
    [
        ([[3.0, 0.0]], r"ear_pitch_l = 3\.0000 rad is outside its range"),
        ([[np.nan, 0.0]], "not finite"),
        ([[0.1, 0.2, 0.3]], r"\(k, 2\) array"),
        ([], r"\(k, 2\) array"),
    ],
)
def test_bad_waypoints_raise_clear_errors(limits, waypoints, message):
    ears = limits.subset(["ear_pitch_l", "ear_pitch_r"])
    with pytest.raises(TrajectoryError, match=message):
        plan([0.0, 0.0], waypoints, ears)


def test_bad_start_and_hold_raise(limits):
    ears = limits.subset(["ear_pitch_l", "ear_pitch_r"])
    with pytest.raises(TrajectoryError, match="q_start has 3 values for 2 joints"):
        plan([0.0, 0.0, 0.0], [[0.1, 0.1]], ears)
    with pytest.raises(TrajectoryError, match="hold must be finite and non-negative"):
        plan([0.0, 0.0], [[0.1, 0.1]], ears, hold=-1.0)
    with pytest.raises(TrajectoryError, match="hold has 2 values for 1 waypoints"):
        plan([0.0, 0.0], [[0.1, 0.1]], ears, hold=[0.1, 0.2])


def test_motion_runs_disjoint_sets_in_parallel(scene3, limits):
    q0 = ready_pose(scene3)
    head = limits.subset(["neck_pitch", "head_pitch"])
    ears = limits.subset(["ear_pitch_l", "ear_pitch_r"])
    nod = plan(q0[head.joints], [[0.2, 0.3], q0[head.joints]], head)
    perk = plan(q0[ears.joints], [[0.7, 0.7]], ears)
    motion = Motion(q0, [Part(perk, start=0.4), Part(nod)])
    assert motion.duration == pytest.approx(max(nod.duration, 0.4 + perk.duration))
    others = np.setdiff1d(np.arange(N_JOINTS), np.concatenate([head.joints, ears.joints]))
    for t in np.linspace(0.0, motion.duration + 0.5, 57):
        q, qd, qdd = motion.sample(t)
        np.testing.assert_array_equal(q[head.joints], nod.sample(t)[0])
        np.testing.assert_array_equal(qd[ears.joints], perk.sample(t - 0.4)[1] * (t >= 0.4))
        np.testing.assert_array_equal(q[ears.joints], perk.sample(max(t - 0.4, 0.0))[0])
        np.testing.assert_array_equal(q[others], q0[others])
        assert not qd[others].any() and not qdd[others].any()
    np.testing.assert_allclose(motion.q_end[ears.joints], [0.7, 0.7])
    _, q, qd, qdd = sampled(motion)
    assert_within_limits(q, qd, qdd, limits, DT)


def test_motion_chains_parts_of_one_joint_set(limits):
    ears = limits.subset(["ear_yaw_l", "ear_yaw_r"])
    base = np.zeros(N_JOINTS)
    out = plan([0.0, 0.0], [[0.4, 0.4]], ears)
    back = plan(out.q_end, [[0.0, 0.0]], ears)
    motion = Motion(base, [Part(back, start=out.duration + 0.2), Part(out)])
    np.testing.assert_allclose(motion.sample(out.duration + 0.1)[0][ears.joints], [0.4, 0.4])
    np.testing.assert_allclose(motion.q_end[ears.joints], [0.0, 0.0])


def test_motion_refuses_overlaps_and_jumps(limits):
    ears = limits.subset(["ear_yaw_l", "ear_yaw_r"])
    base = np.zeros(N_JOINTS)
    out = plan([0.0, 0.0], [[0.4, 0.4]], ears)
    back = plan(out.q_end, [[0.0, 0.0]], ears)
    with pytest.raises(TrajectoryError, match="while an earlier part still moves them"):
        Motion(base, [Part(out), Part(back, start=out.duration / 2)])
    with pytest.raises(TrajectoryError, match="does not start where ear_yaw_l is"):
        Motion(base, [Part(back)])
    with pytest.raises(TrajectoryError, match="base has 2 values"):
        Motion([0.0, 0.0], [Part(out)])


@pytest.mark.parametrize("seed", range(3))
def test_sampling_many_times_at_once_is_sampling_each(limits, seed):
    """The vectorised phases of sample_many against ruckig's own at_time, through sample:
    starts at rest, with a velocity to brake from, and several waypoints."""
    rng = np.random.default_rng(seed)
    joints = limits.subset(list(limits.names[:12]))
    middle = (joints.lower + joints.upper) / 2
    span = (joints.upper - joints.lower) / 4
    waypoints = middle + rng.uniform(-1, 1, (3, len(joints))) * span
    start_velocity = rng.uniform(-1, 1, len(joints)) * joints.velocity * 1.5 * (seed > 0)
    trajectory = plan(middle, waypoints, joints, qd_start=start_velocity)
    times = np.sort(rng.uniform(0.0, trajectory.duration * 1.05, 400))
    many = trajectory.sample_many(times)
    for k, t in enumerate(times):
        for array, one in zip(many, trajectory.sample(t), strict=True):
            np.testing.assert_allclose(array[k], one, atol=1e-12)
