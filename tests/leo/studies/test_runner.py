"""The study runner in physics: `quick` on local workers and on a local Ray instance gives the
same rows; a study killed halfway and re-run ends with the same rows; a failing cell is recorded
and the rest completes; the plots are written; bad arguments exit 2 before anything runs."""

import os
import signal
import sqlite3
import subprocess
import sys
import time

import numpy as np
import pytest
import ray
from PIL import Image

from leo.cli import main
from leo.studies.plots import PLOTS, summary_table
from leo.studies.runner import dispatch_order, run_study
from leo.studies.store import Store
from leo.studies.study import load_study, parse_study


@pytest.fixture(scope="module")
def ray_cluster():
    """One local Ray instance of 2 CPUs for the module's tests."""
    ray.init(address="local", num_cpus=2, include_dashboard=False, logging_level="error")
    yield
    ray.shutdown()


def test_quick_rows(quick) -> None:
    sessions, trials = quick
    by_cell = {row["cell"]: row for row in sessions}
    assert set(by_cell) == {"just-do-it|default/scripted/f0/s0|0",
                            "all-on-0|default/scripted/f0/s0|0",
                            "all-on-0|default/demonstrating/f0/s0|0"}
    assert all(row["failure"] is None and row["sim_time_s"] > 10 for row in sessions)
    demonstrated = by_cell["all-on-0|default/demonstrating/f0/s0|0"]
    assert demonstrated["mastered"] == 1 and demonstrated["task"] == "buttons-on"
    ours = [t for t in trials if t["cell"] == demonstrated["cell"]]
    assert [t["kind"] for t in ours][:2] == ["demonstration", "request"]
    assert [t["unaided"] for t in ours][-2:] == [1, 1]  # twice in a row, unaided
    assert demonstrated["turns_to_mastery"] == sum(t["turns"] for t in ours[:-2])
    assert demonstrated["turns"] == sum(t["turns"] for t in ours)
    assert by_cell["just-do-it|default/scripted/f0/s0|0"]["mastered"] is None  # no truth
    assert "just-do-it|default/scripted/f0/s0|0" not in summary_table(sessions).split("\n")[0]
    assert "100 %" in summary_table(sessions)


def test_ray_gives_the_rows_of_local_workers(quick, stored_rows, ray_cluster, tmp_path) -> None:
    store = Store(tmp_path / "ray.sqlite")
    summary = run_study(load_study("quick"), store, workers=2, ray_address="local",
                        progress=False)
    assert summary.ran == 3 and summary.failed == 0
    assert stored_rows(store, "quick") == quick


def test_a_killed_study_resumes_to_the_same_rows(quick, stored_rows, tmp_path) -> None:
    db = tmp_path / "killed.sqlite"
    command = [sys.executable, "-m", "leo.cli", "study", "quick", "--workers", "1",
               "--db", str(db), "--no-progress"]
    study = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                             start_new_session=True)
    try:
        deadline = time.monotonic() + 300
        while _stored(db) < 1 and time.monotonic() < deadline and study.poll() is None:
            time.sleep(0.2)
    finally:
        os.killpg(study.pid, signal.SIGKILL)  # the study and its worker, mid-cell
        study.wait()
    stored = _stored(db)
    assert 1 <= stored < 3
    store = Store(db)
    summary = run_study(load_study("quick"), store, workers=2, progress=False)
    assert (summary.skipped, summary.ran) == (stored, 3 - stored)
    assert stored_rows(store, "quick") == quick


def _stored(db) -> int:
    if not db.exists():
        return 0
    try:
        with sqlite3.connect(db) as connection:
            return connection.execute("SELECT COUNT(*) FROM sessions").fetchone()[0]
    except sqlite3.OperationalError:  # the schema is not written yet
        return 0


def test_a_failing_cell_is_recorded_and_the_rest_completes(ray_cluster, tmp_path) -> None:
    lesson = '[[trials]]\nbuttons = ["red:OFF", "blue:OFF"]\nsay = ["{}"]\n'
    (tmp_path / "fine.toml").write_text(lesson.format("Look at the blue button"))
    (tmp_path / "changed.toml").write_text(lesson.format("Look at the red button"))
    (tmp_path / "study.toml").write_text(
        'name = "two"\n[lessons]\nfiles = ["changed.toml", "fine.toml"]\n'
        '[conditions]\nlearner = ["default"]\nteacher = ["scripted"]\n')
    study = load_study(tmp_path / "study.toml")
    (tmp_path / "changed.toml").write_text("buttons = [")  # broken after the study was checked
    store = Store(tmp_path / "two.sqlite")
    summary = run_study(study, store, workers=2, ray_address="local", progress=False)
    assert (summary.ran, summary.failed) == (2, 1)
    failed, fine = store.sessions("two")
    assert failed["lesson"] == "changed" and failed["failure"].startswith(
        "ScenarioError: ") and "TOML syntax error" in failed["failure"]
    assert fine["lesson"] == "fine" and fine["failure"] is None and fine["trials"] == 1
    assert [t["cell"] for t in store.trials("two")] == [fine["cell"]]
    again = run_study(study, store, workers=2, ray_address="local", progress=False)
    assert (again.ran, again.skipped) == (0, 2)  # a failed cell is stored too


