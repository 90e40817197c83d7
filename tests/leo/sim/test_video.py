"""The offscreen video: title card, length in sim time, the LED lighting up, and the captions."""

from pathlib import Path

import imageio.v2 as imageio
import mujoco
import numpy as np
import pytest
from PIL import Image, ImageDraw, ImageFont

from leo.interaction.agent import Event
from leo.interaction.session import Session
from leo.scenarios.format import parse_scenario
from leo.sim.video import (
    MISSING,
    Captions,
    Typesetter,
    VideoRecorder,
    _band,
    _blend,
    contact_sheet,
    default_times,
    load_font,
    sim_frame,
)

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


def _at(frames: list[np.ndarray], time: float) -> np.ndarray:
    return frames[sim_frame(time, FPS)]


def test_frame_count_is_the_title_card_and_sim_time_times_fps(filmed) -> None:
    session, report, frames = filmed
    assert session.video.title_frames == 2 * FPS
    assert abs(len(frames) - 2 * FPS - report["sim_time_s"] * FPS) <= 1.0
    assert frames[0].shape == (SIZE[1], SIZE[0], 3)


def test_the_title_card_comes_before_the_first_sim_frame(filmed) -> None:
    session, _, frames = filmed
    middle = slice(SIZE[1] // 2 - 20, SIZE[1] // 2 + 20)
    card, first = frames[session.video.title_frames - 1], _at(frames, 0.0)
    assert (card[middle].min(axis=2) > 180).sum() > 50  # the scenario's name in white
    assert card[middle].mean() < 50  # over a dimmed still
    assert first[middle].mean() > 80  # the first sim frame is not dimmed


def test_the_led_lights_up_in_the_frames_after_the_press(filmed) -> None:
    session, _, frames = filmed
    world = session.live.world
    press = world.presses[0]
    assert press.button == 0 and press.lit
    row, col = _pixel(world.model, world.data, world.data.site("button0_cap_top").xpos)
    before = _at(frames, 0.2)[row - 1:row + 2, col - 1:col + 2]
    assert press.time + 1.0 < len(frames) / FPS - 2  # the last frame is well after it
    after = frames[-1][row - 1:row + 2, col - 1:col + 2]
    assert np.abs(after.astype(int) - before.astype(int)).mean() > 40
    assert after.mean() > before.mean()


def test_the_clock_changes_every_frame(filmed) -> None:
    _, _, frames = filmed
    clock = (slice(0, 16), slice(60, 130))  # "t = 12.34 s" after "Trial 1/1"
    for k in range(sim_frame(1.0, FPS), sim_frame(2.0, FPS)):
        change = np.abs(frames[k + 1][clock].astype(int) - frames[k][clock].astype(int))
        assert (change.max(axis=2) > 80).sum() >= 3, k


def test_captions_show_the_teachers_words_and_no_empty_speaker(filmed) -> None:
    session, _, frames = filmed
    said = next(e for e in session.events if e.who == "teacher")
    band = slice(SIZE[1] - 3 * 16 - 8, SIZE[1])
    bright = lambda frame: (frame[band].min(axis=2) > 150).sum()  # noqa: E731 white-ish text
    assert bright(_at(frames, 0.1)) < 5  # nobody spoke yet: no "Teacher:" with nothing after
    assert bright(_at(frames, said.time + 0.3)) > 40  # the words on the dark band


def test_strip_default_times_lie_inside_the_video(filmed, tmp_path: Path) -> None:
    session, report, _ = filmed
    times = default_times(session.video.path)
    assert len(times) == 6 and 0 < times[0] < times[-1] < report["sim_time_s"]
    out = contact_sheet(session.video.path, times, tmp_path / "strip.png", width=80)
    assert out.exists()


def test_captions_hold_leos_words_and_questions() -> None:
    captions = Captions()
    captions.show(Event(1.0, "teacher", "speech", "Do buttons-on"))
    captions.show(Event(2.0, "leo", "speech", "button 1 did not light; trying again"))
    captions.show(Event(2.0, "leo", "cue", "glances to teacher"))
    lines = [text for text, _ in captions.bottom_lines(4.9)]
    assert lines == ["Teacher: Do buttons-on", "Leo: [glances to teacher]",
                     "Leo says: button 1 did not light; trying again"]
    assert len(captions.bottom_lines(5.1)) == 2  # held for 3 s
    captions.show(Event(6.0, "leo", "question", "Is the colour what matters?"))
    assert captions.bottom_lines(6.5)[-1][0] == "Leo asks: Is the colour what matters?"
    captions.show(Event(7.0, "system", "trial", "trial 2: red:OFF, green:OFF"))
    assert captions.bottom_lines(7.0) == []


@pytest.mark.parametrize("room", [0, 1, 3, 8, 40])
def test_fitting_text_ends_at_any_width(room: float) -> None:
    text = Typesetter(load_font(10))
    fitted = text.fit("buttons-on: press until red left ON button " * 4, room)
    assert text.font.getlength(fitted) <= room
    assert fitted == "" or fitted.endswith("…")


class Measured:
    """A font that counts its measures, and fails past a budget (a fit that measures the text
    once per character it cuts would take hours on a megabyte)."""

    def __init__(self, font, budget: int = 100) -> None:
        self.font, self.budget, self.measures = font, budget, 0

    def getlength(self, text: str) -> float:
        self.measures += 1
        assert self.measures <= self.budget, "measured the text once per character"
        return self.font.getlength(text)

    def getmask(self, text: str):
        return self.font.getmask(text)


def test_a_megabyte_of_text_is_fitted_in_a_few_measures() -> None:
    font = Measured(load_font(14))
    fitted = Typesetter(font).fit("a lesson's description " * 50_000, 620)
    assert fitted.endswith("…") and 600 < font.font.getlength(fitted) <= 620
    assert font.measures <= 12


def test_characters_the_font_lacks_are_shown_as_a_substitute() -> None:
    text = "café über 😀 漢字"
    for typesetter in (Typesetter(load_font(14)), Typesetter(ImageFont.load_default(size=14))):
        shown = typesetter.printable(text)
        assert len(shown) == len(text)
        notdef = typesetter._glyph("\U0010fffd")
        assert all(c == MISSING or c.isspace() or typesetter._glyph(c) != notdef for c in shown)
    assert Typesetter(ImageFont.load_default(size=14)).printable("é") == MISSING  # no é there
    assert Typesetter(load_font(14)).printable("abc") == "abc"


def test_a_tiny_video_is_captioned(tmp_path: Path) -> None:
    video = VideoRecorder(tmp_path / "tiny.mp4", "front", (160, 120), 5, progress=False)
    c = video.captions
    c.trial, c.teacher, c.leo = "Trial 1/1", "Press the red button " * 10, "[perks ears]"
    c.hypothesis, c.confidence = "buttons-on: press until red left ON button", 0.3
    frame = video._caption(np.zeros((120, 160, 3), np.uint8), 1.0)
    video.close()
    assert frame.max() > 150  # some text drawn, and the call returned


def test_an_unwritable_video_path_fails_at_once(tmp_path: Path) -> None:
    blocker = tmp_path / "file"
    blocker.write_text("")
    with pytest.raises(Exception, match="cannot write there"):
        VideoRecorder(blocker / "v.mp4", "front", SIZE, FPS)


def test_a_band_blends_as_alpha_over_the_frame_to_the_last_bit() -> None:
    rng = np.random.default_rng(0)
    frame = rng.integers(0, 256, (60, 80, 3), dtype=np.uint8)
    image = Image.new("RGBA", (50, 20), (0, 0, 0, 150))
    ImageDraw.Draw(image).text((4, 2), "Leo: [nods]", font=load_font(14), fill=(170, 220, 255))
    blended = frame.copy()
    _blend(blended, _band(image, 30, blended))
    rgba = np.asarray(image, dtype=np.int64)
    alpha = rgba[..., 3:] + (rgba[..., 3:] > 0)
    under = frame[30:50, :50].astype(np.int64)
    expected = (under * (256 - alpha) + rgba[..., :3] * alpha) >> 8
    assert np.array_equal(blended[30:50, :50], expected)
    assert np.array_equal(blended[:30], frame[:30])
    assert np.array_equal(blended[:, 50:], frame[:, 50:])
