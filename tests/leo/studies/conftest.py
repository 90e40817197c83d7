"""What the runner tests share: `quick` run once on two local worker processes, and its rows
without the columns that differ from run to run."""

import socket

import pytest

from leo.studies.runner import run_study
from leo.studies.store import Store
from leo.studies.study import load_study

RUN_DEPENDENT = ("wall_time_s", "node", "stored_at")
"""The only columns that may differ between two runs of one cell: its time and where it ran."""


def rows(store: Store, study: str) -> tuple[list[dict], list[dict]]:
    """A study's session rows without :data:`RUN_DEPENDENT`, and its trial rows."""
    sessions = [{k: v for k, v in row.items() if k not in RUN_DEPENDENT}
                for row in store.sessions(study)]
    return sessions, store.trials(study)


@pytest.fixture(scope="session")
def stored_rows():
    """:func:`rows`, for the test modules (conftest is not imported by name)."""
    return rows


@pytest.fixture(scope="session")
def quick(tmp_path_factory) -> tuple[list[dict], list[dict]]:
    """`quick` run once on two local worker processes: its session and trial rows."""
    store = Store(tmp_path_factory.mktemp("local") / "quick.sqlite")
    summary = run_study(load_study("quick"), store, workers=2, progress=False)
    assert (summary.ran, summary.skipped, summary.failed, summary.lost) == (3, 0, 0, 0)
    assert {row["node"] for row in store.sessions("quick")} == {socket.gethostname()}
    return rows(store, "quick")
