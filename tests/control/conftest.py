"""Shared fixtures of the control tests: a 3-button scene, Leo's limits and dynamics, and the
perturbed plants the controller must survive."""

from collections.abc import Sequence
from dataclasses import dataclass, field

import mujoco
import pytest

from control.dynamics import Dynamics
from control.limits import N_JOINTS, Limits, joint_limits
from control.runner import Runner
from control.sensing import SensedTracker, Sensing
from control.tracking import Tracker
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
    return Runner(scene5)


@pytest.fixture
def ready5(scene5: mujoco.MjModel) -> mujoco.MjData:
    """Fresh data of the 5-button scene in the `home` keyframe, forward computed."""
    data = mujoco.MjData(scene5)
    mujoco.mj_resetDataKeyframe(scene5, data, scene5.key("home").id)
    mujoco.mj_forward(scene5, data)
    return data


@dataclass(frozen=True)
class Perturbation:
    """How the plant differs from the controller's model, and what the controller senses."""

    mass: float = 1.0
    """Factor on the mass and inertia of every one of Leo's bodies."""
    friction: float = 1.0
    """Factor on every joint's damping and frictionloss."""
    sensing: Sensing = field(default_factory=Sensing)


PERTURBATIONS: dict[str, Perturbation] = {
    "masses +20%": Perturbation(mass=1.2),
    "masses -20%": Perturbation(mass=0.8),
    "friction and damping x2": Perturbation(friction=2.0),
    "one step late": Perturbation(sensing=Sensing(delay_steps=1)),
    "encoder noise 0.001 rad": Perturbation(sensing=Sensing(encoder_noise=0.001)),
    "all at once": Perturbation(1.2, 2.0, Sensing(delay_steps=1, encoder_noise=0.001)),
}
"""The issue's model errors, one at a time and all together."""


def perturbed_plant(colors: Sequence[str], perturbation: Perturbation) -> mujoco.MjModel:
    """The scene as it really is: Leo's masses, inertias, damping and friction off nominal."""
    plant = build_scene(colors)
    leo = plant.body_rootid == plant.body("base").id
    plant.body_mass[leo] *= perturbation.mass
    plant.body_inertia[leo] *= perturbation.mass
    plant.dof_damping[:N_JOINTS] *= perturbation.friction
    plant.dof_frictionloss[:N_JOINTS] *= perturbation.friction
    mujoco.mj_setConst(plant, mujoco.MjData(plant))
    return plant


@pytest.fixture(scope="module", params=sorted(PERTURBATIONS))
def perturbed(request, scene3: mujoco.MjModel, dynamics: Dynamics):
    """(name, index, plant, runner): the 3-button scene's plant perturbed, a runner driving it
    with a controller on the nominal model (its dynamics, damping, friction): the servos in C,
    or the exact law in Python where the sensing is perturbed (delay, noise)."""
    perturbation = PERTURBATIONS[request.param]
    plant = perturbed_plant(["red", "green", "blue"], perturbation)
    if perturbation.sensing == Sensing():
        return request.param, request.param_index, plant, Runner(plant, Tracker(scene3, dynamics))
    tracker = SensedTracker(scene3, dynamics, perturbation.sensing)
    return request.param, request.param_index, plant, Runner(plant, tracker, law="exact")