def test_plots_are_written_and_not_blank(quick, tmp_path) -> None:
    sessions, trials = quick
    for name, plot in PLOTS.items():
        path = plot(sessions, trials, tmp_path / name)
        image = np.asarray(Image.open(path).convert("L"), dtype=float)
        assert image.shape[0] >= 200 and image.shape[1] >= 600
        assert path.stat().st_size > 10_000 and image.std() > 10


def test_bad_arguments_exit_2_before_anything_runs(tmp_path, capsys, monkeypatch) -> None:
    db = tmp_path / "new.sqlite"
    assert main(["study", "no-such-study", "--db", str(db)]) == 2
    assert "no such file or built-in study" in capsys.readouterr().err
    bad = tmp_path / "bad.toml"
    bad.write_text('[lessons]\ngenerated = { all-on = 1 }\n[conditions]\nlearner = ["x"]\n'
                   'teacher = ["scripted"]\n')
    assert main(["study", str(bad), "--db", str(db)]) == 2
    assert f"{bad}:4: conditions.learner[0]: unknown learner 'x'" in capsys.readouterr().err
    assert main(["study", "quick", "--workers", "0", "--db", str(db)]) == 2
    assert main(["study", "quick", "--db", str(tmp_path)]) == 2
    assert "--db" in capsys.readouterr().err
    monkeypatch.setitem(sys.modules, "ray", None)  # as if Ray were not installed
    assert main(["study", "quick", "--ray", "local", "--db", str(db)]) == 2
    err = capsys.readouterr().err.strip()
    assert err == ("leo study: --ray needs Ray, which is not installed: "
                   "pip install 'leo-tutelage[cluster]'")
    assert not db.exists()


def test_the_last_seed_is_handed_out_longest_first() -> None:
    study = parse_study('seeds = 2\n[lessons]\nbuiltin = ["just-do-it"]\n'
                        'generated = { all-on = 1, two-level = 1 }\n'
                        '[conditions]\nlearner = ["default"]\nteacher = ["demonstrating"]\n')
    assert study.lengths == {lesson: length for lesson, length in zip(
        study.lessons, (5, 8, 20), strict=True)}  # utterances of the scripts
    order = dispatch_order(study)
    assert sorted(order, key=study.cells.index) == study.cells
    assert [(cell.lesson.label, cell.seed) for cell in order] == [
        ("all-on-0", 0), ("two-level-0", 0), ("two-level-0", 1), ("all-on-0", 1)]


def test_a_killed_driver_takes_its_workers_with_it(tmp_path) -> None:
    command = [sys.executable, "-m", "leo.cli", "study", "quick", "--workers", "2",
               "--db", str(tmp_path / "k.sqlite"), "--no-progress"]
    driver = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    children: list[int] = []
    try:
        deadline = time.monotonic() + 120
        while time.monotonic() < deadline and driver.poll() is None:
            children = _children(driver.pid)
            if sum("spawn_main" in _cmdline(pid) for pid in children) == 2:
                break
            time.sleep(0.1)
        kinds = sorted("tracker" if "resource_tracker" in _cmdline(pid) else "worker"
                       for pid in children)
        assert kinds == ["tracker", "worker", "worker"]
        os.kill(driver.pid, signal.SIGKILL)  # the driver alone, as `kill -9 PID` does
        driver.wait()
        deadline = time.monotonic() + 15
        while time.monotonic() < deadline and any(map(_alive, children)):
            time.sleep(0.05)
        assert not [pid for pid in children if _alive(pid)]
    finally:
        driver.kill()
        for pid in filter(_alive, children):  # a failed test leaves nothing running either
            os.kill(pid, signal.SIGKILL)


def _children(parent: int) -> list[int]:
    """The pids whose parent is ``parent`` (from /proc)."""
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit() and _stat(int(entry))[1:2] == [str(parent)]:
            found.append(int(entry))
    return found


def _stat(pid: int) -> list[str]:
    """State, parent pid, ... of ``pid`` (/proc/PID/stat after the name), or []."""
    try:
        return open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()
    except OSError:
        return []


def _alive(pid: int) -> bool:
    return _stat(pid)[:1] not in ([], ["Z"], ["X"])  # a zombie has exited


def _cmdline(pid: int) -> str:
    try:
        return open(f"/proc/{pid}/cmdline", "rb").read().replace(b"\0", b" ").decode()
    except OSError:
        return ""
