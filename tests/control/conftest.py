"""Shared fixtures of the control tests: a 3-button scene, Leo's limits and dynamics."""

import mujoco
import pytest

from control.dynamics import Dynamics
from control.limits import Limits, joint_limits
from description.scene import build_scene


@pytest.fixture(scope="session")
def scene3() -> mujoco.MjModel:
    """The 3-button scene (red, green, blue); do not mutate it."""
    return build_scene(["red", "green", "blue"])


@pytest.fixture(scope="session")
def limits(scene3: mujoco.MjModel) -> Limits:
    """Limits of Leo's 65 joints."""
    return joint_limits(scene3)


@pytest.fixture(scope="session")
def dynamics(scene3: mujoco.MjModel) -> Dynamics:
    """Leo's Pinocchio dynamics with the scene's armature and damping."""
    return Dynamics(scene3)


@pytest.fixture
def ready_data(scene3: mujoco.MjModel) -> mujoco.MjData:
    """Fresh data of the 3-button scene in the `home` keyframe, forward computed."""
    data = mujoco.MjData(scene3)
    mujoco.mj_resetDataKeyframe(scene3, data, scene3.key("home").id)
    mujoco.mj_forward(scene3, data)
    return data


@pytest.fixture(scope="session")
def scene5() -> mujoco.MjModel:
    """The 5-button scene (every slot filled); do not mutate it."""
    return build_scene(["red", "green", "blue", "yellow", "white"])


@pytest.fixture(scope="session")
def runner5(scene5: mujoco.MjModel):
    """A runner (default tracker) on the 5-button scene."""
    from control.runner import Runner

    return Runner(scene5)


@pytest.fixture
def ready5(scene5: mujoco.MjModel) -> mujoco.MjData:
    """Fresh data of the 5-button scene in the `home` keyframe, forward computed."""
    data = mujoco.MjData(scene5)
    mujoco.mj_resetDataKeyframe(scene5, data, scene5.key("home").id)
    mujoco.mj_forward(scene5, data)
    return data
