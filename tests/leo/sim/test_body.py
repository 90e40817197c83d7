"""Leo's body: gestures and waits in physics, every step seen by the callbacks."""

import numpy as np
import pytest

from control import gestures as g
from control.dynamics import Dynamics
from control.runner import CHUNK_STEPS
from leo.sim.body import SETTLE, Body
from leo.sim.world import World
from leo.vocabulary.buttons import ButtonSpec


@pytest.fixture
def body() -> Body:
    world = World((ButtonSpec("red", "OFF"), ButtonSpec("green", "OFF")))
    return Body(world, Dynamics(world.model))


def test_a_gesture_advances_sim_time_by_its_duration(body: Body) -> None:
    steps = []
    body._callbacks = (*body._callbacks, lambda m, d: steps.append(d.time))
    qpos = body.world.data.qpos
    nod = g.nod(body.world.model, qpos, "full")
    duration = g.motion(body.world.model, qpos, [nod]).duration
    log = body.perform([nod])
    assert body.time == pytest.approx(duration + SETTLE, abs=2 * body.world.model.opt.timestep)
    gaps = np.diff([log.time[0], *steps])
    assert gaps.max() <= CHUNK_STEPS * body.world.model.opt.timestep + 1e-9
    assert steps[-1] == pytest.approx(body.time)
    assert log.rms_error_deg().max() < 0.5


def test_waiting_holds_the_posture(body: Body) -> None:
    before = body.world.data.qpos[:65].copy()
    body.wait(0.5)
    assert body.time == pytest.approx(0.5, abs=0.003)
    assert np.degrees(np.abs(body.world.data.qpos[:65] - before).max()) < 0.2
