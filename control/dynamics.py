"""Leo's rigid-body dynamics with Pinocchio, in MuJoCo's joint order.

The model comes from the URDF generated from the MJCF. A URDF cannot carry rotor armature, so the
armature (and the joint damping, which the tracker compensates) is read from the MuJoCo model;
with it, `inverse_dynamics` matches MuJoCo's own inverse dynamics.
"""

from pathlib import Path

import mujoco
import numpy as np
import pinocchio as pin

from control.errors import DynamicsError
from control.limits import leo_joint_names
from description import LEO_URDF


class Dynamics:
    """Inverse dynamics, gravity and mass matrix of Leo's 65 hinges (MuJoCo order in and out).

    Args:
        mj_model: A MuJoCo model holding Leo (the robot alone or a scene); its first 65 joints
            are Leo's, and their armature, damping and gravity are used.
        urdf_path: The URDF generated from the same MJCF.
    """

    def __init__(self, mj_model: mujoco.MjModel, urdf_path: Path | str = LEO_URDF) -> None:
        names = leo_joint_names(mj_model)
        self.model = pin.buildModelFromUrdf(str(urdf_path))
        self.data = self.model.createData()
        if self.model.nq != len(names) or self.model.nv != len(names):
            raise DynamicsError(
                f"{urdf_path}: Pinocchio model has nq={self.model.nq}, nv={self.model.nv}; "
                f"expected {len(names)} hinges"
            )
        # A MuJoCo-order vector v maps to Pinocchio order as v[_mj_of_pin]; back with _pin_of_mj.
        self._pin_of_mj = np.array([self._pin_index(n, urdf_path) for n in names])
        self._mj_of_pin = np.argsort(self._pin_of_mj)
        self._identity = bool(np.all(self._pin_of_mj == np.arange(len(names))))
        n, rows, cols = len(names), self._pin_of_mj[:, None], self._pin_of_mj[None, :]
        # Flat indices that reorder a Pinocchio matrix to MuJoCo order (the mass matrix read
        # from its upper triangle, the only one crba fills).
        self._order = rows * n + cols
        self._mass_order = np.minimum(rows, cols) * n + np.maximum(rows, cols)
        self.names = names
        self.armature = mj_model.dof_armature[: len(names)].copy()
        self.damping = mj_model.dof_damping[: len(names)].copy()
        self.model.armature = self.armature[self._mj_of_pin]
        self.model.gravity.linear = mj_model.opt.gravity.copy()

    def inverse_dynamics(self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray) -> np.ndarray:
        """Joint torques M(q) qdd + C(q, qd) qd + g(q), armature included (rnea); no damping."""
        if self._identity:
            return pin.rnea(self.model, self.data, q, qd, qdd).copy()
        p = self._mj_of_pin
        tau = pin.rnea(self.model, self.data, q[p], qd[p], qdd[p])
        return tau[self._pin_of_mj]

    def gravity(self, q: np.ndarray) -> np.ndarray:
        """Joint torques that hold the configuration q against gravity."""
        tau = pin.computeGeneralizedGravity(self.model, self.data, self._pin(q))
        return tau.copy() if self._identity else tau[self._pin_of_mj]

    def mass_matrix(self, q: np.ndarray) -> np.ndarray:
        """The joint-space inertia matrix at q, armature on the diagonal."""
        mass = pin.crba(self.model, self.data, self._pin(q))
        mass = np.triu(mass) + np.triu(mass, 1).T
        return mass if self._identity else mass[np.ix_(self._pin_of_mj, self._pin_of_mj)]

    def bias_and_mass(self, q: np.ndarray, qd: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """At many states (rows): the torques rnea(q, qd, 0) (gravity and velocity terms) and
        the inertia matrices, armature on the diagonal; for planning whole runs at once."""
        model, data, p = self.model, self.data, self._mj_of_pin
        zero = np.zeros(model.nv)
        bias, upper = np.empty((len(q), model.nv)), np.empty((len(q), model.nv, model.nv))
        for k, (a, b) in enumerate(zip(q[:, p], qd[:, p], strict=True)):
            bias[k] = pin.rnea(model, data, a, b, zero)
            upper[k] = pin.crba(model, data, a)  # the upper triangle
        mass = upper.reshape(len(q), -1)[:, self._mass_order]
        return (bias if self._identity else bias[:, self._pin_of_mj]), mass

    def linearize(
        self, q: np.ndarray, qd: np.ndarray, qdd: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """rnea at (q, qd, qdd) and its derivatives: torques, M, d tau/dq and d tau/dqd."""
        pin.computeRNEADerivatives(self.model, self.data, self._pin(q), self._pin(qd),
                                   self._pin(qdd))
        data = self.data
        tau = data.tau if self._identity else data.tau[self._pin_of_mj]
        return (tau.copy(), data.M.take(self._mass_order), data.dtau_dq.take(self._order),
                data.dtau_dv.take(self._order))

    def _pin(self, v: np.ndarray) -> np.ndarray:
        return v if self._identity else v[self._mj_of_pin]

    def _pin_index(self, name: str, urdf_path: Path | str) -> int:
        if not self.model.existJointName(name):
            raise DynamicsError(f"{urdf_path}: no joint {name!r} (the MuJoCo model has it)")
        return self.model.joints[self.model.getJointId(name)].idx_v
