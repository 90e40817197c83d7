"""The study runner: a study's cells on local worker processes or a Ray cluster, into SQLite.

Cells go to the workers as plain data, never more than :data:`WINDOW` per CPU in flight (a
study of any size holds a bounded number of futures and results in the driver), and come back
in completion order (``wait`` for the local pool, ``ray.wait`` on Ray); each is written to the
store as soon as it arrives, in its own transaction, so a killed study loses no finished cell
and a re-run skips them. A cell that raises comes back as a row with its error; the study goes
on. On Ray, a cell whose worker or node dies is run again by Ray's task retries
(:data:`RAY_RETRIES`); one lost more often than that is not stored (a re-run runs it). The
cells are handed out in the study's order (seed by seed), except that the last seed's go
longest first: the workers then end on short cells together instead of one running a long
lesson alone.
"""

from __future__ import annotations

import itertools
import multiprocessing
import os
import sys
from collections.abc import Callable, Iterable, Iterator
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from dataclasses import dataclass

from tqdm import tqdm

from leo.errors import UsageError
from leo.studies.store import Store
from leo.studies.study import Cell, Study
from leo.studies.worker import prepare, run_cell, run_ray_cell

RAY_INSTALL = "pip install 'leo-tutelage[cluster]'"
"""How to get Ray, for the one-line error of --ray without it."""
WINDOW = 2
"""Cells in flight per CPU: one running and one queued behind it, so that no CPU waits for the
driver, and a bounded number of futures whatever the study's size."""
RAY_RETRIES = 3
"""How often Ray runs a cell again whose worker process or node died (``max_retries``)."""


class RunnerError(UsageError):
    """The runner cannot start: Ray missing or unreachable, or a bad worker count."""


@dataclass(frozen=True)
class RunSummary:
    """What a run did: cells run now, cells found already stored, cells that failed, and cells
    lost (their Ray workers died more often than Ray retries; not stored)."""

    ran: int
    skipped: int
    failed: int
    lost: int = 0


@dataclass(frozen=True)
class LostCell:
    """A cell that came back with no result: its worker or node died on every try."""

    key: str
    reason: str


def default_workers() -> int:
    """One worker per core."""
    return os.cpu_count() or 1


def check_ray() -> None:
    """Raise :class:`RunnerError` in one line if Ray is not installed."""
    try:
        import ray  # noqa: F401 (an optional dependency)
    except ImportError:
        raise RunnerError(f"--ray needs Ray, which is not installed: {RAY_INSTALL}") from None


def run_study(study: Study, store: Store, *, workers: int | None = None,
              ray_address: str | None = None, progress: bool | None = None,
              on_result: Callable[[dict], None] | None = None,
              cell: Callable[[dict], dict] | None = None) -> RunSummary:
    """Run the cells of ``study`` not yet in ``store``; ``ray_address`` is a Ray cluster's
    address, ``"local"`` for a local one of ``workers`` CPUs, or None for local processes.
    ``on_result`` is called with each cell's result once it is stored. ``cell`` runs one cell
    on a worker (default: :func:`~leo.studies.worker.run_cell` in physics, on Ray
    :func:`~leo.studies.worker.run_ray_cell`); it must be importable there."""
    workers = workers or default_workers()
    if workers < 1:
        raise RunnerError(f"--workers {workers}: at least one worker is needed")
    cells = study.cells
    done = store.done(study.name)
    todo = [each for each in dispatch_order(study) if each.key not in done]
    store.start(study.name, len(cells), study.source)
    specs = (each.to_json() for each in todo)
    if ray_address is not None:
        results = ray_results(specs, ray_address, workers, cell or run_ray_cell)
    else:
        results = local_results(specs, min(workers, len(todo)), cell or run_cell)
    shown = sys.stderr.isatty() if progress is None else progress
    failed = lost = 0
    with tqdm(total=len(cells), initial=len(cells) - len(todo), unit="cell", desc=study.name,
              disable=not shown, dynamic_ncols=True) as bar:
        for result in results:
            if isinstance(result, LostCell):
                lost += 1
                continue
            store.write(result["session"], result["trials"])
            failed += result["session"]["failure"] is not None
            bar.update()
            if on_result is not None:
                on_result(result)
    return RunSummary(ran=len(todo) - lost, skipped=len(cells) - len(todo), failed=failed,
                      lost=lost)


