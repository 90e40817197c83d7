"""The composed scene: slots, buttons in physics, reach, and Menagerie's stability test."""

import mujoco
import numpy as np
import pytest

from description.scene import (
    LAMPS,
    PLUNGER_TRAVEL,
    SceneError,
    build_scene,
    build_spec,
    lamp_materials,
)

COLORS_5 = ["red", "green", "blue", "yellow", "red"]


@pytest.mark.parametrize("n", [2, 3, 4, 5])
def test_slots_run_from_leos_left_to_right(n: int) -> None:
    model = build_scene(COLORS_5[:n])
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    y = [data.body(f"button{i}_button").xpos[1] for i in range(n)]
    assert np.all(np.diff(y) < 0)
    assert np.allclose(np.mean(y), 0.0)
    assert model.nq == 65 + n and model.nu == 65


def test_duplicate_colours_and_cap_colour() -> None:
    model = build_scene(["red", "red", "blue"])

    def cap_rgba(i: int) -> np.ndarray:
        return model.mat_rgba[model.geom_matid[model.geom(f"button{i}_cap").id]]

    assert np.allclose(cap_rgba(0), cap_rgba(1))
    assert not np.allclose(cap_rgba(0), cap_rgba(2))


def test_a_lit_buttons_cap_and_led_glow_in_its_colour() -> None:
    model = build_scene(["red", "green"])
    for lamp in LAMPS:
        off, on = (model.material(name) for name in lamp_materials(0, lamp))
        assert on.emission[0] == 1.0 and off.emission[0] == 0.0
        assert np.argmax(on.rgba[:3]) == 0  # red when lit, not washed out to white
        assert on.rgba[:3].sum() > 1.5 * off.rgba[:3].sum()


@pytest.mark.parametrize("colors", [["red"], ["red"] * 6])
def test_button_count_outside_2_to_5_is_refused(colors: list[str]) -> None:
    with pytest.raises(SceneError, match="2 to 5 buttons"):
        build_scene(colors)


def test_unknown_colour_is_refused() -> None:
    with pytest.raises(SceneError, match="button 1: unknown colour 'mauve'"):
        build_scene(["red", "mauve"])


def test_ready_keyframe_loads_in_the_scene() -> None:
    model = build_scene(["red", "green", "blue"])
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    assert np.allclose(data.qpos[65:], 0.0)
    assert data.qpos[model.joint("elbow_l").qposadr[0]] > 1.0


def test_plunger_travel_is_10_mm_without_cap_housing_contact() -> None:
    model = build_scene(["red", "green"])
    j = model.joint("button0_plunger").id
    assert model.jnt_range[j][0] == pytest.approx(-PLUNGER_TRAVEL)
    cap, housing = model.geom("button0_cap").id, model.geom("button0_housing").id
    collide = (model.geom_contype[cap] & model.geom_conaffinity[housing]) or (
        model.geom_contype[housing] & model.geom_conaffinity[cap]
    )
    assert not collide


def test_every_slot_is_within_reach_from_above() -> None:
    """A vertical hand over each cap puts its wrist within one arm's reach."""
    model = build_scene(COLORS_5)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    reach = {}
    for side in "lr":
        shoulder = data.body(f"shoulder_pitch_{side}_link").xpos
        elbow = data.body(f"elbow_{side}_link").xpos
        wrist = data.body(f"wrist_pitch_{side}_link").xpos
        tip = data.site(f"index_tip_{side}").xpos
        arm = np.linalg.norm(elbow - shoulder) + np.linalg.norm(wrist - elbow)
        reach[side] = (shoulder, arm, np.linalg.norm(tip - wrist))
    for i in range(5):
        cap_top = data.site(f"button{i}_cap_top").xpos
        margins = []
        for shoulder, arm, hand in reach.values():
            wrist_goal = cap_top + np.array([0.0, 0.0, hand])
            margins.append(arm - np.linalg.norm(wrist_goal - shoulder))
        assert max(margins) > 0.01, f"slot {i} is {-max(margins):.3f} m out of reach"


