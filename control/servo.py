"""Leo's motors as PD servos inside MuJoCo, so that a run steps in C with no Python per step.

The exact law (`Tracker.tick`) costs an inverse dynamics through Python at every 2 ms step,
about as much as the physics. Here the feedback runs in MuJoCo's actuators instead: each motor
gets an affine bias, joint torque = u - P q - D qd, and the command u of every step is computed
before the run, vectorised over the reference:

    u = (M + h (B + D)) qdd_ref + n(q_ref, qd_ref) + B qd_ref + F tanh(qd_ref / v_f)
        + P q_ref + D qd_ref,

with M and n = rnea(q, qd, 0) from Pinocchio at a knot every `KNOT_STRIDE` steps (linear in
between) and the gains P = m kp, D = m kd from the diagonal m of M at the knot. MuJoCo's
implicitfast integrator treats the servo's damping D implicitly, hence h D qdd_ref. About the
reference each joint obeys e'' + (kd + B/m) e' + kp e = 0; the inertial coupling between
joints, which the exact law cancels, is left to the feedback.
"""

from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

import mujoco
import numpy as np

from control.errors import TrackingError
from control.limits import N_JOINTS
from control.tracking import Tracker

KNOT_STRIDE = 25
"""Steps between two knots of a servo plan (50 ms): the tracking tests' errors are the same
with knots every 10, 20 or 40 steps (largest 0.204 deg in every case), and each knot costs a
Pinocchio rnea and mass matrix."""


@dataclass(frozen=True)
class ServoPlan:
    """The servo commands of a run: per step, and the gains of each knot's chunk of steps.

    Attributes:
        ctrl: Motor commands u / gear of each step (steps, 65), Leo's joint order.
        gain_q, gain_qd: The joint-torque gains P and D of each chunk (chunks, 65).
        stride: Steps in a chunk: step k uses the gains of chunk k // stride.
    """

    ctrl: np.ndarray
    gain_q: np.ndarray
    gain_qd: np.ndarray
    stride: int

    def torques(self, k: int, q: np.ndarray, qd: np.ndarray, gear: np.ndarray) -> np.ndarray:
        """Joint torques (unclipped) of steps k, k+1, ... at the states (rows) q, qd."""
        c = (k + np.arange(len(q))) // self.stride
        return gear * self.ctrl[k:k + len(q)] - self.gain_q[c] * q - self.gain_qd[c] * qd


class Servo:
    """Plans servo runs from a tracker's gains and dynamics, and engages them in a model.

    Args:
        model: The scene the runs step in (Leo's motors must be plain torque motors).
        tracker: Whose gains, dynamics, torque bounds and friction feed-forward are used.
    """

    def __init__(self, model: mujoco.MjModel, tracker: Tracker) -> None:
        self.tracker = tracker
        self.actuators = tracker.actuators
        self.gear = model.actuator_gear[self.actuators, 0].copy()
        if model.opt.integrator != mujoco.mjtIntegrator.mjINT_IMPLICITFAST:
            raise TrackingError("servo runs need the implicitfast integrator (the servo's "
                                "damping is integrated implicitly)")
        kinds = model.actuator_biastype[self.actuators]
        if np.any(kinds != mujoco.mjtBias.mjBIAS_NONE) or np.any(
                model.actuator_gainprm[self.actuators, 0] != 1.0):
            raise TrackingError("servo runs need Leo's actuators to be torque motors")
        if type(tracker).measure is not Tracker.measure:
            raise TrackingError(f"{type(tracker).__name__} senses the state its own way, "
                                "which servos in MuJoCo cannot; run it with law='exact'")
        self._timestep = model.opt.timestep

    def plan(self, q_ref: np.ndarray, qd_ref: np.ndarray, qdd_ref: np.ndarray) -> ServoPlan:
        """The commands and gains of a run along a reference sampled at every step (rows)."""
        steps = len(q_ref)
        still = not (np.any(q_ref != q_ref[0]) or np.any(qd_ref) or np.any(qdd_ref))
        stride = steps if still else KNOT_STRIDE
        chunks = -(-steps // stride)
        at = np.minimum(np.arange(chunks + 1) * stride, steps - 1)
        bias, mass = self.tracker.dynamics.bias_and_mass(q_ref[at], qd_ref[at])
        inertia = np.diagonal(mass[:-1], axis1=1, axis2=2)
        gain_q, gain_qd = inertia * self.tracker.kp, inertia * self.tracker.kd
        h, c = self._timestep, np.arange(steps) // stride
        s = (np.arange(steps) % stride / stride)[:, None]
        u = (1.0 - s) * bias[c] + s * bias[c + 1] + _inertial(mass, qdd_ref, stride)
        u += self.tracker.damping * (qd_ref + h * qdd_ref) + self.tracker.friction_torque(qd_ref)
        u += gain_q[c] * q_ref + gain_qd[c] * (qd_ref + h * qdd_ref)
        return ServoPlan(u / self.gear, gain_q, gain_qd, stride)

    @contextmanager
    def engaged(self, model: mujoco.MjModel) -> Iterator["Engaged"]:
        """Leo's motors as servos for the duration of a run, restored afterwards."""
        acts = self.actuators
        saved = (model.actuator_biastype[acts].copy(), model.actuator_biasprm[acts].copy(),
                 model.actuator_ctrllimited[acts].copy())
        model.actuator_biastype[acts] = mujoco.mjtBias.mjBIAS_AFFINE
        model.actuator_ctrllimited[acts] = 0  # the force range still bounds the torque
        try:
            yield Engaged(model, acts, self.gear)
        finally:
            (model.actuator_biastype[acts], model.actuator_biasprm[acts],
             model.actuator_ctrllimited[acts]) = saved


class Engaged:
    """Leo's motors engaged as servos: sets the gains of a chunk of steps."""

    def __init__(self, model: mujoco.MjModel, actuators: np.ndarray, gear: np.ndarray) -> None:
        self._biasprm = model.actuator_biasprm
        self._actuators = actuators
        self._scale = -1.0 / gear**2  # bias acts on the actuator length gear * q

    def use(self, plan: ServoPlan, chunk: int) -> None:
        """The gains of chunk `chunk` of a plan, from now on."""
        self._biasprm[self._actuators, 1] = self._scale * plan.gain_q[chunk]
        self._biasprm[self._actuators, 2] = self._scale * plan.gain_qd[chunk]


def _inertial(mass: np.ndarray, qdd: np.ndarray, stride: int) -> np.ndarray:
    """M qdd at every step, M linear from each knot's (rows of `mass`) to the next."""
    steps, moving = len(qdd), np.flatnonzero(np.any(qdd, axis=0))
    out = np.zeros((steps, N_JOINTS))
    if len(moving) == 0:
        return out
    chunks = len(mass) - 1
    rows = np.zeros((chunks * stride, len(moving)))
    rows[:steps] = qdd[:, moving]
    rows = rows.reshape(chunks, stride, len(moving))
    s = (np.arange(stride) / stride)[None, :, None]
    columns = mass[:, :, moving].transpose(0, 2, 1)  # (knots, moving, 65)
    both = (1.0 - s) * (rows @ columns[:-1]) + s * (rows @ columns[1:])
    return both.reshape(-1, N_JOINTS)[:steps]
