"""Offscreen frames and the checks of their arguments."""

import numpy as np
import pytest

from leo.interaction.teacher import TeacherBody
from leo.sim.render import FrameRenderer, RenderError, check_camera, parse_size
from leo.sim.world import World
from leo.vocabulary.buttons import ButtonSpec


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


@pytest.mark.parametrize("camera", ["close", "leo_eye"])
def test_frames_have_the_asked_size_and_show_the_scene(camera: str) -> None:
    world = World((ButtonSpec("red", "ON"), ButtonSpec("green", "OFF")))
    renderer = FrameRenderer(world.model, camera, (160, 120))
    frame = renderer.render(world.data)
    renderer.close()
    assert frame.shape == (120, 160, 3)
    assert frame.std() > 10


def test_a_lit_button_reads_at_640x480_from_the_video_camera() -> None:
    """The LED ring and the cap glow: at least 30 pixels change between OFF and ON."""
    frames = []
    for state in ("OFF", "ON"):
        world = World((ButtonSpec("green", state), ButtonSpec("red", "OFF")))
        renderer = FrameRenderer(world.model, "front", (640, 480))
        frames.append(renderer.render(world.data).astype(int))
        renderer.close()
    changed = np.abs(frames[1] - frames[0]).max(axis=2) > 60
    assert changed.sum() >= 30
    rows, cols = np.nonzero(changed)
    assert np.ptp(rows) < 40 and np.ptp(cols) < 40  # all of it at the one button
    assert frames[1][changed].mean() > frames[0][changed].mean() + 60  # brighter when ON


def test_the_room_camera_shows_leo_the_buttons_and_the_teachers_pointing() -> None:
    """`front` frames Leo's face and the buttons; the teacher's head is beside the camera (Leo's
    eye contact looks within 35 degrees of it) and the pointing hand reaches in."""
    world = World((ButtonSpec("red", "OFF"), ButtonSpec("green", "OFF"), ButtonSpec("blue", "ON")))
    model, data = world.model, world.data
    cam = model.camera("front").id
    rot = data.cam_xmat[cam].reshape(3, 3)
    half_y = np.tan(np.radians(model.cam_fovy[cam]) / 2)

    def in_view(point: np.ndarray) -> bool:
        x, y, z = rot.T @ (point - data.cam_xpos[cam])
        return z < 0 and abs(y / -z) < 0.9 * half_y and abs(x / -z) < 0.95 * half_y * 4 / 3

    gaze = data.site("head_gaze").xpos
    assert in_view(gaze)
    assert all(in_view(data.site(f"button{i}_cap_top").xpos) for i in range(3))
    to_teacher = data.site("teacher_face").xpos - gaze
    to_camera = data.cam_xpos[cam] - gaze
    cosine = to_teacher @ to_camera / np.linalg.norm(to_teacher) / np.linalg.norm(to_camera)
    assert np.degrees(np.arccos(cosine)) < 35.0
    teacher = TeacherBody(world)
    for button in range(3):
        teacher.point_at(button)
        assert in_view(data.site("teacher_fingertip").xpos), button
