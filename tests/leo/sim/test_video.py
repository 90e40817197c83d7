"""The offscreen video: its length in sim time, the LED lighting up, and the captions."""

from pathlib import Path

import imageio.v2 as imageio
import mujoco
import numpy as np
import pytest

from leo.interaction.session import Session
from leo.scenarios.format import parse_scenario
from leo.sim.video import TITLE_SECONDS, VideoRecorder

FPS = 15
SIZE = (320, 240)
SCENARIO = """\
name = "one-press"
description = "Leo presses the red button"
seed = 0

[[trials]]
buttons = ["red:OFF", "green:OFF"]
say = ["Press the red button"]
"""


@pytest.fixture(scope="module")
def filmed(tmp_path_factory: pytest.TempPathFactory) -> tuple[Session, dict, list[np.ndarray]]:
    path = tmp_path_factory.mktemp("video") / "one-press.mp4"
    video = VideoRecorder(path, "front", SIZE, FPS)
    session = Session(parse_scenario(SCENARIO, "one-press.toml"), video=video)
    try:
        report = session.run()
    finally:
        video.close()
    frames = [frame for frame in imageio.get_reader(path)]  # its len() is inf
    return session, report, frames


def _pixel(model: mujoco.MjModel, data: mujoco.MjData, point: np.ndarray) -> tuple[int, int]:
    """Where a world point lands in the front camera's image (row, column)."""
    cam = model.camera("front").id
    rot = data.cam_xmat[cam].reshape(3, 3)
    x, y, z = rot.T @ (point - data.cam_xpos[cam])
    focal = SIZE[1] / 2 / np.tan(np.radians(model.cam_fovy[cam]) / 2)
    return int(SIZE[1] / 2 - focal * y / -z), int(SIZE[0] / 2 + focal * x / -z)


def test_frame_count_is_sim_time_times_fps(filmed) -> None:
    _, report, frames = filmed
    assert abs(len(frames) - report["sim_time_s"] * FPS) <= 1.0
    assert frames[0].shape == (SIZE[1], SIZE[0], 3)


def test_the_led_lights_up_in_the_frames_after_the_press(filmed) -> None:
    session, _, frames = filmed
    world = session.live.world
    press = world.presses[0]
    assert press.button == 0 and press.lit
    row, col = _pixel(world.model, world.data, world.data.geom("button0_led").xpos)
    before = frames[int((TITLE_SECONDS + 0.2) * FPS)][row - 1:row + 2, col - 1:col + 2]
    after = frames[int((press.time + 0.5) * FPS)][row - 1:row + 2, col - 1:col + 2]
    assert np.abs(after.astype(int) - before.astype(int)).mean() > 40
    assert after.mean() > before.mean()


def test_captions_show_the_teachers_words_while_they_speak(filmed) -> None:
    session, _, frames = filmed
    said = next(e for e in session.events if e.who == "teacher")
    frame = frames[int((said.time + 0.3) * FPS)]
    caption = frame[-30:, :, :].astype(int)
    assert caption.std() > 20  # text on the dark band, not a blank strip
    title = frames[0][SIZE[1] // 2 - 20:SIZE[1] // 2 + 20]
    assert (title.min(axis=2) > 180).sum() > 50  # the scenario's name in white on the card


def test_an_unwritable_video_path_fails_at_once(tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(Exception, match="cannot write there"):
        VideoRecorder(blocker / "v.mp4", "front", SIZE, FPS)
