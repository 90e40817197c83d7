"""Collisions on the whole path: every gesture from every posture the agent uses, planned and
run, touches nothing but what it may; a colliding motion is refused before it moves.

The planned paths of every gesture x posture in the agent's 3-button scene are checked at the
control rate (`gestures.motion` refuses any that comes within `CLEARANCE`); the presses run in
physics in the 2-button scene (the 5-button scene's in test_gestures) and the other gestures
from the leaning and looking postures in the 3-button scene, where the only contact allowed is
the pressing fingertip on its cap. Least distances are printed (pytest -s) for the report.
"""

import gc
import itertools
import weakref

import mujoco
import numpy as np
import pytest

from control import collision, ik
from control import gestures as g
from control.collision import CLEARANCE, PathChecker
from control.errors import CollisionError
from control.limits import N_JOINTS, joint_limits
from control.runner import Runner
from control.trajectory import Motion, Part, plan
from description.joints import arm_joints
from description.scene import build_scene

ROOM = 0.05
"""Distances are measured up to this far (m); farther reads as this."""


def _home(model: mujoco.MjModel) -> mujoco.MjData:
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    mujoco.mj_forward(model, data)
    return data


def _posed(model: mujoco.MjModel, q: np.ndarray, gesture: g.Gesture) -> np.ndarray:
    out = q.copy()
    out[[model.joint(j).qposadr[0] for j in gesture.joints]] = gesture.keyframes[-1].q
    return out


def postures(model: mujoco.MjModel) -> dict[str, np.ndarray]:
    """The postures the agent gestures from: upright at home, leaning forward (after "Let's
    learn"), looking at a button, ears perked (while listening)."""
    home = _home(model)
    q = home.qpos.copy()
    middle = home.site("button1_cap_top").xpos.copy()
    return {
        "home": q,
        "leaning": _posed(model, q, g.lean_forward(model, q)),
        "looking": _posed(model, q, g.look_at(model, q, middle)),
        "ears perked": _posed(model, q, g.perk_ears(model, q)),
    }


def gestures(model: mujoco.MjModel, q: np.ndarray) -> dict[str, g.Gesture]:
    """Every gesture of the library from joint vector q, by name."""
    data = mujoco.MjData(model)
    data.qpos[:] = q
    mujoco.mj_kinematics(model, data)
    caps = [data.site(f"button{i}_cap_top").xpos.copy() for i in range(g.button_count(model))]
    face = g.teacher_face(data)
    library = {f"press {i}": g.press(model, q, i) for i in range(len(caps))}
    library |= {f"point {i}": g.point(model, q, cap, hold=0.3) for i, cap in enumerate(caps)}
    library["point teacher"] = g.point(model, q, data.body("teacher_head").xpos, hold=0.3)
    library |= {f"look {i}": g.look_at(model, q, cap) for i, cap in enumerate(caps)}
    library["eye contact"] = g.look_at(model, q, face)
    library["glance"] = g.glance(model, q, [caps[0], face], times=1, hold=0.1)
    library |= {f"{s} nod": g.nod(model, q, s) for s in g.NOD_DEPTH}
    library |= {"shake": g.shake(model, q), "perk ears": g.perk_ears(model, q),
                "droop ears": g.droop_ears(model, q), "lean forward": g.lean_forward(model, q),
                "blink": g.blink(model, q)}
    library |= {name: g.expression(model, q, name) for name in g.EXPRESSIONS}
    library |= {f"hand to ear {s}": g.hand_to_ear(model, q, s, hold=0.2) for s in "lr"}
    return library


@pytest.fixture(scope="module")
def planned(scene3: mujoco.MjModel) -> dict[tuple[str, str], tuple[np.ndarray, g.Gesture]]:
    """Every gesture from every posture, planned (and so path-checked) in the 3-button scene."""
    out = {}
    for posture, q in postures(scene3).items():
        for name, gesture in gestures(scene3, q).items():
            out[(posture, name)] = (q, gesture)
    return out


def test_every_planned_path_keeps_its_clearance(
    scene3: mujoco.MjModel, planned: dict
) -> None:
    room = PathChecker(scene3, margin=ROOM)
    least: dict[str, tuple[float, str, tuple[str, str]]] = {}
    for (posture, name), (q, gesture) in planned.items():
        motion = g.motion(scene3, q, [gesture])  # raises CollisionError on a touching path
        every_10_ms = itertools.islice(room.sampled(motion), None, None, 5)
        closest = room.closest(every_10_ms, q, gesture.allowed)
        assert closest.distance >= CLEARANCE, (posture, name, closest)
        if name not in least or closest.distance < least[name][0]:
            least[name] = (closest.distance, posture, closest.pair)
    print("\nleast distance along the planned path, over the postures (mm):")
    for name, (distance, posture, pair) in sorted(least.items()):
        print(f"  {name:16s} {distance * 1000:5.1f}  from {posture}: {' / '.join(pair)}")
    assert len(least) == len(gestures(scene3, postures(scene3)["home"]))


