"""The worker's side of the runner: one cell in, its rows out, both as plain data.

This module imports nothing of MuJoCo: a worker process (local or on a Ray node) sets up its
own headless environment first, whatever it inherited, and only then loads the simulation. A
local worker also ties its life to the driver's, so that a driver killed with SIGKILL (which it
cannot catch) takes its workers with it instead of leaving them running.
"""

import ctypes
import os
import signal
import socket
import sys
import threading
import time

HEADLESS_GL = "egl"
"""The offscreen OpenGL back end a worker uses (sessions in a study never open a window)."""
PR_SET_PDEATHSIG = 1
"""Linux's prctl option: the signal a process gets when its parent dies (prctl(2))."""
WATCH_PERIOD_S = 0.5
"""How often a worker checks for its parent where there is no PR_SET_PDEATHSIG."""


def prepare(parent: int | None = None) -> None:
    """Set up a worker process before anything loads MuJoCo; with ``parent`` (the driver's
    pid), have the worker die when the driver does."""
    os.environ["MUJOCO_GL"] = HEADLESS_GL
    if parent is not None:
        die_with(parent)


def die_with(parent: int) -> None:
    """End this process when ``parent`` exits: SIGKILL from the kernel on Linux
    (PR_SET_PDEATHSIG), else a thread that watches the parent pid."""
    if sys.platform.startswith("linux"):
        libc = ctypes.CDLL(None, use_errno=True)
        if libc.prctl(PR_SET_PDEATHSIG, signal.SIGKILL, 0, 0, 0) != 0:
            raise OSError(ctypes.get_errno(), "prctl(PR_SET_PDEATHSIG) failed")
    else:
        threading.Thread(target=_watch, args=(parent,), daemon=True).start()
    if os.getppid() != parent:  # the driver died before the signal was armed
        os._exit(1)


def _watch(parent: int) -> None:
    while os.getppid() == parent:
        time.sleep(WATCH_PERIOD_S)
    os._exit(1)


def run_cell(spec: dict) -> dict:
    """Run the cell ``spec`` (``Cell.to_json()``); returns ``{"session": row, "trials": rows}``,
    the session row carrying the error of a cell that raised and the host that ran it."""
    prepare()
    from leo.studies.cell import run

    result = run(spec)
    result["session"]["node"] = socket.gethostname()
    return result


def run_ray_cell(spec: dict) -> dict:
    """:func:`run_cell` as a Ray task: the row's node is the Ray node's ip and id."""
    import ray

    result = run_cell(spec)
    node = ray.get_runtime_context().get_node_id()
    result["session"]["node"] = f"{ray.util.get_node_ip_address()}/{node}"
    return result
