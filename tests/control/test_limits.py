"""One source of Leo's joint limits: the URDF, the IK and ruckig all read the joint table."""

import xml.etree.ElementTree as ET

import mink
import mujoco
import numpy as np

from control import ik
from control.limits import joint_limits
from description import LEO_URDF
from description.joints import GROUP_LIMITS, GROUP_OF, arm_joints


def test_urdf_carries_the_tables_velocity_and_the_motors_effort(scene3: mujoco.MjModel) -> None:
    limits = joint_limits(scene3)
    urdf = {j.get("name"): j.find("limit").attrib
            for j in ET.parse(LEO_URDF).getroot().iter("joint") if j.find("limit") is not None}
    assert set(urdf) == set(limits.names)
    for k, name in enumerate(limits.names):
        limit = urdf[name]
        group = GROUP_LIMITS[GROUP_OF[name]]
        assert float(limit["velocity"]) == limits.velocity[k] == group.velocity
        assert float(limit["lower"]) == limits.lower[k] and float(limit["upper"]) == limits.upper[k]
        motor = scene3.actuator(name)
        assert float(limit["effort"]) == np.abs(motor.forcerange).max() * abs(motor.gear[0])


def test_the_ik_steps_within_the_tables_velocities(scene3, ready_data) -> None:
    solver = ik.IK(scene3, ready_data.qpos, arm_joints("l"))
    (velocity,) = [lim for lim in solver.limits if isinstance(lim, mink.VelocityLimit)]
    want = [GROUP_LIMITS[GROUP_OF[j]].velocity for j in solver.joints]
    np.testing.assert_array_equal(velocity.limit, want)


def test_ruckig_profiles_respect_the_tables_limits(scene3: mujoco.MjModel) -> None:
    from control.trajectory import plan

    limits = joint_limits(scene3)
    arm = limits.subset(arm_joints("r"))
    q0 = scene3.key("home").qpos[arm.joints]
    trajectory = plan(q0, [np.clip(q0 + 0.8, arm.lower, arm.upper)], arm)
    t = np.arange(0.0, trajectory.duration, 0.002)
    samples = [trajectory.sample(x) for x in t]
    qd = np.array([s[1] for s in samples])
    qdd = np.array([s[2] for s in samples])
    assert np.all(np.abs(qd) <= arm.velocity + 1e-9)
    assert np.all(np.abs(qdd) <= arm.acceleration + 1e-9)
    assert np.abs(qd).max() >= 0.95 * arm.velocity.max()
