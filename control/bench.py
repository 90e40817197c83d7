"""The control layer's benchmarks for `leo bench`, beside the modules they measure: IK ticks
against mink's own ways, trajectory planning, tracking ticks, servo steps, mj_step, and one
press planned and run in physics. Each returns wall times (s) or a dict of figures; `leo bench`
holds them to references measured in the same run."""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence

import mink  # the reference rows call mink itself, not through the IK's stand-in
import mujoco
import numpy as np

from control.dynamics import Dynamics
from control.gestures import motion, press
from control.ik import (
    DEFAULT_SOLVER,
    IK,
    IKOptions,
    align,
    body_geoms,
    hand_geoms,
    obstacle_geoms,
    reach,
)
from control.limits import N_JOINTS, joint_limits
from control.runner import SHOWCASE_POSES, Runner, pose, ready_pose
from control.tracking import Tracker
from control.trajectory import plan
from description.joints import JOINT_NAMES, arm_joints
from description.scene import PLUNGER_TRAVEL, build_scene, button_part

BENCH_COLORS = ("red", "green", "blue")
"""The 3-button scene the benchmarks run in."""

# The IK: per-tick wall times (s) of the press task set.

BENCH_BUTTON = 0
"""The button whose press the benchmarks solve."""


BENCH_MODES = ("reduced", "frozen", "stock")
"""The IK's own tick on the reduced model, and mink's on the full model with
`DofFreezingTask` holding the other joints, and on all 65 joints free (stock)."""


def bench_ik(solver: str = DEFAULT_SOLVER, samples: int = 500) -> dict[str, list[float]]:
    """Wall times of one tick of the press task set, by `BENCH_MODES`: one tick of each mode in
    turn, so that the machine's load weighs on every mode alike."""
    ticks = {mode: _press_tick(mode, solver) for mode in BENCH_MODES}
    times: dict[str, list[float]] = {mode: [] for mode in BENCH_MODES}
    for _ in range(samples + 1):
        for mode, tick in ticks.items():
            times[mode].append(tick())
    return {mode: spent[1:] for mode, spent in times.items()}


def _press_tick(mode: str, solver: str) -> Callable[[], float]:
    """A function timing one tick of the press task set from the same start, in `mode`."""
    scene = build_scene(BENCH_COLORS)
    data = mujoco.MjData(scene)
    mujoco.mj_resetDataKeyframe(scene, data, scene.key("home").id)
    mujoco.mj_kinematics(scene, data)
    top = data.site(button_part(BENCH_BUTTON, "cap_top")).xpos.copy()
    side = "l" if top[1] > 0 else "r"
    arm = (*arm_joints(side), f"index_flex_{side}", f"index_curl_{side}")
    hand = hand_geoms(scene, side)
    pressed = button_part(BENCH_BUTTON, "")
    others = tuple(g for g in obstacle_geoms(scene) if not g.startswith(pressed))
    avoid = [(hand, others), (hand, body_geoms(scene))]
    free = arm if mode == "reduced" else JOINT_NAMES
    solver_ik = IK(scene, data.qpos, free, avoid, IKOptions(solver=solver), mode == "reduced")
    constraints = []
    if mode == "frozen":
        model = solver_ik.reduced.model
        frozen = [model.joint(j).dofadr[0] for j in JOINT_NAMES if j not in arm]
        constraints = [mink.DofFreezingTask(model, frozen)]
    tip = f"index_tip_{side}"
    press = top - np.array([0.0, 0.0, PLUNGER_TRAVEL + 0.002])
    targets = [reach(tip, press).task, align(tip, (0.0, 0.0, -1.0)).task]
    config = solver_ik.configuration
    q_start = config.q
    opts = solver_ik.options

    def tick() -> None:
        if mode == "reduced":  # the IK's own tick, as `IK.solve` runs it
            solver_ik.tick(targets)
            return
        vel = mink.solve_ik(
            config, [*targets, solver_ik.posture], opts.dt, solver, damping=opts.damping,
            limits=solver_ik.limits, constraints=constraints,
        )
        config.integrate_inplace(vel, opts.dt)

    def timed() -> float:
        config.update(q_start)
        begin = time.perf_counter()
        tick()
        return time.perf_counter() - begin

    return timed


