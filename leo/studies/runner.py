"""The study runner: a study's cells on local worker processes or a Ray cluster, into SQLite.

Cells go to the workers as plain data and come back in completion order (``as_completed`` for
the local pool, ``ray.wait`` on Ray); each is written to the store as soon as it arrives, in
its own transaction, so a killed study loses no finished cell and a re-run skips them. A cell
that raises comes back as a row with its error; the study goes on. The cells are handed out in
the study's order (seed by seed), except that the last seed's go longest first: the workers
then end on short cells together instead of one running a long lesson alone.
"""

from __future__ import annotations

import multiprocessing
import os
import sys
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import dataclass

from tqdm import tqdm

from leo.errors import UsageError
from leo.studies.store import Store
from leo.studies.study import Cell, Study
from leo.studies.worker import prepare, run_cell

RAY_INSTALL = "pip install 'leo-tutelage[cluster]'"
"""How to get Ray, for the one-line error of --ray without it."""


class RunnerError(UsageError):
    """The runner cannot start: Ray missing or unreachable, or a bad worker count."""


@dataclass(frozen=True)
class RunSummary:
    """What a run did: cells run now, cells found already stored, and cells that failed."""

    ran: int
    skipped: int
    failed: int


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
              on_result: Callable[[dict], None] | None = None) -> RunSummary:
    """Run the cells of ``study`` not yet in ``store``; ``ray_address`` is a Ray cluster's
    address, ``"local"`` for a local one of ``workers`` CPUs, or None for local processes.
    ``on_result`` is called with each cell's result once it is stored."""
    workers = workers or default_workers()
    if workers < 1:
        raise RunnerError(f"--workers {workers}: at least one worker is needed")
    cells = study.cells
    done = store.done(study.name)
    todo = [cell.to_json() for cell in dispatch_order(study) if cell.key not in done]
    if ray_address is not None:
        results = ray_results(todo, ray_address, workers)
    else:
        results = local_results(todo, workers)
    shown = sys.stderr.isatty() if progress is None else progress
    failed = 0
    with tqdm(total=len(cells), initial=len(cells) - len(todo), unit="cell", desc=study.name,
              disable=not shown, dynamic_ncols=True) as bar:
        for result in results:
            store.write(result["session"], result["trials"])
            failed += result["session"]["failure"] is not None
            bar.update()
            if on_result is not None:
                on_result(result)
    return RunSummary(ran=len(todo), skipped=len(cells) - len(todo), failed=failed)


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


def local_results(specs: Sequence[dict], workers: int) -> Iterator[dict]:
    """Run cells on ``workers`` local processes (spawned, so each sets up its own
    environment); results in completion order."""
    if not specs:
        return
    context = multiprocessing.get_context("spawn")
    pool = ProcessPoolExecutor(max_workers=min(workers, len(specs)), mp_context=context,
                               initializer=prepare)
    try:
        futures = [pool.submit(run_cell, spec) for spec in specs]
        for future in as_completed(futures):
            yield future.result()
    finally:
        pool.shutdown(wait=True, cancel_futures=True)


def ray_results(specs: Sequence[dict], address: str, workers: int) -> Iterator[dict]:
    """Run cells as Ray tasks of one CPU each; results in completion order (``ray.wait``).

    ``address`` "local" starts a local cluster of ``workers`` CPUs; any other address connects
    to that cluster (never a bare ``ray.init()``, which would attach to whatever is running).
    A caller that has connected already (``ray.is_initialized()``) keeps its connection.
    """
    check_ray()
    import ray

    connected = ray.is_initialized()
    if not connected:
        _connect(ray, address, workers)
    try:
        task = ray.remote(num_cpus=1)(run_cell)
        pending = [task.remote(spec) for spec in specs]
        while pending:
            finished, pending = ray.wait(pending, num_returns=1)
            yield from ray.get(finished)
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
