"""Leo's body in one trial's world: gestures performed in physics through control.

Every gesture is planned from Leo's joint state as it is now, timed by ruckig and tracked by
Leo's servos while MuJoCo steps in C; the world's latches (and the video, if one is recorded)
see the state after every chunk of at most 32 ms of steps, and at every time a stop asks for
(a video's frames).
"""

from collections.abc import Callable, Sequence

import mujoco

from control.dynamics import Dynamics
from control.gestures import Gesture, motion
from control.runner import NextStop, RunLog, Runner
from leo.sim.world import World

StepCallback = Callable[[mujoco.MjModel, mujoco.MjData], None]

SETTLE = 0.05
"""Time the end of each gesture is held before the next begins (s)."""


class Body:
    """Performs gestures and waits, in one world, the callbacks called between chunks of steps.

    Args:
        world: The trial's world (its latches are the first callback).
        dynamics: Leo's dynamics for the tracking controller.
        callbacks: Called with (model, data) after every chunk of steps.
        stops: Each gives the next sim time at which the callbacks must see the state.
    """

    def __init__(
        self, world: World, dynamics: Dynamics, callbacks: Sequence[StepCallback] = (),
        stops: Sequence[NextStop] = (),
    ) -> None:
        self.world = world
        self.runner = Runner(world.model, dynamics=dynamics)
        self._callbacks = (world.on_step, *callbacks)
        self._stops = tuple(stops)

    @property
    def time(self) -> float:
        """Sim time now (s)."""
        return float(self.world.data.time)

    def perform(self, gestures: Sequence[Gesture], settle: float = SETTLE) -> RunLog:
        """Run gestures in parallel (each from its own start time) until all have ended."""
        data = self.world.data
        reference = motion(self.world.model, data.qpos, gestures)
        return self.runner.run(data, reference, settle=settle, on_step=self._on_step,
                               next_stop=self._next_stop)

    def wait(self, seconds: float) -> RunLog:
        """Hold the current posture for a while (listening, thinking)."""
        return self.runner.hold(self.world.data, seconds, on_step=self._on_step,
                                next_stop=self._next_stop)

    def _next_stop(self) -> float:
        return min((stop() for stop in self._stops), default=float("inf"))

    def _on_step(self, model: mujoco.MjModel, data: mujoco.MjData) -> None:
        for callback in self._callbacks:
            callback(model, data)