def _add_mocap_finger(spec: mujoco.MjSpec, pos: np.ndarray) -> None:
    finger = spec.worldbody.add_body(name="test_finger", mocap=True, pos=list(pos))
    finger.add_geom(
        name="test_finger",
        type=mujoco.mjtGeom.mjGEOM_CAPSULE,
        size=[0.006, 0.01, 0],
        contype=1,
        conaffinity=2,
    )


def test_mocap_finger_presses_the_cap_full_travel_and_the_spring_returns_it() -> None:
    spec = build_spec(["red", "green"])
    model0 = spec.compile()
    data0 = mujoco.MjData(model0)
    mujoco.mj_forward(model0, data0)
    cap_top = data0.site("button1_cap_top").xpos.copy()
    start = cap_top + np.array([0.0, 0.0, 0.03])
    _add_mocap_finger(spec, start)
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    qadr = model.joint("button1_plunger").qposadr[0]
    mocap = model.body("test_finger").mocapid[0]
    bottom = start[2] - 0.03 + 0.016 - PLUNGER_TRAVEL - 0.002  # capsule end 2 mm past full travel

    deepest = 0.0
    while data.time < 1.0:
        s = min(data.time / 0.6, 1.0)
        data.mocap_pos[mocap] = [start[0], start[1], start[2] + s * (bottom - start[2])]
        mujoco.mj_step(model, data)
        deepest = max(deepest, -data.qpos[qadr])
    assert deepest >= 0.95 * PLUNGER_TRAVEL
    assert -data.qpos[qadr] == pytest.approx(PLUNGER_TRAVEL, abs=1e-3)
    other = model.joint("button0_plunger").qposadr[0]
    assert abs(data.qpos[other]) < 5e-4

    data.mocap_pos[mocap] = start
    release = data.time
    while data.time < release + 0.3:
        mujoco.mj_step(model, data)
    assert abs(data.qpos[qadr]) < 5e-4


@pytest.mark.parametrize("n", [2, 3, 5])
def test_scene_is_stable_under_zero_and_random_torques(n: int) -> None:
    """Menagerie's model test: no warnings, no NaN, nothing flies off."""
    model = build_scene(COLORS_5[:n])
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    rng = np.random.default_rng(n)
    lo, hi = model.actuator_ctrlrange.T
    while data.time < 4.0:
        if data.time >= 2.0 and data.time % 0.1 < model.opt.timestep:
            data.ctrl[:] = rng.uniform(lo, hi)
        mujoco.mj_step(model, data)
    assert all(w.number == 0 for w in data.warning)
    assert np.all(np.isfinite(data.qpos)) and np.all(np.isfinite(data.qvel))
    assert np.all(np.linalg.norm(data.xpos, axis=1) < 2.0)


def test_ready_pose_has_the_eyes_on_the_teacher_and_the_hands_over_the_table() -> None:
    model = build_scene(COLORS_5)
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    mujoco.mj_forward(model, data)
    face = data.site("teacher_face").xpos
    for eye in ("gaze_l", "gaze_r"):
        sight = data.site(eye).xmat.reshape(3, 3)[:, 0]
        to_face = (face - data.site(eye).xpos) / np.linalg.norm(face - data.site(eye).xpos)
        assert np.degrees(np.arccos(sight @ to_face)) < 0.5
    for tip in ("index_tip_l", "index_tip_r"):
        height = data.site(tip).xpos[2] - 0.66  # above the table top
        assert 0.03 < height < 0.1
    leo = model.body("base").id
    touching = [
        c for c in data.contact[: data.ncon]
        if leo in model.body_rootid[model.geom_bodyid[[c.geom1, c.geom2]]]
    ]
    assert touching == []  # Leo touches nothing at rest


def test_a_buttons_part_names_come_from_one_accessor_and_read_back() -> None:
    from description.scene import button_of_part, button_part

    model = build_scene(["red", "green", "blue"])
    for i in range(3):
        for part, kind in (("cap", "geom"), ("housing", "geom"), ("cap_top", "site"),
                           ("plunger", "joint")):
            assert getattr(model, kind)(button_part(i, part)).name == f"button{i}_{part}"
            assert button_of_part(button_part(i, part), part) == i
            assert button_of_part(button_part(i, part)) == i
    assert button_of_part("button2_cap", "plunger") is None
    assert button_of_part("table_top") is None
