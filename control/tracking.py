"""Computed-torque tracking of a joint reference on Leo's 65 MuJoCo motors.

tau = rnea(q, qd, qdd_ref + Kp e + Kd de) + B (qd + h a) + F tanh(qd_ref / v_f): the rigid-body
inverse dynamics of the commanded acceleration, plus the joint damping B that MuJoCo applies
passively, plus the dry friction F (`frictionloss`) the reference has to overcome. MuJoCo
integrates damping implicitly (the step solves (M + h B) qacc = f), so the h B a term makes the
realised acceleration equal the commanded one, and the error dynamics are e'' + Kd e' + Kp e = 0
for every joint alike. The gains are therefore accelerations per unit error (1/s^2, 1/s), not
torques. The state the law reads is `Tracker.measure`'s: exact here, delayed and noisy in
`control.sensing`.

A whole run can be planned before it starts (`Tracker.plan`): the reference's inverse
dynamics and inertia are computed once, vectorised over its steps, and each physics step then
applies the law linearised about the reference (`Tracker.tick_planned`): one matrix-vector
product on the error instead of an inverse dynamics through Python.
"""

from dataclasses import dataclass

import mujoco
import numpy as np

from control.dynamics import Dynamics
from control.errors import TrackingError
from control.limits import N_JOINTS, leo_joint_names

NATURAL_FREQUENCY = 150.0
"""Default bandwidth of the error dynamics (rad/s), ~24 Hz: stiff enough that a fingertip pressing
a button deflects the finger by a fraction of a degree; h * kd = 0.6 keeps the discrete loop
well damped at the 2 ms step."""
DAMPING_RATIO = 1.0
"""Default damping ratio of the error dynamics (critically damped)."""
FRICTION_VELOCITY = 0.02
"""Reference speed (rad/s) over which the friction feed-forward ramps up to the full
frictionloss, smooth through zero."""
KNOT_STRIDE = 10
"""Steps between two knots of a planned reference (one knot if it stands still), where
Pinocchio computes the inertia, the gravity and velocity torques and their derivatives: 20 ms,
half the time the fastest heavy joints (the ears, the neck) take to change their acceleration."""


@dataclass(frozen=True)
class TorquePlan:
    """The tracking law along one reference, affine in the state: tau = offset - K_q q - K_qd qd.

    Attributes:
        offset: Torque offset of each step (steps, 65).
        gain_q, gain_qd: The gains K_q and K_qd of each knot (knots, 65, 65).
        stride: Steps from one knot to the next: step k uses the gains of knot k // stride.
    """

    offset: np.ndarray
    gain_q: np.ndarray
    gain_qd: np.ndarray
    stride: int


@dataclass(frozen=True)
class Gains:
    """PD gains of the error dynamics per joint, MuJoCo order (1/s^2 and 1/s)."""

    kp: np.ndarray
    kd: np.ndarray

    @classmethod
    def critical(cls, omega: float = NATURAL_FREQUENCY, zeta: float = DAMPING_RATIO) -> "Gains":
        """Equal gains for all joints with natural frequency omega and damping ratio zeta."""
        return cls(np.full(N_JOINTS, omega**2), np.full(N_JOINTS, 2.0 * zeta * omega))