# Planning, tracking and stepping: each returns per-sample wall times (s).


def bench_trajectory_planning(samples: int = 300) -> list[float]:
    """Plan a full-body move from `home` through two poses and back (3 waypoints)."""
    model = build_scene(BENCH_COLORS)
    limits = joint_limits(model)
    q0 = ready_pose(model)
    waypoints = [pose(model, p) for p in SHOWCASE_POSES.values()] + [q0]
    return _timed(lambda: plan(q0, waypoints, limits), samples)


def bench_tracker_tick(samples: int = 3000) -> list[float]:
    """One tracker tick in the 3-button scene, Leo holding `home`."""
    _, data, hold = _holding_ready()
    return _timed(lambda: hold(data), samples)


def bench_planned_tick(samples: int = 3000) -> list[float]:
    """One planned tracking tick (`Tracker.tick_planned`) along a full-body move from `ready`."""
    model, data, _ = _holding_ready()
    tracker = Tracker(model, Dynamics(model))
    q0 = ready_pose(model)
    move = plan(q0, [pose(model, SHOWCASE_POSES["arms_up_head_turned"]), q0], joint_limits(model))
    steps = math.ceil(move.duration / model.opt.timestep)
    torque_plan = tracker.plan(*move.sample_many(np.arange(steps) * model.opt.timestep))
    ticks = iter(range(10**9))
    return _timed(lambda: tracker.tick_planned(data, torque_plan, next(ticks) % steps), samples)


def bench_servo_step(runs: int = 5) -> list[float]:
    """Wall time per physics step of a servo run (planning included): a full-body move from
    `home` through `arms_up_head_turned` and back, one sample per run."""
    model = build_scene(BENCH_COLORS)
    runner = Runner(model)
    q0 = ready_pose(model)
    move = plan(q0, [pose(model, SHOWCASE_POSES["arms_up_head_turned"]), q0], joint_limits(model))
    samples = []
    for _ in range(runs + 1):
        data = _ready_data(model)
        start = time.perf_counter()
        log = runner.run(data, move)
        samples.append((time.perf_counter() - start) / len(log.time))
    return samples[1:]


def bench_mj_step(samples: int = 3000) -> list[float]:
    """One mj_step of the 3-button scene, Leo held in `home` by the tracker (untimed)."""
    model, data, hold = _holding_ready()
    times = []
    for _ in range(samples):
        hold(data)
        start = time.perf_counter()
        mujoco.mj_step(model, data)
        times.append(time.perf_counter() - start)
    return times


def _holding_ready() -> tuple[mujoco.MjModel, mujoco.MjData, Callable[[mujoco.MjData], object]]:
    """The 3-button scene at `home`, and one tracker tick holding Leo there."""
    model = build_scene(BENCH_COLORS)
    tracker = Tracker(model, Dynamics(model))
    q_ref, zero = ready_pose(model), np.zeros(N_JOINTS)
    return model, _ready_data(model), lambda data: tracker.tick(data, q_ref, zero, zero)


def _ready_data(model: mujoco.MjModel) -> mujoco.MjData:
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    mujoco.mj_forward(model, data)
    return data


def _timed(action: Callable[[], object], samples: int) -> list[float]:
    action()
    times = []
    for _ in range(samples):
        start = time.perf_counter()
        action()
        times.append(time.perf_counter() - start)
    return times


# One press, planned and run.


def bench_press(colors: Sequence[str] = BENCH_COLORS, button: int = 0) -> dict:
    """Plan and run one press from `home` in physics: sim time, wall times and their ratio."""
    model = build_scene(colors)
    data = mujoco.MjData(model)
    mujoco.mj_resetDataKeyframe(model, data, model.key("home").id)
    mujoco.mj_forward(model, data)
    runner = Runner(model)
    start = time.perf_counter()
    reference = motion(model, data.qpos, [press(model, data.qpos, button)])
    planned = time.perf_counter()
    log = runner.run(data, reference)
    ran = time.perf_counter()
    return {
        "sim_time": reference.duration,
        "plan_wall": planned - start,
        "run_wall": ran - planned,
        "realtime_factor": reference.duration / (ran - start),
        "plunger_fraction": log.max_travel_fraction()[button],
    }
