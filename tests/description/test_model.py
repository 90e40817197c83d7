"""Leo's MJCF: the 65 joints of the DESIGN, their physics, the sites, and that every joint shows."""

import mujoco
import numpy as np
import pytest

from description import LEO_XML
from description.joints import GROUP_OF, JOINT_GROUPS, JOINT_NAMES

SITES = ("index_tip_l", "index_tip_r", "palm_l", "palm_r", "gaze_l", "gaze_r", "head_gaze")
FACE_SITES = (
    "ear_tip_l", "ear_tip_r", "brow_inner_tip_l", "brow_inner_tip_r", "brow_outer_tip_l",
    "brow_outer_tip_r", "lid_upper_edge_l", "lid_upper_edge_r", "lid_lower_edge_l",
    "lid_lower_edge_r", "mouth_corner_l", "mouth_corner_r", "lip_upper_mid", "lip_lower_mid",
    "nose_tip",
)
GROUP_SIZES = {
    "torso": 3, "neck": 4, "eyes": 4, "eyelids": 4, "brows": 4, "ears": 4, "mouth": 12,
    "arms": 14, "hands": 16,
}


@pytest.fixture(scope="module")
def model() -> mujoco.MjModel:
    return mujoco.MjModel.from_xml_path(str(LEO_XML))


def test_joint_table_matches_design(model: mujoco.MjModel) -> None:
    assert {g: len(j) for g, j in JOINT_GROUPS.items()} == GROUP_SIZES
    names = {model.joint(i).name for i in range(model.njnt)}
    assert model.njnt == model.nq == model.nv == model.nu == 65
    assert names == set(JOINT_NAMES)
    assert set(GROUP_OF) == names


def test_every_joint_is_a_limited_damped_hinge(model: mujoco.MjModel) -> None:
    assert np.all(model.jnt_type == mujoco.mjtJoint.mjJNT_HINGE)
    assert np.all(model.jnt_limited == 1)
    assert np.all(model.jnt_range[:, 1] - model.jnt_range[:, 0] > 0.2)
    assert np.all(model.jnt_range[:, 1] - model.jnt_range[:, 0] < 2 * np.pi)
    assert np.all(model.dof_armature > 0)
    assert np.all(model.dof_damping > 0)


def test_one_torque_motor_per_joint(model: mujoco.MjModel) -> None:
    driven = sorted(model.actuator_trnid[:, 0])
    assert driven == list(range(65))
    assert np.all(model.actuator_gear[:, 0] == 1)
    assert np.all(model.actuator_forcelimited == 1)
    lo, hi = model.actuator_forcerange.T
    assert np.all(lo < 0) and np.all(hi > 0)
    assert np.all(model.actuator_gaintype == mujoco.mjtGain.mjGAIN_FIXED)
    assert np.all(model.actuator_biastype == mujoco.mjtBias.mjBIAS_NONE)


def test_plausible_masses(model: mujoco.MjModel) -> None:
    moving = model.body_mass[1:][model.body_weldid[1:] != 0]
    assert moving.size == model.nbody - 2  # all but world and the fixed base
    assert np.all(moving > 1e-5)
    assert np.all(model.body_inertia[2:] > 0)
    assert 3.0 < model.body_mass.sum() < 12.0


def test_height_is_about_076_m(model: mujoco.MjModel) -> None:
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    top = max(
        data.geom_xpos[g][2] + model.geom_rbound[g]
        for g in range(model.ngeom)
        if model.geom_group[g] == 2
    )
    bottom = min(
        data.geom_xpos[g][2] - model.geom_rbound[g]
        for g in range(model.ngeom)
        if model.geom_group[g] == 2
    )
    assert 0.66 < top - bottom < 0.86


def test_sites_cameras_and_home_keyframe(model: mujoco.MjModel) -> None:
    for site in (*SITES, *FACE_SITES):
        assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, site) >= 0, site
    for camera in ("leo_eye", "face"):
        assert mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, camera) >= 0, camera
    key = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_KEY, "home")
    assert key >= 0
    q = model.key_qpos[key]
    lo, hi = model.jnt_range.T
    assert np.all((q >= lo) & (q <= hi))


def test_visual_and_collision_geoms_are_separate(model: mujoco.MjModel) -> None:
    visual = model.geom_group == 2
    collision = model.geom_group == 3
    assert np.all(visual | collision)
    assert np.all(model.geom_contype[visual] == 0) and np.all(model.geom_conaffinity[visual] == 0)
    assert np.all(model.geom_contype[collision] == 1)
    assert np.all(model.geom_conaffinity[collision] == 3)  # the world and Leo itself
    assert collision.sum() >= 20


def _half_extents(model: mujoco.MjModel, geom: int) -> np.ndarray:
    """Half extents of a primitive geom's bounding box in its own frame."""
    size = model.geom_size[geom]
    kind = model.geom_type[geom]
    if kind == mujoco.mjtGeom.mjGEOM_SPHERE:
        return np.full(3, size[0])
    if kind in (mujoco.mjtGeom.mjGEOM_CAPSULE, mujoco.mjtGeom.mjGEOM_CYLINDER):
        return np.array([size[0], size[0], size[1]])
    return size.copy()


def _in_subtree(model: mujoco.MjModel, body: int, root: int) -> bool:
    while body not in (0, root):
        body = model.body_parentid[body]
    return body == root


def _subtree_points(model: mujoco.MjModel, data: mujoco.MjData, root: int) -> np.ndarray:
    """Corners of the bounding boxes of every visual geom in a body's subtree, in world."""
    signs = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)])
    points = [
        data.geom_xpos[g] + (signs * _half_extents(model, g)) @ data.geom_xmat[g].reshape(3, 3).T
        for g in range(model.ngeom)
        if model.geom_group[g] == 2 and _in_subtree(model, model.geom_bodyid[g], root)
    ]
    return np.concatenate(points)


@pytest.mark.parametrize("joint", JOINT_NAMES)
def test_every_joint_visibly_moves_its_part(model: mujoco.MjModel, joint: str) -> None:
    data = mujoco.MjData(model)
    j = model.joint(joint).id
    lo, hi = model.jnt_range[j]
    body = model.jnt_bodyid[j]
    data.qpos[j] = (lo + hi) / 2
    mujoco.mj_kinematics(model, data)
    before = _subtree_points(model, data, body)
    data.qpos[j] = hi
    mujoco.mj_kinematics(model, data)
    after = _subtree_points(model, data, body)
    assert np.linalg.norm(after - before, axis=1).max() >= 0.002