def _run_clean(
    model: mujoco.MjModel, runner: Runner, q: np.ndarray, gesture: g.Gesture
) -> float:
    """Run a gesture in physics from q; assert only allowed contacts; the least distance."""
    data = _home(model)
    data.qpos[:] = q
    mujoco.mj_forward(model, data)
    log = runner.run(data, g.motion(model, q, [gesture]), settle=0.1)
    allowed = {frozenset(pair) for pair in gesture.allowed}
    extra = {pair for pair in log.touched() if frozenset(pair) not in allowed}
    assert not extra, f"{gesture.name}: unwanted contacts {extra}"
    room = PathChecker(model, margin=ROOM)
    path = [(t, log.q[k]) for k, t in enumerate(log.time) if k % 5 == 0]
    return room.closest(path, q, gesture.allowed).distance


def test_presses_touch_only_their_cap_in_the_2_button_scene() -> None:
    """(The 5-button scene's presses run in test_gestures, which asserts the same.)"""
    colors = ("red", "green")
    model = build_scene(colors)
    runner = Runner(model)
    q = _home(model).qpos.copy()
    for i in range(len(colors)):
        distance = _run_clean(model, runner, q, g.press(model, q, i))
        print(f"\n{len(colors)} buttons, press {i}: least distance {distance * 1000:.1f} mm")


@pytest.mark.parametrize("posture", ["leaning", "looking"])
def test_gestures_from_the_agents_postures_touch_nothing_in_physics(
    scene3: mujoco.MjModel, planned: dict, posture: str
) -> None:
    runner = Runner(scene3)
    names = ("press 0", "press 2", "point 1", "point teacher", "hand to ear r", "full nod",
             "shake", "droop ears", "surprise")
    for name in names:
        q, gesture = planned[(posture, name)]
        distance = _run_clean(scene3, runner, q, gesture)
        print(f"\nfrom {posture}, {name}: least distance {distance * 1000:.1f} mm")


def test_a_colliding_motion_is_refused_before_it_moves(
    scene3: mujoco.MjModel, ready_data: mujoco.MjData
) -> None:
    before = ready_data.qpos.copy()
    straighten = g.joint_gesture("straighten", scene3, ready_data.qpos, [{"elbow_l": 0.0}])
    with pytest.raises(CollisionError, match="would touch table_top") as refused:
        g.motion(scene3, ready_data.qpos, [straighten])
    assert refused.value.distance < CLEARANCE and refused.value.time > 0.0
    across = g.joint_gesture("across", scene3, ready_data.qpos, [
        {"shoulder_roll_l": -0.3, "shoulder_yaw_l": 1.2, "elbow_l": 2.3}])
    with pytest.raises(CollisionError, match="chest_collision"):
        g.motion(scene3, ready_data.qpos, [across])
    np.testing.assert_array_equal(ready_data.qpos, before)
    assert ready_data.time == 0.0


def test_the_ik_avoids_buttons_body_head_ears_and_the_other_arm(scene3: mujoco.MjModel) -> None:
    world = ik.obstacle_geoms(scene3)
    for i in range(3):
        assert {f"button{i}_cap", f"button{i}_housing"} <= set(world)
    assert "table_top" in world
    assert {"chest_collision", "head_collision", "ear_l_collision", "ear_r_collision"} <= set(
        ik.body_geoms(scene3))
    assert "forearm_l_collision" in ik.arm_geoms(scene3, "l")


def test_checked_scenes_are_let_go() -> None:
    """Path checkers and the IK's scene data are kept for the last few scenes only: a study
    worker builds thousands of scenes, and each kept one holds its model and data."""
    refs = []
    for _ in range(collision.SCENES_KEPT + 4):
        scene = build_scene(["red", "green"])
        home = scene.key("home").qpos.copy()
        jaw = joint_limits(scene).subset(["jaw"])
        motion = Motion(home[:N_JOINTS], [Part(plan(home[jaw.joints], [[0.2]], jaw))])
        collision.check_path(scene, motion, home)
        ik.IK(scene, home, arm_joints("r"))
        refs.append(weakref.ref(scene))
        del scene
    gc.collect()
    alive = sum(ref() is not None for ref in refs)
    assert alive <= max(collision.SCENES_KEPT, ik.SCENES_KEPT) < len(refs)
