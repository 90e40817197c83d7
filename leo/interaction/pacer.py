"""Pacing a session to wall time: sim time kept at ``pace`` times wall time (``leo chat``, the
web page), a person's thinking time between turns not made up for."""

from __future__ import annotations

import time

import mujoco


class Pacer:
    """Sleeps after a physics step whenever sim time runs ahead of wall time times ``pace``."""

    def __init__(self, pace: float) -> None:
        self.pace = pace
        self._wall = time.perf_counter()
        self._sim = 0.0

    def restart(self, sim_time: float) -> None:
        """Pace from here: a person's thinking time between turns is not made up for."""
        self._wall = time.perf_counter()
        self._sim = sim_time

    def on_step(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        ahead = (data.time - self._sim) / self.pace - (time.perf_counter() - self._wall)
        if ahead > 0:
            time.sleep(ahead)
