"""Pacing a session to the wall clock: the sim steps no faster than ``pace`` times real time.

A person watching Leo (``leo chat``, ``leo serve``) sees each motion take the time it takes in a
room, and each transcript event when its sim time comes. Time the sim stands still (Leo plans a
motion, the machine is busy) is not made up for by racing afterwards: the clock restarts.
"""

import time

import mujoco

MAX_LAG = 0.1
"""How far a paced session's sim clock may fall behind the wall clock before it restarts (s)."""


class Pacer:
    """Sleeps after a physics step whenever sim time runs ahead of wall time times ``pace``;
    when it falls behind by more than ``MAX_LAG`` (while Leo plans a motion, on a busy
    machine) the clock restarts there: a stall is not made up for by racing, so what happens at
    a sim time reaches the wall clock within ``MAX_LAG`` (plus a step chunk) of its paced
    moment."""

    def __init__(self, pace: float) -> None:
        self.pace = pace
        self._wall = time.perf_counter()
        self._sim = 0.0

    def restart(self, sim_time: float) -> None:
        """Pace from here: a person's thinking time between turns is not made up for."""
        self._wall = time.perf_counter()
        self._sim = sim_time

    def lag(self, sim_time: float) -> float:
        """How far the wall clock is past the paced moment of ``sim_time`` now (s)."""
        return (time.perf_counter() - self._wall) - (sim_time - self._sim) / self.pace

    def on_step(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        lag = self.lag(data.time)
        if lag < 0:
            time.sleep(-lag)
        elif lag > MAX_LAG:
            self.restart(data.time)