class Tracker:
    """Writes Leo's motor commands that track a joint reference, one physics step at a time.

    Args:
        mj_model: The model the tracker drives (Leo alone or a scene holding Leo).
        dynamics: Leo's Pinocchio dynamics (armature and damping from an equal Leo model).
        kp, kd: Position and velocity gains of the error dynamics (scalars or 65 values,
            1/s^2 and 1/s); critically damped at `NATURAL_FREQUENCY` by default.
    """

    def __init__(
        self,
        mj_model: mujoco.MjModel,
        dynamics: Dynamics,
        kp: float | np.ndarray | None = None,
        kd: float | np.ndarray | None = None,
    ) -> None:
        leo_joint_names(mj_model)
        default = Gains.critical()
        self.kp = self._gain(default.kp if kp is None else kp, "kp")
        self.kd = self._gain(default.kd if kd is None else kd, "kd")
        self.dynamics = dynamics
        self.actuators, gear = _motors(mj_model)
        """The actuator of each of Leo's joints, MuJoCo joint order."""
        self._inv_gear = 1.0 / gear
        self.lower, self.upper = _torque_bounds(mj_model, self.actuators, gear)
        self.damping = mj_model.dof_damping[:N_JOINTS].copy()
        """The joint damping the law compensates (of the controller's model)."""
        self._friction = mj_model.dof_frictionloss[:N_JOINTS].copy()
        self._implicit_step = _implicit_damping_step(mj_model)
        self._timestep = mj_model.opt.timestep
        self.tau = np.zeros(N_JOINTS)
        """The torques written by the last tick (Nm), MuJoCo joint order."""

    def torques(
        self, q: np.ndarray, qd: np.ndarray, q_ref: np.ndarray, qd_ref: np.ndarray,
        qdd_ref: np.ndarray,
    ) -> np.ndarray:
        """Clipped joint torques for state (q, qd) and the reference (q_ref, qd_ref, qdd_ref)."""
        a = qdd_ref + self.kp * (q_ref - q) + self.kd * (qd_ref - qd)
        tau = self.dynamics.inverse_dynamics(q, qd, a)
        tau += self.damping * (qd + self._implicit_step * a) + self.friction_torque(qd_ref)
        return np.clip(tau, self.lower, self.upper, out=tau)

    def tick(
        self, data: mujoco.MjData, q_ref: np.ndarray, qd_ref: np.ndarray, qdd_ref: np.ndarray
    ) -> np.ndarray:
        """Write data.ctrl of Leo's motors for the reference at the measured state; the torques."""
        self.tau = self.torques(*self.measure(data), q_ref, qd_ref, qdd_ref)
        data.ctrl[self.actuators] = self.tau * self._inv_gear
        return self.tau

    def plan(self, q_ref: np.ndarray, qd_ref: np.ndarray, qdd_ref: np.ndarray) -> TorquePlan:
        """The law linearised about a reference sampled at every step (rows), for a whole run.

        About the reference, tau(q, qd) = tau_ref - K_q (q - q_ref) - K_qd (qd - qd_ref), with
        K_q = (M + h B) Kp - dn/dq and K_qd = (M + h B) Kd - B - dn/dqd (n = rnea(q, qd, 0),
        the gravity and velocity torques), taken at a knot every `KNOT_STRIDE` steps and held
        to the next. Along the reference, tau_ref = M qdd_ref + n + B (qd_ref + h qdd_ref), with
        n cubic (Hermite, from its values and rates at the knots) and M linear between knots.
        """
        steps = len(q_ref)
        still = not (np.any(q_ref != q_ref[0]) or np.any(qd_ref) or np.any(qdd_ref))
        stride = steps if still else KNOT_STRIDE
        chunks = -(-steps // stride)
        rows = np.minimum(np.arange(chunks * stride + 1), steps - 1)  # the last row repeated
        q, qd, qdd = q_ref[rows], qd_ref[rows], qdd_ref[rows]
        at = np.arange(0, chunks * stride + 1, stride)
        zero = np.zeros(N_JOINTS)
        knots = [self.dynamics.linearize(q[k], qd[k], zero) for k in at]
        bias, mass, d_q, d_qd = (np.array(part) for part in zip(*knots, strict=True))
        rate = _matvec(d_q, qd[at]) + _matvec(d_qd, qdd[at])
        mass_h = mass[:-1] + np.diag(self._implicit_step * self.damping)
        gain_q = mass_h * self.kp - d_q[:-1]
        gain_qd = mass_h * self.kd - np.diag(self.damping) - d_qd[:-1]

        def per_chunk(x: np.ndarray) -> np.ndarray:
            return x[:-1].reshape(chunks, stride, x.shape[1])

        s = (np.arange(stride) / stride)[None, :, None]
        span = stride * self._timestep
        moving = np.flatnonzero(np.any(qdd_ref, axis=0))  # M qdd needs only their columns
        offset = (_hermite(s, bias[:-1, None], span * rate[:-1, None], bias[1:, None],
                           span * rate[1:, None])
                  + (1.0 - s) * (per_chunk(qdd[:, moving]) @ _transposed(mass[:-1, :, moving]))
                  + s * (per_chunk(qdd[:, moving]) @ _transposed(mass[1:, :, moving]))
                  + per_chunk(q) @ _transposed(gain_q)
                  + per_chunk(qd) @ _transposed(gain_qd))
        offset = offset.reshape(-1, N_JOINTS)[:steps]
        offset += self.damping * (qd_ref + self._implicit_step * qdd_ref)
        offset += self.friction_torque(qd_ref)
        return TorquePlan(offset, gain_q, gain_qd, stride)

    def tick_planned(self, data: mujoco.MjData, plan: TorquePlan, k: int) -> np.ndarray:
        """Write data.ctrl for step k of a plan from the measured state; the torques (clipped)."""
        c = k // plan.stride
        q, qd = self.measure(data)
        tau = plan.offset[k] - plan.gain_q[c] @ q
        tau -= plan.gain_qd[c] @ qd
        self.tau = np.clip(tau, self.lower, self.upper, out=tau)
        data.ctrl[self.actuators] = tau * self._inv_gear
        return tau

    def measure(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """Leo's joint positions and velocities as the controller reads them (here: exactly)."""
        return data.qpos[:N_JOINTS], data.qvel[:N_JOINTS]

    def friction_torque(self, qd_ref: np.ndarray) -> np.ndarray:
        """The dry-friction feed-forward of a reference velocity (Nm)."""
        return self._friction * np.tanh(qd_ref / FRICTION_VELOCITY)

    @staticmethod
    def _gain(value: float | np.ndarray, what: str) -> np.ndarray:
        gain = np.broadcast_to(np.asarray(value, dtype=float), (N_JOINTS,)).copy()
        if not np.all(np.isfinite(gain)) or np.any(gain < 0.0):
            raise TrackingError(f"{what} must be finite and non-negative, got {value}")
        return gain


def _matvec(matrices: np.ndarray, vectors: np.ndarray) -> np.ndarray:
    """Each matrix times its vector."""
    return (matrices @ vectors[..., None])[..., 0]


def _transposed(matrices: np.ndarray) -> np.ndarray:
    """Each matrix transposed (to multiply row vectors from the right)."""
    return matrices.transpose(0, 2, 1)


def _hermite(s: np.ndarray, p0: np.ndarray, m0: np.ndarray, p1: np.ndarray,
             m1: np.ndarray) -> np.ndarray:
    """The cubic from p0 (slope m0) at s = 0 to p1 (slope m1) at s = 1, slopes per unit s."""
    s2, s3 = s * s, s * s * s
    return ((2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * m0 + (3 * s2 - 2 * s3) * p1
            + (s3 - s2) * m1)


def _motors(model: mujoco.MjModel) -> tuple[np.ndarray, np.ndarray]:
    """For each of Leo's joints, the actuator driving it and its gear."""
    actuator = np.full(N_JOINTS, -1)
    for i in range(model.nu):
        joint = model.actuator_trnid[i, 0]
        if model.actuator_trntype[i] == mujoco.mjtTrn.mjTRN_JOINT and joint < N_JOINTS:
            if actuator[joint] >= 0:
                raise TrackingError(f"joint {model.joint(joint).name} has two actuators")
            actuator[joint] = i
    missing = [model.joint(j).name for j in np.flatnonzero(actuator < 0)]
    if missing:
        raise TrackingError(f"joints without an actuator: {missing}")
    gear = model.actuator_gear[actuator, 0].copy()
    if np.any(gear == 0.0):
        raise TrackingError("an actuator of Leo has zero gear")
    return actuator, gear


def _torque_bounds(
    model: mujoco.MjModel, actuators: np.ndarray, gear: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Joint torque bounds: the force range, and the control range times the gear."""
    lower = np.full(N_JOINTS, -np.inf)
    upper = np.full(N_JOINTS, np.inf)
    force = model.actuator_forcelimited[actuators].astype(bool)
    lower[force] = model.actuator_forcerange[actuators[force], 0]
    upper[force] = model.actuator_forcerange[actuators[force], 1]
    ctrl = model.actuator_ctrllimited[actuators].astype(bool)
    ends = model.actuator_ctrlrange[actuators[ctrl]] * gear[ctrl, None]
    lower[ctrl] = np.maximum(lower[ctrl], ends.min(axis=1))
    upper[ctrl] = np.minimum(upper[ctrl], ends.max(axis=1))
    return lower, upper


def _implicit_damping_step(model: mujoco.MjModel) -> float:
    """The timestep if the integrator treats joint damping implicitly, else 0."""
    integrator = model.opt.integrator
    if integrator in (mujoco.mjtIntegrator.mjINT_IMPLICIT, mujoco.mjtIntegrator.mjINT_IMPLICITFAST):
        return model.opt.timestep
    eulerdamp_off = model.opt.disableflags & mujoco.mjtDisableBit.mjDSBL_EULERDAMP
    if integrator == mujoco.mjtIntegrator.mjINT_EULER and not eulerdamp_off:
        return model.opt.timestep
    return 0.0
