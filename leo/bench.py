"""`leo bench`: the performance table, medians and p95 over repeated samples.

Each row names what is timed, its median and 95th percentile, and the goal it is held to
(from the issues): the IK per control tick against stock mink on all 65 joints, trajectory
planning, the tracker tick against an mj_step, a press and the Fig. 2 session against real
time, the learner's expansion at scale, and offscreen rendering.
"""

import tempfile
import time
import warnings
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from control import gestures, ik, runner
from learning.bench import expansion_benchmark
from leo.interaction.session import Session
from leo.scenarios.format import ButtonSpec, load_scenario
from leo.sim.render import FrameRenderer
from leo.sim.video import VideoRecorder
from leo.sim.world import World


@dataclass(frozen=True)
class Row:
    """One line of the table: what, median and p95 (in ``unit``), and the goal held to."""

    name: str
    median: float
    p95: float
    unit: str
    goal: str = ""
    met: bool | None = None


def _stats(samples: list[float], scale: float) -> tuple[float, float]:
    values = np.asarray(samples) * scale
    return float(np.median(values)), float(np.percentile(values, 95))


def _timing(name: str, samples: list[float], goal: str = "", met: bool | None = None) -> Row:
    median, p95 = _stats(samples, 1e6)
    return Row(name, median, p95, "µs", goal, met)


def ik_rows(samples: int = 800) -> list[Row]:
    """IK per tick with each solver: the reduced model against stock mink on all 65 joints."""
    rows = []
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # osqp: qpsolvers' dense-to-sparse notices
        for solver in ik.SOLVERS:
            reduced = ik.bench_ik(solver, samples)
            stock = ik.bench_ik_stock(solver, samples)
            ratio = float(np.median(stock) / np.median(reduced))
            if solver == ik.DEFAULT_SOLVER:
                rows.append(_timing(f"IK tick, press tasks, {solver} (default)", reduced,
                                    f"{ratio:.1f}x faster than stock (goal 2x)", ratio >= 2.0))
            else:
                rows.append(_timing(f"IK tick, press tasks, {solver}", reduced,
                                    f"{ratio:.1f}x faster than stock"))
            rows.append(_timing(f"IK tick, stock mink all 65 joints, {solver}", stock))
    return rows


def control_rows() -> list[Row]:
    """Trajectory planning, tracker tick against mj_step, and a press against real time."""
    tick = runner.bench_tracker_tick()
    step = runner.bench_mj_step()
    cheaper = float(np.median(tick)) < float(np.median(step))
    press = [gestures.bench_press() for _ in range(3)]
    factors = [p["realtime_factor"] for p in press]
    return [
        _timing("trajectory plan, full body, 3 waypoints", runner.bench_trajectory_planning()),
        _timing("tracking controller tick", tick, "cheaper than mj_step", cheaper),
        _timing("mj_step, 3-button scene", step),
        Row("press gesture, sim time / wall time", float(np.median(factors)), min(factors),
            "x", "at least 10x", min(factors) >= 10.0),
    ]


def learner_rows() -> list[Row]:
    """Expansion plus choice for a common goal belief of k features over 10 examples."""
    rows = []
    for k in (4, 8, 12):
        samples = [expansion_benchmark(k, repeats=1) for _ in range(5)]
        median, p95 = _stats(samples, 1e3)
        goal, met = ("median under 50 ms", median < 50.0) if k == 12 else ("", None)
        rows.append(Row(f"learner expansion + choice, k={k} (2^{k} hypotheses)", median, p95,
                        "ms", goal, met))
    return rows


def render_rows(frames: int = 120) -> list[Row]:
    """Offscreen rendering of the front camera at 640x480 (captions excluded)."""
    world = World((ButtonSpec("red", "OFF"), ButtonSpec("green", "ON"), ButtonSpec("blue", "OFF")))
    renderer = FrameRenderer(world.model, "front", (640, 480))
    renderer.render(world.data)
    samples = []
    for _ in range(frames):
        start = time.perf_counter()
        renderer.render(world.data)
        samples.append(time.perf_counter() - start)
    renderer.close()
    fps = 1.0 / float(np.median(samples))
    return [Row("render 640x480, frames per second", fps, 1.0 / np.percentile(samples, 95),
                "fps", "at least 40", fps >= 40.0)]


def session_rows() -> list[Row]:
    """The Fig. 2 session headless and with video, against real time."""
    scenario = load_scenario("fig2-buttons-on")
    headless = Session(scenario).run()
    with tempfile.TemporaryDirectory() as tmp:
        video = VideoRecorder(Path(tmp) / "fig2.mp4", "front", (640, 480), 30, progress=False)
        try:
            filmed = Session(scenario, video=video).run()
        finally:
            video.close()
    return [
        Row("Fig. 2 session headless, sim / wall", headless["real_time_factor"],
            headless["real_time_factor"], "x", "at least 10x", headless["real_time_factor"] >= 10),
        Row("Fig. 2 session with video 640x480@30, sim / wall", filmed["real_time_factor"],
            filmed["real_time_factor"], "x", "at least 2x", filmed["real_time_factor"] >= 2),
    ]


SECTIONS: tuple[Callable[[], list[Row]], ...] = (
    ik_rows, control_rows, learner_rows, render_rows, session_rows,
)


def run() -> list[Row]:
    """Every row of the table."""
    return [row for section in SECTIONS for row in section()]


def format_table(rows: list[Row]) -> str:
    """The table as text, one row per line."""
    lines = [f"{'what':<52} {'median':>10} {'p95':>10}  {'unit':<4}  goal (p95: the slowest 5 %)"]
    for row in rows:
        mark = "" if row.met is None else (" ok" if row.met else " MISSED")
        lines.append(f"{row.name:<52} {row.median:>10.2f} {row.p95:>10.2f}  {row.unit:<4}  "
                     f"{row.goal}{mark}")
    return "\n".join(lines)


def to_json(rows: list[Row]) -> dict:
    """The table as a JSON-able document."""
    return {"rows": [asdict(row) for row in rows]}
