"""What the controller senses of Leo: joint readings a control step late, with encoder noise.

A real controller reads its encoders, computes and sends torques, and those act on the next
physics step; its encoders quantise and jitter. `SensedTracker` is the `Tracker` fed such
readings: the joint positions and velocities of `Sensing.delay_steps` control steps ago, the
positions with Gaussian noise of `Sensing.encoder_noise` rad (the velocities are the
simulator's, as from a tachometer or an observer, delayed alike).
"""

from collections import deque
from dataclasses import dataclass

import mujoco
import numpy as np

from control.dynamics import Dynamics
from control.errors import TrackingError
from control.limits import N_JOINTS
from control.tracking import Tracker


@dataclass(frozen=True)
class Sensing:
    """Latency (whole control steps) and encoder noise (rad, one standard deviation)."""

    delay_steps: int = 0
    encoder_noise: float = 0.0
    seed: int = 0

    def __post_init__(self) -> None:
        if self.delay_steps < 0 or not np.isfinite(self.encoder_noise) or self.encoder_noise < 0:
            raise TrackingError(f"sensing needs delay_steps >= 0 and encoder_noise >= 0: {self}")


class SensedTracker(Tracker):
    """A `Tracker` that reads Leo's joints through `Sensing` (delayed, noisy)."""

    def __init__(
        self,
        mj_model: mujoco.MjModel,
        dynamics: Dynamics,
        sensing: Sensing,
        kp: float | np.ndarray | None = None,
        kd: float | np.ndarray | None = None,
    ) -> None:
        super().__init__(mj_model, dynamics, kp, kd)
        self.sensing = sensing
        self._rng = np.random.default_rng(sensing.seed)
        self._readings: deque[tuple[np.ndarray, np.ndarray]] = deque(
            maxlen=sensing.delay_steps + 1
        )

    def measure(self, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """The reading of `delay_steps` ticks ago (the oldest one at the start)."""
        noise = self._rng.normal(scale=self.sensing.encoder_noise, size=N_JOINTS)
        self._readings.append((data.qpos[:N_JOINTS] + noise, data.qvel[:N_JOINTS].copy()))
        return self._readings[0]
