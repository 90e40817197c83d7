"""The generated URDF against MuJoCo: file freshness, parsers, kinematics and dynamics.

Pinocchio-from-URDF must agree with MuJoCo to 1e-6 on site poses, site Jacobians, gravity torques
and the mass matrix (less armature, which URDF cannot carry), over random configurations.
"""

import xml.etree.ElementTree as ET

import mujoco
import numpy as np
import pinocchio as pin
import pytest
import yourdfpy

from description import LEO_URDF, LEO_XML
from description.joints import velocity_limits
from description.urdf import check_urdf, mat_to_rpy, urdf_from_model

TOL = 1e-6
N_CONFIGS = 200

# A small tree exercising everything the exporter converts: a tilted base pose, joint positions off
# the body origin, tilted axes, a branch, a jointless body rotated by exactly 90 degrees about y
# (rpy gimbal lock), full inertias (non-trivial iquat), capsules, ellipsoids, a geared motor,
# a textured material, non-default gravity and sites with rotated frames, one at gimbal lock.
SYNTHETIC_XML = """
<mujoco model="synthetic">
  <compiler angle="radian" eulerseq="XYZ"/>
  <option gravity="0.4 -0.3 -9.7"/>
  <asset>
    <material name="red" rgba="0.8 0.1 0.1 1"/>
    <texture name="fur" type="2d" builtin="flat" rgb1="0.5 0.4 0.2" width="8" height="8"/>
    <material name="fur" texture="fur"/>
  </asset>
  <default>
    <joint armature="0.01" damping="0.2" frictionloss="0.05"/>
    <geom contype="0" conaffinity="0" group="2" density="800"/>
    <motor ctrlrange="-1 1"/>
    <default class="collision">
      <geom contype="1" conaffinity="1" group="3"/>
    </default>
  </default>
  <worldbody>
    <body name="base" pos="0.1 -0.2 0.3" quat="0.9 0.1 -0.2 0.3">
      <geom type="box" size="0.1 0.05 0.02"/>
      <body name="link1" pos="0 0 0.1" euler="0.2 -0.4 0.7">
        <joint name="j1" pos="0.01 0.02 -0.03" axis="0.3 0.4 0.866" range="-1 1.5"/>
        <inertial pos="0.01 0 0.05" mass="0.5"
                  fullinertia="0.002 0.003 0.004 0.0005 -0.0003 0.0002"/>
        <geom type="capsule" size="0.02" fromto="0 0 0 0 0.05 0.1" material="red"/>
        <geom class="collision" type="capsule" size="0.02" fromto="0 0 0 0 0.05 0.1"/>
        <body name="link2" pos="0 0.05 0.1" euler="0.3 -0.2 0.1">
          <joint name="j2" pos="0 -0.01 0.02" axis="1 1 0" range="-2 0.5"/>
          <geom type="ellipsoid" size="0.03 0.02 0.05" pos="0.02 0 0.03" euler="0.1 0.2 0.3"
                rgba="0.1 0.7 0.2 1"/>
          <geom class="collision" type="cylinder" size="0.02 0.04" euler="1 0 0"/>
          <body name="bracket" pos="0.04 0 0.06" quat="1 0 1 0">
            <geom type="sphere" size="0.015" pos="0.01 0 0"/>
            <body name="link3" pos="0 0 0.05">
              <joint name="j3" pos="0.005 0.005 0" axis="0 0.6 0.8" range="-0.5 2"/>
              <inertial pos="0.02 0.01 0" mass="0.2"
                        fullinertia="0.0004 0.0002 0.0003 -0.00005 0.00002 0.00003"/>
              <site name="tip" pos="0.03 0.01 0.02" euler="0.3 1.5707963267948966 0.4"/>
            </body>
          </body>
        </body>
        <body name="side" pos="0.02 -0.03 0.05" quat="0.5 0.5 -0.5 0.5">
          <joint name="j4" pos="0.01 0 0" axis="0 -1 0" range="-1.2 0.3"/>
          <geom type="box" size="0.02 0.01 0.03" pos="0.02 0 0" material="fur"/>
          <site name="side_site" pos="0.04 0 0.01" euler="-0.5 0.2 2.5"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <motor joint="j1" forcerange="-2 2" gear="2"/>
    <motor joint="j2" forcerange="-1 1.5"/>
    <motor joint="j3" forcerange="-0.5 0.5"/>
    <motor joint="j4" forcerange="-0.8 0.8"/>
  </actuator>
</mujoco>
"""

LEO_JACOBIAN_SITES = ("index_tip_l", "index_tip_r")


@pytest.fixture(scope="module")
def synthetic_model() -> mujoco.MjModel:
    return mujoco.MjModel.from_xml_string(SYNTHETIC_XML)


@pytest.fixture(scope="module")
def leo_model() -> mujoco.MjModel:
    return mujoco.MjModel.from_xml_path(str(LEO_XML))


