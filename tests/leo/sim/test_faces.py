"""Leo's faces as a viewer sees them: landmarks move the right way, far enough to see.

Every expression and facial cue runs in physics from neutral (tracked by the controller); each
check names landmarks, the head-frame axis they move along and the least signed motion in mm,
and the least image motion in pixels in the `face` and `close` cameras at 640x480. The face
camera's image must also change where the landmark was.
"""

from pathlib import Path

import mujoco
import numpy as np
import pytest
from PIL import Image

from control import gestures as g
from control.runner import Runner
from description.scene import build_scene
from leo.cli import main
from leo.sim import faces as f

AXES = {"x": 0, "z": 2}
EARS = ("ear_tip_l", "ear_tip_r")
BROWS = ("brow_inner_tip_l", "brow_inner_tip_r", "brow_outer_tip_l", "brow_outer_tip_r")
CORNERS = ("mouth_corner_l", "mouth_corner_r")
LIDS_UP = ("lid_upper_edge_l", "lid_upper_edge_r")
LIDS_DOWN = ("lid_lower_edge_l", "lid_lower_edge_r")

# (landmarks, axis, least signed motion in mm, least pixels in face, in front)
CHECKS: dict[str, list[tuple[tuple[str, ...], str, float, float, float]]] = {
    "happy": [(CORNERS, "z", 8.0, 12.0, 2.5), (EARS, "z", 40.0, 50.0, 10.0)],
    "sad": [(CORNERS, "z", -7.0, 10.0, 1.8), (BROWS[:2], "z", 5.0, 8.0, 1.5),
            (EARS, "z", -90.0, 100.0, 20.0), (EARS, "x", -20.0, 100.0, 20.0)],
    "surprise": [(BROWS, "z", 7.0, 10.0, 1.8), (("lip_lower_mid",), "z", -18.0, 25.0, 4.5),
                 (LIDS_UP, "z", 2.0, 3.0, 1.0)],
    "uncertain": [(BROWS[:1], "z", 5.0, 8.0, 1.5), (EARS[:1], "z", 25.0, 30.0, 6.0),
                  (EARS[1:], "z", -60.0, 70.0, 14.0)],
    "attentive": [(BROWS[:2], "z", 7.0, 10.0, 3.0), (EARS, "x", 70.0, 45.0, 15.0),
                  (LIDS_UP, "z", 2.0, 3.0, 1.0)],
    "perk ears": [(EARS, "z", 60.0, 80.0, 13.0), (EARS, "x", 20.0, 80.0, 13.0)],
    "droop ears": [(EARS, "z", -100.0, 120.0, 22.0), (EARS, "x", -20.0, 120.0, 22.0)],
    "blink": [(LIDS_UP, "z", -15.0, 20.0, 4.0), (LIDS_DOWN, "z", 3.0, 5.0, 1.0)],
}
"""What each face must do, read off the landmarks."""
IMAGE_CHANGE = 6.0
"""Least mean change (grey levels, 0..255) of the face camera's image in a 15-pixel window
around a checked landmark."""


@pytest.fixture(scope="module")
def posed() -> dict:
    """Per face: (joint vector in physics, face-camera frame), and neutral's."""
    model = build_scene(["red", "green", "blue"])
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    mujoco.mj_forward(model, data)
    runner = Runner(model)
    renderer = mujoco.Renderer(model, 480, 640)

    def run(gesture: g.Gesture) -> tuple[np.ndarray, np.ndarray]:
        first = g.Gesture(gesture.name, gesture.joints, gesture.keyframes[:1])
        runner.run(data, g.motion(model, data.qpos, [first]), settle=0.15)
        mujoco.mj_forward(model, data)
        renderer.update_scene(data, "face")
        return data.qpos.copy(), renderer.render().astype(float)

    shots = {"neutral": run(g.expression(model, data.qpos, "neutral"))}
    start = (data.time, data.qpos.copy(), data.qvel.copy())
    for name, gesture in f.face_gestures(model, data.qpos).items():
        data.time, data.qpos[:], data.qvel[:] = start[0], start[1], start[2]
        mujoco.mj_forward(model, data)
        if name != "neutral":
            shots[name] = run(gesture)
    renderer.close()
    return {"model": model, "shots": shots}


@pytest.mark.parametrize("face", sorted(CHECKS))
def test_landmarks_move_the_right_way_and_show(posed: dict, face: str) -> None:
    model, shots = posed["model"], posed["shots"]
    (q0, frame0), (q1, frame1) = shots["neutral"], shots[face]
    motion = f.landmark_motion(model, q0, q1)
    data = mujoco.MjData(model)
    data.qpos[:] = q0
    mujoco.mj_kinematics(model, data)
    mujoco.mj_camlight(model, data)
    for marks, axis, mm, face_px, close_px in CHECKS[face]:
        for mark in marks:
            moved = motion[mark]["mm"][AXES[axis]]
            assert moved * np.sign(mm) >= abs(mm), f"{face}: {mark} moved {moved:.1f} mm in {axis}"
            for camera, least in (("face", face_px), ("close", close_px)):
                px = motion[mark][camera]
                assert px >= least, f"{face}: {mark} moved {px:.1f} px in {camera}"
            col, row = f.project(model, data, "face", data.site(mark).xpos).round().astype(int)
            window = np.s_[max(row - 7, 0):row + 8, max(col - 7, 0):col + 8]
            change = np.abs(frame1[window] - frame0[window]).mean()
            assert change >= IMAGE_CHANGE, f"{face}: the image at {mark} changed by {change:.1f}"


