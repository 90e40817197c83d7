"""`leo bench`: the performance table, each figure beside the reference it is held to.

Every figure is measured in the same run as its reference, so the ratio says how near the
machine's own limit (or a peer) the project gets, whatever else the machine is doing: the
teaching loop against bare physics on the same scenes, the filmed session against the
renderer's frame rate, the IK against mink's own `DofFreezingTask` and stock mink on the same
tasks, the IK set-up against the session's time, the tracking tick against an mj_step, and the
CLI against a bare interpreter start. Medians and 95th percentiles over repeated samples.
"""

import subprocess
import sys
import tempfile
import time
import warnings
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from dataclasses import asdict, dataclass
from pathlib import Path

import mujoco
import numpy as np

from control import bench, ik
from learning.bench import expansion_benchmark, learner_benchmark
from leo.interaction.session import Session
from leo.perception.bench import vision_rows
from leo.scenarios.format import load_scenario
from leo.scenarios.scenario import Scenario
from leo.sim.render import FrameRenderer
from leo.sim.video import VideoRecorder
from leo.sim.world import World
from leo.speech.bench import speed_rows as speech_rows
from leo.studies.bench import study_rows
from leo.vocabulary.buttons import ButtonSpec

SESSION_SCENARIO = "fig2-buttons-on"
"""The session the loop figures are taken on (the paper's Fig. 2)."""
SESSION_REPEATS = 3
"""Headless sessions (each beside its bare physics) whose medians the loop figures are."""
QUICK_SCENARIO = "just-do-it"
"""A short session for `--quick`."""
VIDEO_SIZE = (640, 480)
VIDEO_FPS = 30
VIDEO_CAMERA = "front"
QUICK_VIDEO = ((160, 120), 10)
"""Video size and rate for `--quick`."""


@dataclass(frozen=True)
class Row:
    """One line of the table: what, median and p95 (in ``unit``), the goal held to, and, for a
    figure held to a reference, the reference measured in the same run and the ratio."""

    name: str
    median: float
    p95: float
    unit: str
    goal: str = ""
    met: bool | None = None
    reference: str = ""
    reference_value: float | None = None
    ratio: float | None = None


def _stats(samples: list[float], scale: float) -> tuple[float, float]:
    values = np.asarray(samples) * scale
    return float(np.median(values)), float(np.percentile(values, 95))


def _timing(name: str, samples: list[float], goal: str = "", met: bool | None = None) -> Row:
    median, p95 = _stats(samples, 1e6)
    return Row(name, median, p95, "µs", goal, met)


def _faster(name: str, samples: list[float], reference: str, peer: list[float],
            goal: float | None = None) -> Row:
    """A timing held to a peer's: the ratio is how many times faster it is."""
    median, p95 = _stats(samples, 1e6)
    ratio = float(np.median(peer) / np.median(samples))
    return Row(name, median, p95, "µs", f"at least {goal:g}x" if goal else "",
               None if goal is None else ratio >= goal, reference,
               float(np.median(peer)) * 1e6, ratio)


def ik_rows(samples: int = 800) -> list[Row]:
    """IK per tick with each solver: the reduced model against mink's DofFreezingTask on the
    full model and against stock mink on all 65 joints (same tasks, solver and tolerances)."""
    rows = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # osqp: qpsolvers' dense-to-sparse notices
        for solver in ik.SOLVERS:
            ticks = bench.bench_ik(solver, samples)
            reduced, frozen, stock = (ticks[mode] for mode in bench.BENCH_MODES)
            default = solver == ik.DEFAULT_SOLVER
            label = f"{solver} (default)" if default else solver
            rows.append(_faster(f"IK tick, press tasks, {label}", reduced,
                                "mink DofFreezingTask (µs)", frozen, 2.0 if default else None))
            rows.append(_faster(f"IK tick, press tasks, {label}", reduced,
                                "stock mink, 65 joints (µs)", stock, 3.0 if default else None))
    return rows


