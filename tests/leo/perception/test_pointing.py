"""The teacher's pointing from Leo's eye: the forearm's ray, the referent, the doubt margin."""

import numpy as np
import pytest

from leo.interaction.teacher import TeacherBody
from leo.perception.measure import gaze_at
from leo.perception.pointing import MARGIN, Ray, referent
from leo.perception.vision import WATCH, Vision
from leo.sim.world import Viewing, World
from leo.vocabulary.buttons import ButtonSpec

ROW = {i: np.array([0.2, y, 0.694]) for i, y in enumerate((0.16, 0.08, 0.0, -0.08, -0.16))}


def _ray_towards(target: np.ndarray, off_deg: float = 0.0) -> Ray:
    origin = np.array([0.55, -0.05, 0.87])
    direction = (target - origin) / np.linalg.norm(target - origin)
    side = np.cross(direction, [0, 0, 1.0])
    side /= np.linalg.norm(side)
    turned = np.cos(np.radians(off_deg)) * direction + np.sin(np.radians(off_deg)) * side
    return Ray(origin, turned)


def test_the_nearest_button_by_angle_is_the_referent() -> None:
    found = referent(_ray_towards(ROW[3], off_deg=2.0), ROW)
    assert found.target == 3 and found.unsure == ()
    assert found.angles[3] == pytest.approx(2.0, abs=1e-6)


def test_two_buttons_nearly_equally_near_make_leo_unsure() -> None:
    midway = (ROW[1] + ROW[2]) / 2
    found = referent(_ray_towards(midway), ROW)
    assert found.target is None and set(found.unsure) == {1, 2}
    assert abs(found.angles[1] - found.angles[2]) < np.degrees(MARGIN)


def test_a_ray_far_from_every_button_points_at_nothing() -> None:
    found = referent(Ray(np.array([0.55, 0.0, 0.87]), np.array([0.0, 0.0, 1.0])), ROW)
    assert (found.target, found.unsure) == (None, ())


@pytest.mark.parametrize(("target", "light"), [(0, 1.0), (2, 1.0), (4, 1.0), (1, 0.4), (3, 0.1)])
def test_the_forearm_seen_gives_the_teachers_ray_within_half_a_degree(
    target: int, light: float,
) -> None:
    colours = ("red", "green", "blue", "white", "yellow")
    world = World(tuple(ButtonSpec(c, "OFF") for c in colours), viewing=Viewing(light=light))
    vision = Vision(world)
    gaze_at(world, WATCH)
    teacher = TeacherBody(world)
    teacher.point_at(target)
    read = vision.read_pointing()
    true = world.data.body("teacher_arm").xmat.reshape(3, 3)[:, 0]
    assert read.ray is not None
    assert np.degrees(np.arccos(np.clip(read.ray.direction @ true, -1, 1))) < 0.5
    tip = world.data.site("teacher_fingertip").xpos
    assert np.linalg.norm(read.ray.origin - tip) < 0.015  # the fingertip within 15 mm
    vision.close()


def test_the_teachers_pointing_error_is_the_angle_seen_from_the_fingertip() -> None:
    world = World((ButtonSpec("red", "OFF"), ButtonSpec("green", "OFF"), ButtonSpec("blue", "OFF")))
    for error in (2.0, 4.0, 8.0):
        teacher = TeacherBody(world, error, seed=3)
        teacher.point_at(1)
        tip = world.data.site("teacher_fingertip").xpos
        ray = world.data.body("teacher_arm").xmat.reshape(3, 3)[:, 0]
        to_cap = world.data.site("button1_cap_top").xpos - tip
        off = np.degrees(np.arccos(ray @ to_cap / np.linalg.norm(to_cap)))
        assert off == pytest.approx(error, abs=0.01)