def _pin_model(urdf: str, mj_model: mujoco.MjModel) -> pin.Model:
    """Pinocchio model of a URDF text, with MuJoCo's gravity vector."""
    model = pin.buildModelFromXML(urdf)
    model.gravity.linear = mj_model.opt.gravity.copy()
    return model


def _angle(rot: np.ndarray) -> float:
    return float(np.linalg.norm(pin.log3(rot)))


def max_errors(
    mj_model: mujoco.MjModel,
    pin_model: pin.Model,
    jacobian_sites: tuple[str, ...],
    n_configs: int = N_CONFIGS,
    seed: int = 0,
) -> dict[str, float]:
    """Largest MuJoCo vs Pinocchio disagreement over random configurations within the ranges."""
    mj_data, pin_data = mujoco.MjData(mj_model), pin_model.createData()
    names = [mj_model.joint(j).name for j in range(mj_model.njnt)]
    pin_joints = [pin_model.joints[pin_model.getJointId(name)] for name in names]
    q_index = [joint.idx_q for joint in pin_joints]
    v_index = np.array([joint.idx_v for joint in pin_joints])[mj_model.jnt_dofadr.argsort()]
    sites = [mj_model.site(s).name for s in range(mj_model.nsite)]
    frames = [pin_model.getFrameId(name) for name in sites]
    armature = np.diag(mj_model.dof_armature)
    rng = np.random.default_rng(seed)
    errors = dict.fromkeys(("position", "orientation", "jacobian", "gravity", "mass_matrix"), 0.0)
    jacp, jacr = np.zeros((3, mj_model.nv)), np.zeros((3, mj_model.nv))
    mass = np.zeros((mj_model.nv, mj_model.nv))
    for _ in range(n_configs):
        qpos = rng.uniform(*mj_model.jnt_range.T)
        mj_data.qpos[mj_model.jnt_qposadr] = qpos
        mj_data.qvel[:] = 0
        mujoco.mj_forward(mj_model, mj_data)
        q = np.zeros(pin_model.nq)
        q[q_index] = qpos
        pin.computeJointJacobians(pin_model, pin_data, q)
        pin.updateFramePlacements(pin_model, pin_data)
        for site, frame in zip(sites, frames, strict=True):
            placement = pin_data.oMf[frame]
            mj_rot = mj_data.site(site).xmat.reshape(3, 3)
            position = np.abs(placement.translation - mj_data.site(site).xpos).max()
            errors["position"] = max(errors["position"], position)
            orientation = _angle(placement.rotation.T @ mj_rot)
            errors["orientation"] = max(errors["orientation"], orientation)
            if site in jacobian_sites:
                mujoco.mj_jacSite(mj_model, mj_data, jacp, jacr, mj_model.site(site).id)
                jac = pin.getFrameJacobian(
                    pin_model, pin_data, frame, pin.ReferenceFrame.LOCAL_WORLD_ALIGNED
                )[:, v_index]
                jacobian = np.abs(jac - np.vstack([jacp, jacr])).max()
                errors["jacobian"] = max(errors["jacobian"], jacobian)
        gravity = pin.computeGeneralizedGravity(pin_model, pin_data, q)[v_index]
        errors["gravity"] = max(errors["gravity"], np.abs(gravity - mj_data.qfrc_bias).max())
        crba = pin.crba(pin_model, pin_data, q)
        crba = np.triu(crba) + np.triu(crba, 1).T
        mujoco.mj_fullM(mj_model, mj_data, mass)
        mass_matrix = np.abs(crba[np.ix_(v_index, v_index)] - (mass - armature)).max()
        errors["mass_matrix"] = max(errors["mass_matrix"], mass_matrix)
    return errors


def _assert_agree(errors: dict[str, float]) -> None:
    print({key: f"{value:.2e}" for key, value in errors.items()})
    assert max(errors.values()) < TOL, errors


# --- the exporter, on the synthetic model -------------------------------------------------------


def test_rpy_round_trips_including_gimbal_lock() -> None:
    rng = np.random.default_rng(1)
    quats = [rng.normal(size=4) for _ in range(100)]
    quats += [np.array([1.0, 0.0, 1.0, 0.0]), np.array([1.0, 0.3, -1.0, 0.3])]
    for quat in quats:
        mat = np.zeros(9)
        mujoco.mju_quat2Mat(mat, quat / np.linalg.norm(quat))
        rebuilt = pin.rpy.rpyToMatrix(*mat_to_rpy(mat.reshape(3, 3)))
        assert np.abs(rebuilt - mat.reshape(3, 3)).max() < 1e-12


def test_synthetic_export_is_deterministic(synthetic_model: mujoco.MjModel) -> None:
    again = mujoco.MjModel.from_xml_string(SYNTHETIC_XML)
    assert urdf_from_model(synthetic_model) == urdf_from_model(again)


