"""Leo's 65 hinges' limits as arrays for the planners: ranges, velocity, acceleration, jerk.

The values come from the one joint table (`description.joints`: the groups' kinematic limits,
the MJCF's ranges). Arrays are in MuJoCo joint order (Leo's hinges are always the model's first
65 joints, qpos and qvel addresses 0..64).
"""

from collections.abc import Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from control.errors import LimitsError
from description.joints import GROUP_LIMITS, GROUP_OF, JOINT_NAMES, GroupLimits, group_limits

__all__ = ["GROUP_LIMITS", "N_JOINTS", "GroupLimits", "Limits", "joint_limits", "leo_joint_names"]

N_JOINTS = len(JOINT_NAMES)
"""Leo's actuated hinges."""


@dataclass(frozen=True)
class Limits:
    """Position range and kinematic limits of a joint set, one entry per joint.

    Attributes:
        names: Joint names.
        joints: Indices of the joints among Leo's 65 (MuJoCo joint order).
        lower, upper: Position range (rad).
        velocity, acceleration, jerk: Symmetric kinematic limits (positive).
    """

    names: tuple[str, ...]
    joints: np.ndarray
    lower: np.ndarray
    upper: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray
    jerk: np.ndarray

    def __len__(self) -> int:
        return len(self.names)

    def subset(self, joints: Sequence[int] | Sequence[str]) -> "Limits":
        """The limits of some of these joints, given by name or by position in this set."""
        rows = np.array([self.index(j) for j in joints], dtype=int)
        return Limits(
            names=tuple(self.names[i] for i in rows),
            joints=self.joints[rows],
            lower=self.lower[rows],
            upper=self.upper[rows],
            velocity=self.velocity[rows],
            acceleration=self.acceleration[rows],
            jerk=self.jerk[rows],
        )

    def index(self, joint: int | str) -> int:
        """The position of a joint (a name or a position) in this set."""
        if isinstance(joint, str):
            if joint not in self.names:
                raise LimitsError(f"unknown joint {joint!r}; known: {', '.join(self.names)}")
            return self.names.index(joint)
        if not 0 <= int(joint) < len(self.names):
            raise LimitsError(f"joint index {joint} outside 0..{len(self.names) - 1}")
        return int(joint)

    def scaled(self, factor: float) -> "Limits":
        """The same joints moving `factor` times as fast (velocity, acceleration and jerk scaled
        so that the time-optimal profile is stretched in time by 1/factor)."""
        if not factor > 0.0:
            raise LimitsError(f"speed factor must be positive, got {factor}")
        return Limits(
            names=self.names,
            joints=self.joints,
            lower=self.lower,
            upper=self.upper,
            velocity=self.velocity * factor,
            acceleration=self.acceleration * factor**2,
            jerk=self.jerk * factor**3,
        )


def leo_joint_names(model: mujoco.MjModel) -> tuple[str, ...]:
    """Names of Leo's hinges in MuJoCo order (the model's first 65 joints), checked."""
    if model.njnt < N_JOINTS:
        raise LimitsError(f"model has {model.njnt} joints, fewer than Leo's {N_JOINTS}")
    names = tuple(model.joint(i).name for i in range(N_JOINTS))
    unknown = [n for n in names if n not in GROUP_OF]
    if unknown:
        raise LimitsError(f"the model's first {N_JOINTS} joints are not Leo's: {unknown}")
    if any(model.jnt_qposadr[i] != i or model.jnt_dofadr[i] != i for i in range(N_JOINTS)):
        raise LimitsError("Leo's hinges must occupy qpos and qvel addresses 0..64")
    return names


def joint_limits(model: mujoco.MjModel) -> Limits:
    """Limits of Leo's 65 hinges in MuJoCo joint order: the model's ranges, the group limits."""
    names = leo_joint_names(model)
    groups = [group_limits(n) for n in names]
    return Limits(
        names=names,
        joints=np.arange(N_JOINTS),
        lower=model.jnt_range[:N_JOINTS, 0].copy(),
        upper=model.jnt_range[:N_JOINTS, 1].copy(),
        velocity=np.array([g.velocity for g in groups]),
        acceleration=np.array([g.acceleration for g in groups]),
        jerk=np.array([g.jerk for g in groups]),
    )
