"""The study rows of `leo bench`: a failed session stops the bench with an error naming it."""

from pathlib import Path

import pytest

from leo.studies import bench
from leo.studies.store import Store


def test_a_failed_bench_session_is_an_error_that_names_it(tmp_path: Path, monkeypatch) -> None:
    rows = [{"cell": "a", "failure": None, "wall_time_s": 1.0},
            {"cell": "b", "failure": "ControlError: the press found no cap", "wall_time_s": 0.5}]
    monkeypatch.setattr(bench, "run_study", lambda *args, **kwargs: None)
    monkeypatch.setattr(Store, "sessions", lambda self, name: rows)
    with pytest.raises(bench.BenchStudyError,
                       match=r"1 of the bench study's 2 sessions failed \(local-1 run\); "
                             r"the first: ControlError: the press found no cap"):
        bench._timed(tmp_path, "local-1", workers=1)
