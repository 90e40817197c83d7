"""A worker thread that runs jobs in the order they are given, for the video pipeline.

Rendering, caption drawing and encoding overlap with physics: the simulation hands each frame's
state to a worker and steps on (MuJoCo, numpy, Pillow and the encoder's pipe release the GIL
while they work). The queue is bounded, so a worker that falls behind holds the simulation back
instead of piling up frames; a job that fails stops the worker, and its error is raised in the
caller's thread at the next `submit` or at `close`. Background work (captions, encoding) runs
at a lower priority (Linux gives each thread its own nice value), so that it takes the CPU the
renderer leaves rather than slowing the renderer down.
"""

import os
import queue
import sys
import threading
from collections.abc import Callable

DEPTH = 16
"""Jobs a worker may hold before `submit` waits."""


class Worker:
    """One thread running submitted jobs in order.

    Args:
        name: The thread's name (shown in tracebacks and profilers).
        depth: How many jobs may wait before `submit` blocks.
        nice: How much lower than the caller the thread runs (Linux; ignored elsewhere).
    """

    def __init__(self, name: str, depth: int = DEPTH, nice: int = 0) -> None:
        self._nice = nice
        self._jobs: queue.Queue[tuple[Callable[..., object], tuple] | None] = queue.Queue(depth)
        self._error: BaseException | None = None
        self._failed = False
        self._thread = threading.Thread(target=self._run, name=name, daemon=True)
        self._thread.start()

    def submit(self, job: Callable[..., object], *args: object) -> None:
        """Run `job(*args)` after the jobs already given."""
        self._raise()
        self._jobs.put((job, args))

    def close(self) -> None:
        """Wait for every job to be done; raise the error of one that failed."""
        if self._thread.is_alive():
            self._jobs.put(None)
            self._thread.join()
        self._raise()

    def _run(self) -> None:
        if self._nice and sys.platform == "linux":
            thread = threading.get_native_id()
            os.setpriority(os.PRIO_PROCESS, thread,
                           os.getpriority(os.PRIO_PROCESS, thread) + self._nice)
        while (item := self._jobs.get()) is not None:
            if not self._failed:  # after a failure the rest are only drained
                job, args = item
                try:
                    job(*args)
                except BaseException as error:  # handed to the caller's thread
                    self._error, self._failed = error, True

    def _raise(self) -> None:
        if self._error is not None:
            error, self._error = self._error, None
            raise error
