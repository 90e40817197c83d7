"""The path check that skips samples (`PathChecker.check`) against the full scan at the control
rate (`PathChecker.first_contact`): the bound it skips by holds, and on paths that graze the
table, the chest and the other arm within fractions of a millimetre of the clearance, both
refuse the same paths with the same pair, time and distance."""

import mujoco
import numpy as np
import pytest

from control import collision
from control.collision import CLEARANCE, PathChecker
from control.errors import CollisionError
from control.limits import N_JOINTS, joint_limits
from control.trajectory import Motion, Part, plan

LEVELS = (-2e-4, -2e-5, 2e-5, 2e-4)
"""Least distances (m, from the clearance) the grazing paths are tuned to."""


def _home(model: mujoco.MjModel) -> np.ndarray:
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    return data.qpos.copy()


def _out_and_back(model: mujoco.MjModel, q: np.ndarray, pose: dict[str, float]) -> Motion:
    """A motion from q to the pose and back, planned as `gestures.motion` plans (unchecked)."""
    limits = joint_limits(model).subset(list(pose))
    start = q[[model.joint(j).qposadr[0] for j in pose]]
    target = np.clip(list(pose.values()), limits.lower, limits.upper)
    return Motion(q[:N_JOINTS], [Part(plan(start, [target, start], limits, hold=[0.1, 0.0]))])


def _toward(model: mujoco.MjModel, q: np.ndarray, pose: dict[str, float], s: float) -> dict:
    """The pose the fraction s of the way from q to `pose`."""
    now = {j: float(q[model.joint(j).qposadr[0]]) for j in pose}
    return {j: now[j] + s * (v - now[j]) for j, v in pose.items()}


def _grazing(model: mujoco.MjModel, q: np.ndarray, pose: dict[str, float],
             room: PathChecker, level: float) -> Motion:
    """The out-and-back motion towards `pose` that stops where the least distance is
    CLEARANCE + level (bisection on how far along it goes, distances at the turning pose)."""
    low, high = 0.0, 1.0
    for _ in range(30):
        s = 0.5 * (low + high)
        turn = q.copy()
        for joint, value in _toward(model, q, pose, s).items():
            turn[model.joint(joint).qposadr[0]] = value
        if room.closest([(0.0, turn[:N_JOINTS])], q).distance > CLEARANCE + level:
            low = s
        else:
            high = s
    return _out_and_back(model, q, _toward(model, q, pose, low))


@pytest.mark.parametrize(
    ("pose", "pair"),
    [
        ({"elbow_l": 0.0}, "table_top"),
        ({"shoulder_roll_l": -0.3, "shoulder_yaw_l": 1.2, "elbow_l": 2.3}, "chest_collision"),
        ({"shoulder_roll_r": 0.6, "shoulder_yaw_r": -1.2, "elbow_r": 2.3,
          "shoulder_roll_l": -0.6, "shoulder_yaw_l": 1.2, "elbow_l": 2.3}, "chest_collision"),
    ],
    ids=["hand to table", "arm across the chest", "both arms across"],
)
def test_skipping_check_refuses_what_the_full_scan_refuses(
    scene3: mujoco.MjModel, pose: dict[str, float], pair: str
) -> None:
    q = _home(scene3)
    checker = PathChecker(scene3)
    room = PathChecker(scene3, margin=0.01)
    refused = 0
    for level in LEVELS:
        motion = _grazing(scene3, q, pose, room, level)
        least = room.closest(room.sampled(motion), q)
        assert least.distance == pytest.approx(CLEARANCE + level, abs=1e-5)
        assert pair in least.pair
        full = checker.first_contact(checker.sampled(motion), q)
        assert (full is not None) == (level < 0.0)
        if full is None:
            checker.check(motion, q)
            continue
        with pytest.raises(CollisionError) as fast:
            checker.check(motion, q)
        refused += 1
        assert set(full.pair) == {fast.value.pair[0], fast.value.pair[1]}
        assert fast.value.time == full.time
        assert fast.value.distance == full.distance
    assert refused == 2


def test_no_point_of_a_geom_moves_farther_than_its_reach_bound(scene3: mujoco.MjModel) -> None:
    """Between random postures, the points of each collision geom's bounding sphere move at
    most sum over joints of reach x angle turned (`joint_reach`)."""
    rng = np.random.default_rng(3)
    reach = collision.joint_reach(scene3)
    geoms = collision.leo_collision_geoms(scene3)
    data = [mujoco.MjData(scene3), mujoco.MjData(scene3)]
    directions = np.vstack([np.eye(3), -np.eye(3)])
    tightest = np.inf
    for _ in range(200):
        qs = rng.uniform(*scene3.jnt_range[:N_JOINTS].T, size=(2, N_JOINTS))
        points = []
        for d, q in zip(data, qs, strict=True):
            d.qpos[:N_JOINTS] = q
            mujoco.mj_kinematics(scene3, d)
            radius = scene3.geom_rbound[geoms][:, None, None]
            turned = np.einsum("gij,kj->gki", d.geom_xmat[geoms].reshape(-1, 3, 3), directions)
            points.append(d.geom_xpos[geoms][:, None, :] + radius * turned)
        moved = np.linalg.norm(points[1] - points[0], axis=2).max(axis=1)
        bound = np.abs(qs[1] - qs[0]) @ reach
        assert np.all(moved <= bound + 1e-12)
        tightest = min(tightest, float((bound / np.maximum(moved, 1e-9)).min()))
    print(f"\nreach bound / largest move, tightest over 200 posture pairs: {tightest:.2f}")


def test_peak_accelerations_are_ruckigs(scene3: mujoco.MjModel) -> None:
    """The acceleration bound is the motion's own peak, no lower than any sample's."""
    q = _home(scene3)
    motion = _out_and_back(scene3, q, {"elbow_l": 0.5, "shoulder_yaw_l": 0.8})
    moving, peak = collision.moving_joints(motion)
    assert {scene3.joint(j).name for j in moving} == {"elbow_l", "shoulder_yaw_l"}
    times = np.arange(0.0, motion.duration, 1e-4)
    sampled = np.abs(motion.sample_many(times)[2][:, moving]).max(axis=0)
    assert np.all(peak >= sampled - 1e-9)
    np.testing.assert_allclose(peak, sampled, rtol=1e-3)
