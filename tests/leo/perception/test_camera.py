"""Leo's eye camera: intrinsics from fovy, depth along the optical axis, pixels back to points."""

import numpy as np
import pytest

from leo.perception.camera import EyeCamera, Intrinsics
from leo.perception.measure import gaze_at
from leo.perception.percepts import CAP_TOP
from leo.sim.world import World
from leo.vocabulary.buttons import ButtonSpec


def test_intrinsics_follow_from_the_vertical_field_of_view() -> None:
    intrinsics = Intrinsics.from_fovy(60.0, 320, 240)
    assert intrinsics.focal == pytest.approx(120 / np.tan(np.radians(30)))  # 207.8 px
    assert (intrinsics.cx, intrinsics.cy) == (159.5, 119.5)
    corner = intrinsics.rays(np.array([159.5]), np.array([-0.5]))[0]
    assert np.degrees(np.arctan2(corner[1], -corner[2])) == pytest.approx(30.0)


def test_a_caps_pixel_and_depth_give_back_its_world_point() -> None:
    world = World((ButtonSpec("red", "OFF"), ButtonSpec("green", "ON"), ButtonSpec("blue", "OFF")))
    gaze_at(world, [0.2, 0.0, CAP_TOP])
    camera = EyeCamera(world.model)
    frame = camera.capture(world.data)
    cap = world.data.site("button1_cap_top").xpos
    u, v = np.round(frame.pixels(cap[None])[0]).astype(int)
    assert 0 <= u < 320 and 0 <= v < 240
    assert abs(frame.depth[v, u] - frame.depth_of(cap[None])[0]) < 0.002  # metres along the axis
    seen = frame.world_points()[v, u]
    assert np.linalg.norm(seen - cap) < 0.003  # within a pixel's footprint at ~0.2 m
    assert frame.rgb.shape == (240, 320, 3) and camera.frames == 1
    camera.close()
