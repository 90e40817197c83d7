"""The study runner's rows of `leo bench`: sessions per second on two local workers against one,
on Ray with two workers against the local pool of two, and the runner's own cost per session.

Each figure is a ratio of two runs of one study measured in the same `leo bench`: a small study
shaped like a real one, 24 sessions of lessons from short to long (a scripted built-in, four
generated families taught by the demonstrating teacher, a two-level lesson about three times
as long as the others), 3 seeds. Worker start-up is part of every run; a Ray instance is
started before its run is timed, as a cluster would be running already. Two workers can only
be faster than one on idle cores: the row shows the machine's load average.
"""

from __future__ import annotations

import os
import tempfile
import time
from pathlib import Path

from leo.errors import LeoError
from leo.studies.runner import run_study
from leo.studies.store import Store
from leo.studies.study import parse_study

BENCH_STUDY = """\
name = "bench"
seeds = 3
[lessons]
builtin = ["just-do-it"]
generated = { all-on = 1, color-on = 2, label-on = 1, just-do-it = 2, two-level = 1 }
[[conditions]]
lessons = ["builtin"]
learner = ["default"]
teacher = ["scripted"]
[[conditions]]
lessons = ["generated"]
learner = ["default"]
questions = [true]
teacher = ["demonstrating"]
"""


class BenchStudyError(LeoError):
    """A session of the bench study failed, so its rows would time something else."""


def _timed(folder: Path, name: str, workers: int, ray_address: str | None = None) -> dict:
    """One run of the bench study: wall time, sessions per second, and the arrival times."""
    study = parse_study(BENCH_STUDY, "bench.toml")
    store = Store(folder / f"{name}.sqlite")
    arrivals: list[tuple[float, float]] = []
    start = time.perf_counter()
    run_study(study, store, workers=workers, ray_address=ray_address, progress=False,
              on_result=lambda result: arrivals.append(
                  (time.perf_counter(), result["session"]["wall_time_s"])))
    wall = time.perf_counter() - start
    sessions = store.sessions(study.name)
    store.close()
    failures = [row["failure"] for row in sessions if row["failure"]]
    if failures:
        raise BenchStudyError(f"{len(failures)} of the bench study's {len(sessions)} sessions "
                              f"failed ({name} run); the first: {failures[0]}")
    return {"wall": wall, "rate": len(sessions) / wall, "arrivals": arrivals,
            "cells": {row["cell"]: row["wall_time_s"] for row in sessions}}


def _overhead(run: dict) -> float:
    """The runner's share of a session on one worker: the time between the first result and
    the last beyond the cells' own times (dispatch, transfer, storing), over the mean cell."""
    arrivals = run["arrivals"]
    cells = list(run["cells"].values())
    between = arrivals[-1][0] - arrivals[0][0] - sum(wall for _, wall in arrivals[1:])
    return max(0.0, between / (len(arrivals) - 1)) / (sum(cells) / len(cells))


def study_rows() -> list[dict]:
    """The rows (as :class:`leo.bench.Row` fields)."""
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        one = _timed(folder, "one", 1)
        two = _timed(folder, "two", 2)
        import ray  # an optional dependency (the cluster extra; the test extra has it)

        ray.init(address="local", num_cpus=2, include_dashboard=False, logging_level="error")
        try:
            on_ray = _timed(folder, "ray", 2, ray_address="local")
        finally:
            ray.shutdown()
    load = f"load {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores"
    speedup = two["rate"] / one["rate"]
    versus = on_ray["rate"] / two["rate"]
    session = sum(one["cells"].values()) / len(one["cells"])
    overhead = _overhead(one)
    return [
        {"name": "study runner, 2 local workers, sessions/s", "median": two["rate"],
         "p95": two["rate"], "unit": "1/s", "goal": f"at least 1.7x ({load})",
         "met": speedup >= 1.7,
         "reference": "1 local worker (sessions/s)", "reference_value": one["rate"],
         "ratio": speedup},
        {"name": "study runner, Ray 2 workers, sessions/s", "median": on_ray["rate"],
         "p95": on_ray["rate"], "unit": "1/s", "goal": "at least 0.85x", "met": versus >= 0.85,
         "reference": "local pool of 2 workers (sessions/s)", "reference_value": two["rate"],
         "ratio": versus},
        {"name": "study runner overhead per session, 1 worker", "median": 1e3 * overhead * session,
         "p95": 1e3 * overhead * session, "unit": "ms", "goal": "under 5 % of a session",
         "met": overhead < 0.05, "reference": "a session on 1 worker (ms)",
         "reference_value": 1e3 * session, "ratio": overhead},
    ]
