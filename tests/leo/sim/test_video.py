"""The offscreen video: title card, length in sim time, the LED lighting up, and the captions."""

from pathlib import Path

import imageio.v2 as imageio
import mujoco
import numpy as np
import pytest
from PIL import Image, ImageDraw, ImageFont

from description.scene import COLORS, build_scene
from leo.interaction.agent import Event
from leo.interaction.session import Session
from leo.scenarios.format import parse_scenario
from leo.sim.faces import project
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


def test_the_top_band_cuts_the_hypothesis_after_a_word() -> None:
    text = Typesetter(load_font(16))
    hypothesis = "buttons-on: press until red left ON button"
    for room in (120, 200, 260):
        fitted = text.fit_words(hypothesis, room)
        assert text.font.getlength(fitted) <= room and fitted.endswith(" …"), fitted
        kept = fitted[:-2]
        assert hypothesis.startswith(kept) and hypothesis[len(kept)] in " :", fitted
    assert text.fit_words(hypothesis, 1000) == hypothesis
    assert text.fit_words("buttons-on-and-then-off-again", 60).endswith("…")  # one long word
    font = Measured(load_font(14))
    long = "a lesson's description " * 50_000
    fitted = Typesetter(font).fit_words(long, 620)
    assert fitted.endswith(" …") and long[len(fitted) - 2] == " "  # whole words, cut after one
    assert 620 - font.font.getlength(" description") < font.font.getlength(fitted) <= 620
    assert font.measures <= 30


VIEW = (640, 480)
"""The video's default size."""
HEAD_PX, BUTTON_PX = 60.0, 20.0
"""Least height of Leo's head (ears left out) and width of a button's cap in the default view
at 640x480 (px)."""


def _surface(model: mujoco.MjModel, data: mujoco.MjData, geom: int) -> np.ndarray:
    """Points on a geom's surface in the world: a sphere, capsule or ellipsoid sampled in 400
    directions, a cylinder along its two rims."""
    size, kind = model.geom_size[geom], model.geom_type[geom]
    if kind == mujoco.mjtGeom.mjGEOM_CYLINDER:
        angle = np.linspace(0, 2 * np.pi, 72, endpoint=False)
        rim = np.stack([size[0] * np.cos(angle), size[0] * np.sin(angle), np.ones_like(angle)], 1)
        local = np.concatenate([rim * [1, 1, size[1]], rim * [1, 1, -size[1]]])
    else:
        k = np.arange(400) + 0.5
        z = 1 - 2 * k / 400
        phi = np.pi * (1 + 5**0.5) * k
        unit = np.stack([np.sqrt(1 - z**2) * np.cos(phi), np.sqrt(1 - z**2) * np.sin(phi), z], 1)
        if kind == mujoco.mjtGeom.mjGEOM_ELLIPSOID:
            local = unit * size
        elif kind == mujoco.mjtGeom.mjGEOM_CAPSULE:
            local = unit * size[0] + np.sign(unit[:, 2:]) * [0, 0, size[1]]
        else:
            local = unit * size[0]
    return data.geom_xpos[geom] + local @ data.geom_xmat[geom].reshape(3, 3).T


def _extent(model, data, geoms) -> np.ndarray:
    """The pixel bounding box (col0, row0, col1, row1) of some geoms in the front camera."""
    points = np.concatenate([_surface(model, data, g) for g in geoms])
    pixels = np.array([project(model, data, "front", p, VIEW) for p in points])
    return np.r_[pixels.min(axis=0), pixels.max(axis=0)]


@pytest.mark.parametrize("count", [2, 3, 4, 5])
def test_the_default_view_shows_leos_head_and_every_button_large(
    count: int, tmp_path: Path
) -> None:
    """At 640x480 Leo's head is at least 60 px tall and every button's cap at least 20 px across,
    all of them between the caption bands (the model's points projected into the frame)."""
    model = build_scene(list(COLORS)[:count])
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    mujoco.mj_forward(model, data)
    head = [g for g in range(model.ngeom) if model.geom_group[g] == 2
            and _below(model, model.geom_bodyid[g], "head_pitch_link")
            and not _below(model, model.geom_bodyid[g], "ear_yaw_l_link")
            and not _below(model, model.geom_bodyid[g], "ear_yaw_r_link")]
    video = VideoRecorder(tmp_path / "bands.mp4", "front", VIEW, 30, progress=False)
    top, bottom = video._line + 5, VIEW[1] - video._bottom_h
    video.close()
    col0, row0, col1, row1 = _extent(model, data, head)
    assert row1 - row0 >= HEAD_PX and row0 >= top and 0 <= col0 < col1 <= VIEW[0]
    for slot in range(count):
        col0, row0, col1, row1 = _extent(model, data, [model.geom(f"button{slot}_cap").id])
        assert col1 - col0 >= BUTTON_PX, f"button {slot}: {col1 - col0:.1f} px across"
        assert col0 >= 0 and col1 <= VIEW[0] and row1 <= bottom, f"button {slot} at {row1:.0f}"


def _below(model: mujoco.MjModel, body: int, ancestor: str) -> bool:
    """Whether a body is `ancestor` or inside its subtree."""
    root = model.body(ancestor).id
    while body > 0 and body != root:
        body = model.body_parentid[body]
    return body == root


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
