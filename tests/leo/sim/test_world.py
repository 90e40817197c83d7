"""The world: latches driven by plunger depth, LEDs, faults, and Leo's state carried over."""

import mujoco
import numpy as np
import pytest

from description.scene import PLUNGER_TRAVEL
from leo.sim.world import FaultModel, World
from leo.vocabulary.buttons import ButtonSpec


def _world(**kwargs) -> World:
    return World((ButtonSpec("red", "OFF"), ButtonSpec("green", "ON")), **kwargs)


def _push(world: World, button: int, depths: list[float]) -> None:
    """Hold the plunger at each depth (share of travel) for one physics step."""
    qadr = world.model.joint(f"button{button}_plunger").qposadr[0]
    for depth in depths:
        world.data.qpos[qadr] = -depth * PLUNGER_TRAVEL
        mujoco.mj_forward(world.model, world.data)
        world.on_step(world.model, world.data)


def _led_lit(world: World, button: int) -> bool:
    mat = world.model.geom_matid[world.model.geom(f"button{button}_led").id]
    return world.model.material(mat).name.endswith("led_on")


def test_initial_states_light_the_leds() -> None:
    world = _world()
    assert [world.is_on(0), world.is_on(1)] == [False, True]
    assert [_led_lit(world, 0), _led_lit(world, 1)] == [False, True]


def test_a_press_past_70_percent_toggles_once_and_rearms_above_30_percent() -> None:
    world = _world()
    _push(world, 0, [0.2, 0.5, 0.69])
    assert not world.is_on(0)
    _push(world, 0, [0.75, 1.0, 0.5, 0.9, 0.35])  # no re-arm while below 30 %
    assert world.is_on(0) and _led_lit(world, 0)
    assert len(world.presses) == 1 and world.presses[0].lit
    _push(world, 0, [0.25, 0.8])
    assert not world.is_on(0) and not _led_lit(world, 0)
    assert [p.button for p in world.presses] == [0, 0]


def test_named_press_fails_to_light() -> None:
    world = _world(faults=FaultModel(fail_presses=[1]))
    _push(world, 0, [1.0, 0.0])
    assert not world.is_on(0)
    assert world.presses[0].failed and not world.presses[0].lit
    _push(world, 0, [1.0, 0.0])
    assert world.is_on(0) and not world.presses[1].failed


def test_fault_rate_is_seeded() -> None:
    def failures(seed: int) -> list[bool]:
        faults = FaultModel(rate=0.3, seed=seed)
        return [faults.fails(k) for k in range(1, 401)]

    assert failures(3) == failures(3)
    assert failures(3) != failures(4)
    assert np.mean(failures(3)) == pytest.approx(0.3, abs=0.06)


def test_leo_state_and_time_carry_over_to_a_new_layout() -> None:
    first = _world()
    first.data.qpos[3] = 0.4
    first.data.time = 12.5
    carried = first.leo()
    second = World((ButtonSpec("blue", "OFF"),) * 3, leo_state=carried)
    assert second.data.qpos[3] == pytest.approx(0.4)
    assert second.data.time == pytest.approx(12.5)
    assert second.n_buttons == 3
