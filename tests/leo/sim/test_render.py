"""Offscreen frames and the checks of their arguments."""

import pytest

from leo.scenarios.format import ButtonSpec
from leo.sim.render import FrameRenderer, RenderError, check_camera, parse_size
from leo.sim.world import World


@pytest.mark.parametrize(("text", "size"), [("640x480", (640, 480)), ("320X240", (320, 240))])
def test_parse_size(text: str, size: tuple[int, int]) -> None:
    assert parse_size(text) == size


@pytest.mark.parametrize("text", ["640", "axb", "8x8", "4000x3000", "-640x480"])
def test_bad_sizes_are_refused(text: str) -> None:
    with pytest.raises(RenderError, match="--size"):
        parse_size(text)


def test_unknown_camera_is_refused() -> None:
    assert check_camera("leo_eye") == "leo_eye"
    with pytest.raises(RenderError, match="--camera 'top': unknown camera"):
        check_camera("top")


@pytest.mark.parametrize("camera", ["front", "leo_eye"])
def test_frames_have_the_asked_size_and_show_the_scene(camera: str) -> None:
    world = World((ButtonSpec("red", "ON"), ButtonSpec("green", "OFF")))
    renderer = FrameRenderer(world.model, camera, (160, 120))
    frame = renderer.render(world.data)
    renderer.close()
    assert frame.shape == (120, 160, 3)
    assert frame.std() > 10
