"""Accuracy on a plant that is not the controller's model (the `perturbed` fixture): masses and
inertias +-20 %, damping and dry friction x2, one control step of latency, 0.001 rad encoder
noise, and all at once (+20 %). The controller keeps the nominal model. Under each: a press lands
<= 3 mm from the cap centre and pushes >= 80 % of the travel, a point aims <= 2 deg off, a gaze is
<= 1 deg off 0.6 s after it starts, and the moving joints track <= 1 deg RMS. The figures are
printed (pytest -s) for the report.
"""

import mujoco
import numpy as np
import pytest

from control import gestures as g
from control.ik import angle_deg

PRESS_MM = 3.0
TRAVEL = 0.8
POINT_DEG = 2.0
GAZE_DEG = 1.0
GAZE_WITHIN = 0.6
RMS_DEG = 1.0


def _home(plant: mujoco.MjModel) -> mujoco.MjData:
    data = mujoco.MjData(plant)
    mujoco.mj_resetDataKeyframe(plant, data, plant.key("home").id)
    mujoco.mj_forward(plant, data)
    return data


def _rms(log, gesture: g.Gesture) -> float:
    return float(log.rms_error_deg()[[log.joint_names.index(j) for j in gesture.joints]].max())


def _sight(data: mujoco.MjData, target: np.ndarray) -> float:
    return max(angle_deg(data.site(s).xmat.reshape(3, 3)[:, 0], target - data.site(s).xpos)
               for s in ("gaze_l", "gaze_r"))


@pytest.fixture(scope="module")
def figures(perturbed, scene3):
    """Press, point and gaze on the perturbed plant, measured."""
    name, index, plant, runner = perturbed
    data = _home(plant)
    button = index % 3  # both hands, every slot
    centre = g.cap_top(scene3, data.qpos, button)
    press = g.press(scene3, data.qpos, button)
    log = runner.run(data, g.motion(scene3, data.qpos, [press]), settle=0.2)
    touches = [c for c in log.contacts
               if c.other_geom == f"button{button}_cap" and c.leo_geom.startswith("index_tip")]
    off_mm = max(np.linalg.norm(c.position[:2] - centre[:2]) for c in touches) * 1000.0
    out = {"button": button, "press_mm": off_mm, "travel": log.max_travel_fraction()[button],
           "rms": [_rms(log, press)]}

    target = data.body("teacher_head").xpos.copy()
    point = g.point(scene3, data.qpos, target, hold=0.3)
    reference = g.motion(scene3, data.qpos, [point])
    aimed = reference.parts[0].trajectory.waypoint_times[0] + 0.2
    tip = f"index_tip_{point.joints[0][-1]}"
    seen: list[float] = []
    t0 = data.time

    def aim(model, d) -> None:
        if not seen and d.time - t0 >= aimed:
            mujoco.mj_kinematics(model, d)
            site = d.site(tip)
            seen.append(angle_deg(site.xmat.reshape(3, 3)[:, 0], target - site.xpos))

    log = runner.run(data, reference, on_step=aim)
    out |= {"point_deg": seen[0]}
    out["rms"].append(_rms(log, point))

    gaze_at = data.site(f"button{2 - button}_cap_top").xpos.copy()
    look = g.look_at(scene3, data.qpos, gaze_at)
    late: list[float] = []
    t0 = data.time

    def gaze(model, d) -> None:
        if d.time - t0 >= GAZE_WITHIN:
            mujoco.mj_kinematics(model, d)
            late.append(_sight(d, gaze_at))

    log = runner.run(data, g.motion(scene3, data.qpos, [look]), settle=GAZE_WITHIN, on_step=gaze)
    out |= {"gaze_deg": max(late)}
    out["rms"].append(_rms(log, look))
    print(f"\n{name}: press {button} {out['press_mm']:.2f} mm off centre, "
          f"{out['travel']:.0%} travel; point {out['point_deg']:.2f} deg; "
          f"gaze {out['gaze_deg']:.2f} deg after {GAZE_WITHIN} s; "
          f"RMS {max(out['rms']):.3f} deg")
    return out


def test_press_lands_on_the_cap_and_pushes_it_through(figures) -> None:
    assert figures["press_mm"] <= PRESS_MM
    assert figures["travel"] >= TRAVEL


def test_point_and_gaze_aim(figures) -> None:
    assert figures["point_deg"] <= POINT_DEG
    assert figures["gaze_deg"] <= GAZE_DEG


def test_tracking_rms_stays_within_a_degree(figures) -> None:
    assert max(figures["rms"]) <= RMS_DEG