def dispatch_order(study: Study) -> list[Cell]:
    """The study's cells in its order, but those of the last seed longest first (by the
    lessons' :attr:`~leo.studies.study.Study.lengths`): a study stopped early still has every
    lesson under every condition for its first seeds, and no worker idles at the end while
    another runs a long lesson alone."""
    cells = study.cells
    last = cells[-1].seed if cells else None
    ending = sorted((cell for cell in cells if cell.seed == last),
                    key=lambda cell: -study.lengths.get(cell.lesson, 0))
    return [cell for cell in cells if cell.seed != last] + ending


def local_results(specs: Iterable[dict], workers: int,
                  cell: Callable[[dict], dict] = run_cell) -> Iterator[dict]:
    """Run ``cell`` on each spec on ``workers`` local processes (spawned, so each sets up its
    own environment, and tied to this process's life); results in completion order."""
    if workers < 1:
        return
    context = multiprocessing.get_context("spawn")
    pool = ProcessPoolExecutor(max_workers=workers, mp_context=context, initializer=prepare,
                               initargs=(os.getpid(),))
    specs = iter(specs)
    pending: set = set()
    try:
        while True:
            for spec in itertools.islice(specs, WINDOW * workers - len(pending)):
                pending.add(pool.submit(cell, spec))
            if not pending:
                return
            finished, pending = wait(pending, return_when=FIRST_COMPLETED)
            for future in finished:
                yield future.result()
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def ray_results(specs: Iterable[dict], address: str, workers: int,
                cell: Callable[[dict], dict] = run_ray_cell) -> Iterator[dict | LostCell]:
    """Run ``cell`` on each spec as Ray tasks of one CPU each, :data:`WINDOW` per CPU of the
    cluster in flight; results in completion order (``ray.wait``), a :class:`LostCell` for a
    cell whose tries all died with their worker or node.

    ``address`` "local" starts a local cluster of ``workers`` CPUs; any other address connects
    to that cluster (never a bare ``ray.init()``, which would attach to whatever is running).
    A caller that has connected already (``ray.is_initialized()``) keeps its connection.
    """
    check_ray()
    import ray
    from ray.exceptions import RayError, RayTaskError

    connected = ray.is_initialized()
    if not connected:
        _connect(ray, address, workers)
    try:
        task = ray.remote(num_cpus=1, max_retries=RAY_RETRIES)(cell)
        window = WINDOW * max(int(ray.cluster_resources().get("CPU", 1)), 1)
        specs = iter(specs)
        pending: dict = {}
        while True:
            for spec in itertools.islice(specs, window - len(pending)):
                pending[task.remote(spec)] = Cell.from_json(spec).key
            if not pending:
                return
            [ref], _ = ray.wait(list(pending), num_returns=1)
            key = pending.pop(ref)
            try:
                result = ray.get(ref)
            except RayTaskError:
                raise  # not a lost worker: a bug outside the cell's own error handling
            except RayError as error:
                yield LostCell(key, f"{type(error).__name__}: {str(error).splitlines()[0]}")
                continue
            yield result
    finally:
        if not connected:
            ray.shutdown()


def _connect(ray, address: str, workers: int) -> None:
    try:
        if address == "local":
            ray.init(address="local", num_cpus=workers, include_dashboard=False,
                     logging_level="warning")
        else:
            ray.init(address=address, logging_level="warning")
    except (ConnectionError, RuntimeError, ValueError) as error:
        raise RunnerError(f"--ray {address}: cannot connect to a Ray cluster there "
                          f"({str(error).splitlines()[0]})") from None