def control_rows(samples: int = 3000, presses: int = 3) -> list[Row]:
    """Trajectory planning, the tracking tick against an mj_step, a press against real time."""
    step = bench.bench_mj_step(samples)
    press = [bench.bench_press() for _ in range(presses)]
    factors = [p["realtime_factor"] for p in press]
    rows = [_timing("trajectory plan, full body, 3 waypoints", bench.bench_trajectory_planning())]
    for name, tick in (("tracking tick, planned run", bench.bench_planned_tick(samples)),
                       ("tracking tick, exact law (Pinocchio rnea)",
                        bench.bench_tracker_tick(samples))):
        median, p95 = _stats(tick, 1e6)
        share = float(np.median(tick) / np.median(step))
        rows.append(Row(name, median, p95, "µs", "", None, "mj_step, 3-button scene (µs)",
                        float(np.median(step)) * 1e6, share))
    median, p95 = _stats(bench.bench_servo_step(), 1e6)
    rows.append(Row("servo run per step (commands planned, steps in C)", median, p95, "µs", "",
                    None, "mj_step, 3-button scene (µs)", float(np.median(step)) * 1e6,
                    median / (float(np.median(step)) * 1e6)))
    rows.append(Row("press gesture, sim time / wall time", float(np.median(factors)),
                    min(factors), "x", "at least 10x", min(factors) >= 10.0))
    return rows


def learner_rows() -> list[Row]:
    """Expansion plus choice for a common goal belief of k features over 10 examples (paper),
    and the default learner's best hypothesis, confidence and question choice."""
    rows = []
    for k in (4, 8, 12):
        samples = [expansion_benchmark(k, repeats=1) for _ in range(5)]
        median, p95 = _stats(samples, 1e3)
        goal, met = ("median under 50 ms", median < 50.0) if k == 12 else ("", None)
        rows.append(Row(f"learner expansion + choice, k={k} (2^{k} hypotheses)", median, p95,
                        "ms", goal, met))
    for k, limit in ((12, 5.0), (16, 50.0)):
        samples = [learner_benchmark(k, repeats=1) for _ in range(5)]
        median, p95 = _stats(samples, 1e3)
        rows.append(Row(f"default learner best + confidence + question, k={k}", median, p95,
                        "ms", f"median under {limit:g} ms", median < limit))
    return rows


def render_fps(frames: int = 120, size: tuple[int, int] = VIDEO_SIZE) -> list[float]:
    """Seconds per offscreen frame of the video's camera (captions excluded)."""
    world = World((ButtonSpec("red", "OFF"), ButtonSpec("green", "ON"), ButtonSpec("blue", "OFF")))
    renderer = FrameRenderer(world.model, VIDEO_CAMERA, size)
    renderer.render(world.data)
    samples = []
    for _ in range(frames):
        start = time.perf_counter()
        renderer.render(world.data)
        samples.append(time.perf_counter() - start)
    renderer.close()
    return samples


def bare_physics(scenario: Scenario, report: dict) -> float:
    """Wall seconds to step each trial's scene with zero control for the trial's sim time."""
    starts = [e["time"] for e in report["transcript"] if e["kind"] == "trial"]
    ends = [*starts[1:], report["sim_time_s"]]
    wall = 0.0
    for trial, start, end in zip(scenario.trials, starts, ends, strict=True):
        world = World(trial.buttons)
        steps = round((end - start) / world.model.opt.timestep)
        begin = time.perf_counter()
        mujoco.mj_step(world.model, world.data, nstep=steps)
        wall += time.perf_counter() - begin
    return wall


@contextmanager
def _ik_setup_clock() -> Iterator[list[float]]:
    """The wall times spent building IK solvers (reduced model and mink set-up), from the IK's
    timing hook (`IK.setup_listeners`)."""
    spent: list[float] = []
    listener = spent.append
    ik.IK.setup_listeners.append(listener)
    try:
        yield spent
    finally:
        ik.IK.setup_listeners.remove(listener)


