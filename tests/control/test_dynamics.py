"""Pinocchio dynamics against MuJoCo's, armature included, in MuJoCo's joint order."""

import mujoco
import numpy as np
import pytest

from control.dynamics import Dynamics
from control.errors import DynamicsError
from control.limits import N_JOINTS
from description.scene import build_scene

TOL = 1e-6
N_STATES = 50


@pytest.fixture(scope="module")
def contact_free():
    """A 3-button scene without contacts or dry friction (constraints both), so mj_inverse is
    pure rigid-body dynamics."""
    model = build_scene(["red", "green", "blue"])
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
    model.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_FRICTIONLOSS
    return model, mujoco.MjData(model)


def random_states(model, n, seed=0):
    rng = np.random.default_rng(seed)
    lower, upper = model.jnt_range[:N_JOINTS].T
    for _ in range(n):
        yield (
            rng.uniform(lower, upper),
            rng.normal(scale=2.0, size=N_JOINTS),
            rng.normal(scale=20.0, size=N_JOINTS),
        )


def mujoco_inverse(model, data, q, qd, qdd):
    """MuJoCo's joint torques for (q, qd, qdd), the passive damping added back."""
    data.qpos[:] = 0.0
    data.qvel[:] = 0.0
    data.qacc[:] = 0.0
    data.qpos[:N_JOINTS], data.qvel[:N_JOINTS], data.qacc[:N_JOINTS] = q, qd, qdd
    mujoco.mj_inverse(model, data)
    return data.qfrc_inverse[:N_JOINTS] + data.qfrc_passive[:N_JOINTS]


def test_armature_and_damping_come_from_mujoco(scene3, dynamics):
    for name in ("torso_pitch", "eye_pan_l", "jaw", "index_curl_r"):
        joint = dynamics.model.joints[dynamics.model.getJointId(name)]
        dof = scene3.joint(name).dofadr[0]
        assert dynamics.model.armature[joint.idx_v] == scene3.dof_armature[dof]
        assert dynamics.damping[scene3.joint(name).id] == scene3.dof_damping[dof]
    assert dynamics.names == tuple(scene3.joint(i).name for i in range(N_JOINTS))


def test_inverse_dynamics_matches_mj_inverse(contact_free, dynamics):
    model, data = contact_free
    worst = 0.0
    for q, qd, qdd in random_states(model, N_STATES):
        expected = mujoco_inverse(model, data, q, qd, qdd)
        tau = dynamics.inverse_dynamics(q, qd, qdd)
        worst = max(worst, np.max(np.abs(tau - expected)) / max(1.0, np.max(np.abs(expected))))
    assert worst < TOL


def test_gravity_matches_mujoco_bias_at_rest(contact_free, dynamics):
    model, data = contact_free
    for q, _, _ in random_states(model, 10, seed=1):
        zero = np.zeros(N_JOINTS)
        expected = mujoco_inverse(model, data, q, zero, zero)
        np.testing.assert_allclose(dynamics.gravity(q), expected, atol=TOL)


def test_mass_matrix_matches_mujoco_with_armature(contact_free, dynamics):
    model, data = contact_free
    full = np.zeros((model.nv, model.nv))
    for q, _, _ in random_states(model, 10, seed=2):
        data.qpos[:N_JOINTS] = q
        mujoco.mj_forward(model, data)
        mujoco.mj_fullM(model, data, full)
        np.testing.assert_allclose(dynamics.mass_matrix(q), full[:N_JOINTS, :N_JOINTS], atol=TOL)


def test_a_urdf_of_another_robot_is_refused(scene3, tmp_path):
    urdf = tmp_path / "stick.urdf"
    urdf.write_text(
        '<robot name="stick"><link name="a"/><link name="b">'
        '<inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/>'
        '</inertial></link><joint name="hinge" type="revolute"><parent link="a"/>'
        '<child link="b"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" '
        'velocity="1"/></joint></robot>'
    )
    with pytest.raises(DynamicsError, match="expected 65 hinges"):
        Dynamics(scene3, urdf)
