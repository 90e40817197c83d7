"""Button percepts and Leo's look over the table, against the simulation's features."""

import numpy as np
import pytest

from leo.perception.measure import survey
from leo.perception.vision import Vision
from leo.sim.perception import Perception
from leo.sim.world import Viewing, World
from leo.vocabulary.buttons import ButtonSpec

EVERY_COLOUR = (
    (("red", "OFF"), ("green", "ON"), ("blue", "OFF"), ("white", "ON"), ("yellow", "OFF")),
    (("orange", "OFF"), ("purple", "ON"), ("yellow", "ON"), ("white", "OFF")),
    (("purple", "OFF"), ("orange", "ON"), ("red", "ON"), ("green", "OFF"), ("blue", "ON")),
)


def _seen(buttons, viewing: Viewing | None = None) -> tuple[dict, dict, Vision]:
    world = World(tuple(ButtonSpec(c, s) for c, s in buttons), viewing=viewing or Viewing())
    vision = Vision(world)
    survey(world, vision)
    return Perception(world).beliefs(), vision.beliefs(), vision


@pytest.mark.parametrize("buttons", EVERY_COLOUR)
def test_in_normal_light_vision_sees_what_the_simulation_has(buttons) -> None:
    truth, seen, vision = _seen(buttons)
    assert seen == truth  # colour, location word and ON/OFF of every button
    for slot, belief in vision._slotted().items():
        cap = vision.world.data.site(f"button{slot}_cap_top").xpos
        assert np.linalg.norm(belief.position[:2] - cap[:2]) < 0.01  # within 10 mm
    assert vision.camera.frames == 4  # two gazes, two frames each
    vision.close()


def test_in_a_quarter_of_the_light_it_still_sees_them() -> None:
    truth, seen, vision = _seen(EVERY_COLOUR[0], Viewing(light=0.25))
    assert seen == truth
    vision.close()


def test_an_led_too_dim_to_see_reads_off() -> None:
    truth, seen, vision = _seen(EVERY_COLOUR[0], Viewing(led=0.0))
    lit = [key for key, b in truth.items() if b["state"] == "ON"]
    assert lit == ["button1", "button3"]
    assert all(seen[key]["state"] == "OFF" for key in lit)  # at 0, lit looks exactly unlit
    assert all(seen[key] == truth[key] for key in truth if key not in lit)
    vision.close()


def test_a_button_half_behind_a_screen_is_still_seen_and_one_wholly_behind_is_not() -> None:
    truth, seen, vision = _seen(EVERY_COLOUR[0], Viewing(covers=((2, 0.5),)))
    assert seen == truth
    vision.close()
    truth, seen, vision = _seen(EVERY_COLOUR[0], Viewing(covers=((1, 1.0),)))
    assert "button1" not in seen
    assert {k: v for k, v in truth.items() if k != "button1"} == seen
    vision.close()