@dataclass(frozen=True)
class Film:
    """A filmed session beside the renderer alone."""

    rtf: float
    """Sim time over wall time, until the video is closed."""
    limit: float
    """The renderer's limit: render fps / video fps, the renderer alone."""
    busy: float
    """Share of the film's wall time the render thread spent rendering."""
    frame_s: float
    """Wall seconds a frame took to render during the film."""
    alone_s: float
    """Wall seconds a frame takes to render alone (median)."""


def _film(scenario: Scenario, size: tuple[int, int], fps: int, frames: int) -> Film:
    """The session filmed and the renderer alone beside it (`frames` timed, half before and
    half after the film)."""
    renders = render_fps(frames // 2, size)
    with tempfile.TemporaryDirectory() as tmp:
        video = VideoRecorder(Path(tmp) / "session.mp4", VIDEO_CAMERA, size, fps,
                              progress=False)
        start = time.perf_counter()
        try:
            filmed = Session(scenario, video=video).run()
        finally:
            video.close()  # the last frames are still being rendered and encoded
        wall = time.perf_counter() - start
    renders += render_fps(frames // 2, size)
    alone = float(np.median(renders))
    return Film(filmed["sim_time_s"] / wall, 1.0 / alone / fps, video.render_seconds / wall,
                video.render_seconds / (video.frames - video.title_frames), alone)


def session_rows(
    scenario_name: str = SESSION_SCENARIO, size: tuple[int, int] = VIDEO_SIZE,
    fps: int = VIDEO_FPS, frames: int = 400, repeats: int = SESSION_REPEATS,
) -> list[Row]:
    """The session headless against bare physics, its IK set-up against its time, and the
    session filmed against the renderer's limit (render fps / video fps). Each figure and its
    reference are taken in turn, `repeats` times (the renderer before and after each film), and
    the medians compared (for the film, the median of each film against its own renderer):
    this machine's speed drifts by a third within minutes."""
    scenario = load_scenario(scenario_name)
    ik.mink.Configuration  # noqa: B018 (the IK's lazy import, paid once per process, not here)
    loops, bares, first = [], [], None
    for _ in range(repeats):
        with _ik_setup_clock() as setup:
            headless = Session(scenario).run()
        sim, wall = headless["sim_time_s"], headless["wall_time_s"]
        loops.append(sim / wall)
        bares.append(sim / bare_physics(scenario, headless))
        if first is None:  # it builds the IK's reduced models; later sessions reuse them
            first = (100.0 * sum(setup) / wall, wall, len(setup))
    films = [_film(scenario, size, fps, frames) for _ in range(repeats)]
    loop, bare_rtf = float(np.median(loops)), float(np.median(bares))
    share, first_wall, first_setups = first
    film, limit, busy = (float(np.median([f.rtf for f in films])),
                         float(np.median([f.limit for f in films])),
                         float(np.median([f.busy for f in films])))
    paired = float(np.median([f.rtf / f.limit for f in films]))
    frame_ms = 1e3 * float(np.median([f.frame_s for f in films]))
    alone_ms = 1e3 * float(np.median([f.alone_s for f in films]))
    shown = f"{size[0]}x{size[1]}@{fps}"
    return [
        Row(f"{scenario.name} headless, sim / wall", loop, min(loops), "x",
            "at least 0.7x bare", loop / bare_rtf >= 0.7,
            "bare mj_step, same scenes, zero control (x)", bare_rtf, loop / bare_rtf),
        Row(f"{scenario.name} IK set-up, share of the first session", share, share, "%",
            "under 2 %", share < 2.0, f"session wall time (s), {first_setups} IK set-ups",
            first_wall, share / 100.0),
        Row(f"{scenario.name} with video {shown}, sim / wall", film, min(f.rtf for f in films),
            "x", "at least 0.9x the renderer", paired >= 0.9,
            f"renderer's limit, render fps / {fps} (x)", limit, paired),
        Row(f"{scenario.name} with video: render thread busy", 100.0 * busy,
            100.0 * min(f.busy for f in films), "%"),
        Row(f"{scenario.name} with video: a frame's render", frame_ms,
            1e3 * max(f.frame_s for f in films), "ms", reference="the renderer alone (ms)",
            reference_value=alone_ms, ratio=alone_ms / frame_ms),
    ]


CLI_COMMANDS: dict[str, tuple[str, ...]] = {
    "leo --help": ("--help",),
    "leo scenarios": ("scenarios",),
    "leo teach with a bad argument": ("teach", "--fps", "0"),
}
"""Commands that must answer at once, and their arguments."""
CLI_GOAL = 0.3
"""Seconds those commands may take."""
FIRST_LINE_GOAL = 1.0
"""Seconds until `leo teach` prints its first transcript line."""


def _wall(argv: list[str]) -> float:
    start = time.perf_counter()
    subprocess.run(argv, capture_output=True, check=False)
    return time.perf_counter() - start


def _first_line(argv: list[str]) -> float:
    start = time.perf_counter()
    with subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL) as process:
        assert process.stdout is not None
        process.stdout.readline()
        elapsed = time.perf_counter() - start
        process.kill()
    return elapsed


def cli_rows(samples: int = 5) -> list[Row]:
    """Start-up of the `leo` command against a bare interpreter start (`python -c pass`)."""
    leo = [sys.executable, "-m", "leo.cli"]
    bare = [_wall([sys.executable, "-c", "pass"]) for _ in range(samples)]
    reference = float(np.median(bare))
    rows = []
    timed = {name: [_wall([*leo, *args]) for _ in range(samples)]
             for name, args in CLI_COMMANDS.items()}
    timed["leo teach, first transcript line"] = [_first_line([*leo, "teach"])
                                                 for _ in range(samples)]
    for name, times in timed.items():
        goal = FIRST_LINE_GOAL if name.startswith("leo teach,") else CLI_GOAL
        median, p95 = _stats(times, 1.0)
        rows.append(Row(name, median, p95, "s", f"under {goal:g} s", median < goal,
                        "python -c pass (s)", reference, median / reference))
    return rows


SECTIONS: tuple[Callable[[], list[Row]], ...] = (
    ik_rows, control_rows, learner_rows, session_rows,
    lambda: [Row(**row) for row in vision_rows(SESSION_SCENARIO)], cli_rows,
    lambda: [Row(**row) for row in study_rows()],
    lambda: [Row(**row) for row in speech_rows()],
)


def run(quick: bool = False) -> list[Row]:
    """Every row of the table; `quick`: few samples and a short session (for tests)."""
    if not quick:
        return [row for section in SECTIONS for row in section()]
    size, fps = QUICK_VIDEO
    return [*ik_rows(30), *control_rows(100, presses=1),
            *session_rows(QUICK_SCENARIO, size, fps, 10, repeats=1),
            *(Row(**row) for row in vision_rows(QUICK_SCENARIO, repeats=1)), *cli_rows(1)]


def format_table(rows: list[Row]) -> str:
    """The table as text, one row per line; a ratio is shown beside its reference."""
    lines = [f"{'what':<52} {'median':>9} {'p95':>9}  {'unit':<4}  {'reference':<46} "
             f"{'value':>9} {'ratio':>7}  goal (p95: the slowest 5 %)"]
    for row in rows:
        mark = "" if row.met is None else (" ok" if row.met else " MISSED")
        value = "" if row.reference_value is None else f"{row.reference_value:.2f}"
        ratio = "" if row.ratio is None else f"{row.ratio:.2f}"
        lines.append(f"{row.name:<52} {row.median:>9.2f} {row.p95:>9.2f}  {row.unit:<4}  "
                     f"{row.reference:<46} {value:>9} {ratio:>7}  {row.goal}{mark}")
    return "\n".join(lines)


def to_json(rows: list[Row]) -> dict:
    """The table as a JSON-able document."""
    return {"rows": [asdict(row) for row in rows]}