OPEN_MOUTHS = {"surprise": {("corner_l", "lip_lower_l"), ("lip_lower_r", "corner_r")}}
"""Neighbouring lips a face parts on purpose (the jaw dropped)."""
LIPS_MEET = 1.0
"""The most two neighbouring lips may lie apart in the face camera (mm)."""


@pytest.mark.parametrize("face", [*sorted(CHECKS), "neutral"])
def test_the_mouth_is_one_line(posed: dict, face: str) -> None:
    """Neighbouring lip capsules overlap or meet within 1 mm in the face camera."""
    model, data = posed["model"], mujoco.MjData(posed["model"])
    data.qpos[:] = posed["shots"][face][0]
    mujoco.mj_kinematics(model, data)
    mujoco.mj_camlight(model, data)
    gaps = f.lip_gaps(model, data)
    assert len(gaps) == len(f.MOUTH)
    for pair, gap in gaps.items():
        if pair not in OPEN_MOUTHS.get(face, set()):
            assert gap <= LIPS_MEET, f"{face}: {pair} {gap:.1f} mm apart"


def test_the_smile_curves_up_and_the_frown_down(posed: dict) -> None:
    """Happy: the corners at least 8 mm above the upper lip's middle in the head's frame (in
    neutral they are level within 3 mm); sad: at least 5 mm below it."""
    model, data = posed["model"], mujoco.MjData(posed["model"])
    rise = {}
    for face in ("neutral", "happy", "sad"):
        data.qpos[:] = posed["shots"][face][0]
        mujoco.mj_kinematics(model, data)
        mid = f.in_head_frame(data, data.site("lip_upper_mid").xpos)[2]
        rise[face] = min(f.in_head_frame(data, data.site(c).xpos)[2] - mid for c in CORNERS) * 1e3
    assert abs(rise["neutral"]) <= 3.0 and rise["happy"] >= 8.0 and rise["sad"] <= -5.0, rise


def test_attentive_raises_the_inner_brows_and_is_not_perked_ears(posed: dict) -> None:
    """Attentive: each inner brow tip at least 8 mm above its outer tip (a raised inner brow, not
    a frowning V), and it differs from "perk ears" in the face camera by at least 12 px at the
    inner brows and 40 px at the ear tips."""
    model, shots = posed["model"], posed["shots"]
    data = mujoco.MjData(model)
    data.qpos[:] = shots["attentive"][0]
    mujoco.mj_kinematics(model, data)
    for side in ("l", "r"):
        inner, outer = (f.in_head_frame(data, data.site(f"brow_{part}_tip_{side}").xpos)[2]
                        for part in ("inner", "outer"))
        assert (inner - outer) * 1e3 >= 8.0, f"brow {side}: inner {1e3 * (inner - outer):.1f} mm"
    apart = f.landmark_motion(model, shots["perk ears"][0], shots["attentive"][0])
    for mark, least in (("brow_inner_tip_l", 12.0), ("brow_inner_tip_r", 12.0),
                        ("ear_tip_l", 40.0), ("ear_tip_r", 40.0)):
        assert apart[mark]["face"] >= least, f"{mark}: {apart[mark]['face']:.1f} px"


def test_blink_closes_the_lids(posed: dict) -> None:
    model, shots = posed["model"], posed["shots"]
    data = mujoco.MjData(model)
    gaps = []
    for face in ("neutral", "blink"):
        data.qpos[:] = shots[face][0]
        mujoco.mj_kinematics(model, data)
        up, down = (f.in_head_frame(data, data.site(s).xpos) for s in LIDS_UP[:1] + LIDS_DOWN[:1])
        gaps.append((up - down)[2] * 1000.0)
    assert gaps[0] >= 15.0 and gaps[1] <= 1.0, f"lid gap {gaps[0]:.1f} mm open, {gaps[1]:.1f} shut"


def test_projection_matches_the_renderer() -> None:
    """A site's projected pixel is where the renderer draws it (the ear tip, visible)."""
    model = build_scene(["red", "green"])
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    mujoco.mj_forward(model, data)
    renderer = mujoco.Renderer(model, 480, 640)
    renderer.update_scene(data, "face")
    col, row = f.project(model, data, "face", data.site("nose_tip").xpos).round().astype(int)
    renderer.enable_segmentation_rendering()
    segments = renderer.render()[..., 0]
    renderer.close()
    seen = {int(model.geom_bodyid[s]) for s in segments[row - 2:row + 3, col - 2:col + 3].ravel()
            if s >= 0}
    assert model.body("snout_link").id in seen


def test_leo_faces_writes_the_sheet(tmp_path: Path) -> None:
    out = tmp_path / "faces.png"
    assert main(["faces", "--out", str(out), "--size", "160x120"]) == 0
    sheet = Image.open(out)
    rows = -(-len(f.face_gestures(*_home())) // f.COLUMNS)
    assert sheet.size == (f.COLUMNS * 160, rows * 120)
    assert np.asarray(sheet).std() > 10


def _home() -> tuple[mujoco.MjModel, np.ndarray]:
    model = build_scene(["red", "green"])
    return model, model.key("home").qpos.copy()


@pytest.mark.parametrize(
    ("args", "message"),
    [(["--out", "faces.jpg"], "must end in .png"), (["--out", "x.png", "--size", "big"], "--size")],
)
def test_leo_faces_refuses_bad_arguments(
    tmp_path: Path, capsys: pytest.CaptureFixture, args: list[str], message: str
) -> None:
    args = [str(tmp_path / a) if a.endswith(("png", "jpg")) else a for a in args]
    assert main(["faces", *args]) == 2
    assert message in capsys.readouterr().err
    assert not list(tmp_path.iterdir())
