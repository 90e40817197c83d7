"""The worker's side of the runner: one cell in, its rows out, both as plain data.

This module imports nothing of MuJoCo: a worker process (local or on a Ray node) sets up its
own headless environment first, whatever it inherited, and only then loads the simulation.
"""

import os

HEADLESS_GL = "egl"
"""The offscreen OpenGL back end a worker uses (sessions in a study never open a window)."""


def prepare() -> None:
    """Set up a worker process before anything loads MuJoCo."""
    os.environ["MUJOCO_GL"] = HEADLESS_GL


def run_cell(spec: dict) -> dict:
    """Run the cell ``spec`` (``Cell.to_json()``); returns ``{"session": row, "trials": rows}``,
    the session row carrying the error of a cell that raised."""
    prepare()
    from leo.studies.cell import run

    return run(spec)