def test_synthetic_structure(synthetic_model: mujoco.MjModel) -> None:
    robot = ET.fromstring(urdf_from_model(synthetic_model))
    links = {link.get("name"): link for link in robot.findall("link")}
    joints = {joint.get("name"): joint for joint in robot.findall("joint")}
    bodies = {"world", "base", "link1", "link2", "bracket", "link3", "side"}
    assert set(links) == bodies | {"tip", "side_site"}
    assert joints["world_to_base"].get("type") == "fixed"
    assert joints["link2_to_bracket"].get("type") == "fixed"
    j1 = joints["j1"]
    assert j1.get("type") == "revolute"
    limit = {"lower": "-1", "upper": "1.5", "effort": "4", "velocity": "10"}  # effort: gear * 2
    assert j1.find("limit").attrib == limit
    assert j1.find("dynamics").attrib == {"damping": "0.2", "friction": "0.05"}
    # A capsule is a cylinder and two end spheres, in both visual and collision.
    for tag in ("visual", "collision"):
        shapes = [e.find("geometry")[0].tag for e in links["link1"].findall(tag)]
        assert shapes == ["cylinder", "sphere", "sphere"]
    ellipsoid = links["link2"].find("visual/geometry/sphere")
    assert float(ellipsoid.get("radius")) == pytest.approx(np.mean([0.03, 0.02, 0.05]))
    colors = {m.get("name"): m.find("color").get("rgba") for m in robot.findall("material")}
    assert colors["red"] == "0.8 0.1 0.1 1"
    assert colors["fur"] == "0.5 0.4 0.2 1"  # the texture's mean colour
    assert links["link2"].find("visual/material").get("name") == "rgba_0.1_0.7_0.2_1"
    assert links["link2"].find("collision/geometry/cylinder") is not None


def test_synthetic_velocity_limit_argument(synthetic_model: mujoco.MjModel) -> None:
    robot = ET.fromstring(urdf_from_model(synthetic_model, velocity_limit=3.5))
    assert {limit.get("velocity") for limit in robot.iter("limit")} == {"3.5"}


def test_synthetic_velocity_limit_numeric() -> None:
    custom = '<custom><numeric name="velocity_limit" data="1 2 3 4"/></custom><worldbody>'
    model = mujoco.MjModel.from_xml_string(SYNTHETIC_XML.replace("<worldbody>", custom))
    robot = ET.fromstring(urdf_from_model(model))
    joints = robot.findall("joint[limit]")
    velocity = {joint.get("name"): joint.find("limit").get("velocity") for joint in joints}
    assert [velocity[f"j{i}"] for i in range(1, 5)] == ["1", "2", "3", "4"]


def test_unsupported_joint_is_rejected() -> None:
    model = mujoco.MjModel.from_xml_string(
        '<mujoco><worldbody><body name="b"><joint name="ball" type="ball"/>'
        '<geom size="0.1"/></body></worldbody></mujoco>'
    )
    with pytest.raises(ValueError, match="ball"):
        urdf_from_model(model)


def test_synthetic_parsers(synthetic_model: mujoco.MjModel, tmp_path) -> None:
    path = tmp_path / "synthetic.urdf"
    path.write_text(urdf_from_model(synthetic_model))
    assert check_urdf(path) == []


def test_check_urdf_reports_problems(tmp_path) -> None:
    path = tmp_path / "broken.urdf"
    path.write_text(
        '<robot name="broken"><link name="a"/><link name="b"/>'
        '<joint name="j" type="revolute"><parent link="a"/><child link="b"/></joint></robot>'
    )
    assert check_urdf(path)


def test_synthetic_matches_mujoco(synthetic_model: mujoco.MjModel) -> None:
    pin_model = _pin_model(urdf_from_model(synthetic_model), synthetic_model)
    assert pin_model.nq == synthetic_model.njnt
    sites = tuple(synthetic_model.site(s).name for s in range(synthetic_model.nsite))
    _assert_agree(max_errors(synthetic_model, pin_model, sites))


# --- Leo: the checked-in description/leo.urdf ----------------------------------------------------


def test_leo_urdf_is_up_to_date(leo_model: mujoco.MjModel) -> None:
    assert LEO_URDF.read_text() == urdf_from_model(leo_model, velocity_limits()), (
        "description/leo.urdf is stale: run `python -m description.urdf`"
    )


def test_leo_urdf_loads(leo_model: mujoco.MjModel) -> None:
    pin_model = pin.buildModelFromUrdf(str(LEO_URDF))
    assert pin_model.nq == 65
    mj_names = {leo_model.joint(j).name for j in range(leo_model.njnt)}
    assert set(list(pin_model.names)[1:]) == mj_names
    urdf = yourdfpy.URDF.load(str(LEO_URDF), build_scene_graph=False, load_meshes=False)
    assert urdf.validate(), urdf.errors
    assert check_urdf(LEO_URDF) == []


def test_leo_urdf_matches_mujoco(leo_model: mujoco.MjModel) -> None:
    pin_model = _pin_model(LEO_URDF.read_text(), leo_model)
    _assert_agree(max_errors(leo_model, pin_model, LEO_JACOBIAN_SITES))
