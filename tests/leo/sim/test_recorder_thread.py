"""The video's worker threads: jobs in order, errors in the caller, background priority."""

import os
import threading

import pytest

from leo.sim.recorder_thread import Worker


def test_jobs_run_in_the_order_given() -> None:
    done: list[int] = []
    worker = Worker("test", depth=2)
    for i in range(10):
        worker.submit(done.append, i)
    worker.close()
    assert done == list(range(10))


def test_a_failed_job_is_raised_in_the_caller_and_the_rest_are_dropped() -> None:
    done: list[int] = []
    worker = Worker("test")
    worker.submit(lambda: 1 / 0)
    worker.submit(done.append, 1)
    with pytest.raises(ZeroDivisionError):
        worker.close()
    assert done == []


def test_a_background_worker_runs_below_the_callers_priority() -> None:
    seen: list[int] = []
    worker = Worker("test", nice=7)
    worker.submit(lambda: seen.append(os.getpriority(os.PRIO_PROCESS, threading.get_native_id())))
    worker.close()
    assert seen == [min(19, os.getpriority(os.PRIO_PROCESS, threading.get_native_id()) + 7)]
