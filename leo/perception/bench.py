"""`leo bench`'s rows for Leo's eyes: a session with vision against the same with state.

Both sessions run in turn, ``repeats`` times, in the same run, and the medians are compared:
the cost of seeing is the eye frames Leo takes when it looks (320x240 colour and depth, one
render pass each, segmented on the CPU) and the gazes it makes to take them.
"""

from __future__ import annotations

import numpy as np

from leo.interaction.session import Session
from leo.perception.camera import SIZE
from leo.scenarios.format import load_scenario

GOAL = 0.5
"""The least share of the ``state`` session's speed the ``vision`` one must keep."""


def vision_rows(scenario_name: str, repeats: int = 3) -> list[dict]:
    """Rows (as ``leo.bench.Row`` keywords): the vision session's sim / wall beside the state
    session's, and its frames."""
    scenario = load_scenario(scenario_name)
    state, vision, frames, seconds = [], [], [], []  # sim / wall of each; vision's frames
    for _ in range(repeats):
        for mode, speeds in (("state", state), ("vision", vision)):
            report = Session(scenario, perception=mode).run()
            speeds.append(report["sim_time_s"] / report["wall_time_s"])
            if mode == "vision":
                count = sum(t["vision"]["frames"] for t in report["trials"])
                frames.append(count)
                seconds.append(report["sim_time_s"])
    fast, seen = float(np.median(state)), float(np.median(vision))
    shown = f"{SIZE[0]}x{SIZE[1]}"
    rate = float(np.median(frames)) / float(np.median(seconds))
    return [
        {"name": f"{scenario.name} headless with vision ({shown}), sim / wall",
         "median": seen, "p95": min(vision), "unit": "x",
         "goal": f"at least {GOAL:g}x state", "met": seen / fast >= GOAL,
         "reference": "the same session with state perception (x)", "reference_value": fast,
         "ratio": seen / fast},
        {"name": f"{scenario.name} with vision: eye frames ({shown}) per second of sim",
         "median": rate, "p95": rate, "unit": "1/s"},
    ]
