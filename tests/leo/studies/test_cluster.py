"""Studies on a real Ray cluster of two nodes on this machine (a head and a second node joined
to it, as Ray's own tests build one): `quick` through the CLI gives the rows of local workers
and runs on both nodes; a node whose raylet is killed mid-study loses no cell and stores none
twice; thousands of cells go out in bounded chunks with the driver's memory flat."""

import os
import shutil
import signal
import subprocess
import sys
import tempfile
import threading
import time
from collections import Counter
from pathlib import Path

import pytest
import ray
from ray import cloudpickle
from ray.cluster_utils import Cluster

from leo.studies import runner
from leo.studies.runner import WINDOW, run_study
from leo.studies.store import Store
from leo.studies.study import Cell, parse_study

NODE_START_S = 60
"""How long a node may take to join (Cluster's own wait), on a busy machine."""


@pytest.fixture(scope="module")
def two_nodes():
    """A head of 1 CPU and a second node of 1 CPU, in a temp dir of their own (nothing of
    another cluster on this machine is touched); yields the cluster and the second node, and
    always ends every process the two nodes started."""
    folder = Path(tempfile.mkdtemp(prefix="leo-ray-"))  # short: Ray's socket paths are bounded
    (folder / "ray").mkdir()
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("RAY_TMPDIR", str(folder))  # Ray's address file, in our folder
        patch.setenv("RAY_worker_niceness", "0")  # not behind other work on a shared machine
        cluster = Cluster()
        try:
            cluster.add_node(num_cpus=1, temp_dir=str(folder), include_dashboard=False)
            second = cluster.add_node(num_cpus=1)
            cluster.wait_for_nodes(NODE_START_S)
            yield cluster, second
        finally:
            if ray.is_initialized():
                ray.shutdown()
            nodes = [node for node in (cluster.head_node, *cluster.worker_nodes) if node]
            cluster.shutdown()
            for node in nodes:
                _kill(node)
            shutil.rmtree(folder, ignore_errors=True)


def _kill(node) -> None:
    """SIGKILL whatever of a node's processes still runs (shutdown can leave one on failure)."""
    for infos in node.all_processes.values():
        for info in infos:
            if info.process.poll() is None:
                info.process.kill()


def node_ids(cluster: Cluster) -> tuple[str, str]:
    head, second = cluster.head_node, next(iter(cluster.worker_nodes))
    return head.node_id, second.node_id


def test_quick_on_two_nodes_gives_the_rows_of_local_workers(two_nodes, quick, stored_rows,
                                                           tmp_path) -> None:
    cluster, _ = two_nodes
    db = tmp_path / "quick.sqlite"
    done = subprocess.run(
        [sys.executable, "-m", "leo.cli", "study", "quick", "--ray", cluster.address,
         "--db", str(db), "--no-progress"], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    assert "ran 3 cells, 0 already stored, 0 failed" in done.stdout
    store = Store(db)
    assert stored_rows(store, "quick") == quick
    nodes = Counter(row["node"].split("/")[1] for row in store.sessions("quick"))
    assert set(nodes) == set(node_ids(cluster))  # both nodes ran cells
    assert sorted(nodes.values()) == [1, 2]


def trivial_cell(spec: dict) -> dict:
    """A cell's rows without the physics: what the driver holds per cell, in a test of the
    driver alone (a session row and six trial rows, as a long lesson has)."""
    session = {"study": spec["study"], "cell": Cell.from_json(spec).key,
               "lesson": spec["lesson"]["name"], "family": "file", "condition": "c",
               "learner": "default", "questions": 0, "teacher": "scripted", "fault_rate": 0.0,
               "speech_failure_rate": 0.0, "seed": spec["seed"], "failure": None,
               "node": "trivial"}
    trials = [{"study": spec["study"], "cell": session["cell"], "trial": i, "kind": "script",
               "buttons": "red:OFF,blue:OFF", "turns": 1, "leading_presses": 0,
               "questions": 0, "sim_time_s": 1.0 * i} for i in range(1, 7)]
    return {"session": session, "trials": trials}


def _rss_mib() -> float:
    for line in Path("/proc/self/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) / 1024
    raise AssertionError("no VmRSS in /proc/self/status")


def test_thousands_of_cells_go_out_in_bounded_chunks_in_flat_memory(two_nodes, tmp_path,
                                                                    monkeypatch) -> None:
    cluster, _ = two_nodes
    cloudpickle.register_pickle_by_value(sys.modules[__name__])  # the Ray workers cannot import us
    cells = 1000
    (tmp_path / "one.toml").write_text(
        '[[trials]]\nbuttons = ["red:OFF", "blue:OFF"]\nsay = ["Good"]\n')
    study = parse_study(f'name = "many"\nseeds = {cells}\n[lessons]\nfiles = ["one.toml"]\n'
                        '[conditions]\nlearner = ["default"]\nteacher = ["scripted"]\n',
                        "many.toml", tmp_path)
    handed: list[int] = []
    real = runner.ray_results

    def counted(specs, *args):
        def counting():
            for spec in specs:
                handed.append(1)
                yield spec
        return real(counting(), *args)

    monkeypatch.setattr(runner, "ray_results", counted)
    in_flight, rss = [], []

    def measure(result: dict) -> None:
        in_flight.append(len(handed) - len(rss))  # handed out, less the results before this
        rss.append(_rss_mib())

    ray.init(address=cluster.address, logging_level="error")
    try:
        store = Store(tmp_path / "many.sqlite")
        summary = run_study(study, store, ray_address=cluster.address, progress=False,
                            on_result=measure, cell=trivial_cell)
    finally:
        ray.shutdown()
        cloudpickle.unregister_pickle_by_value(sys.modules[__name__])
    assert (summary.ran, summary.lost) == (cells, 0)
    assert len(store.sessions("many")) == cells and len(store.trials("many")) == 6 * cells
    assert max(in_flight) == WINDOW * 2  # two CPUs: the window full, never more
    warm = rss[len(rss) // 10]
    assert max(rss[len(rss) // 10:]) - warm < 20, (warm, max(rss))  # MiB, over 900 cells


def dying_cell(spec: dict) -> dict:
    """A cell whose worker process dies under it, every time (as a node lost each try)."""
    os._exit(1)


def test_a_cell_lost_on_every_try_is_not_stored_and_runs_again(two_nodes, tmp_path) -> None:
    cluster, _ = two_nodes
    cloudpickle.register_pickle_by_value(sys.modules[__name__])
    study = parse_study('name = "lost"\n[lessons]\ngenerated = { all-on = 1 }\n'
                        '[conditions]\nlearner = ["default"]\nteacher = ["scripted"]\n')
    store = Store(tmp_path / "lost.sqlite")
    ray.init(address=cluster.address, logging_level="error")
    try:
        lost = run_study(study, store, ray_address=cluster.address, progress=False,
                         cell=dying_cell)
        again = run_study(study, store, ray_address=cluster.address, progress=False,
                          cell=trivial_cell)
    finally:
        ray.shutdown()
        cloudpickle.unregister_pickle_by_value(sys.modules[__name__])
    assert (lost.ran, lost.lost, lost.skipped) == (0, 1, 0)  # after Ray's RAY_RETRIES tries
    assert (again.ran, again.lost, again.skipped) == (1, 0, 0)
    assert [row["cell"] for row in store.sessions("lost")] == [study.cells[0].key]


def test_a_node_killed_mid_study_loses_no_cell(two_nodes, tmp_path) -> None:
    cluster, second = two_nodes
    head_id, second_id = node_ids(cluster)
    (tmp_path / "look.toml").write_text(
        '[[trials]]\nbuttons = ["red:OFF", "blue:OFF"]\nsay = ["Look at the blue button"]\n')
    study = parse_study('name = "kill"\nseeds = 8\n[lessons]\nfiles = ["look.toml"]\n'
                        '[conditions]\nlearner = ["default", "paper"]\nteacher = ["scripted"]\n',
                        "kill.toml", tmp_path)
    raylet = second.all_processes["raylet"][0].process
    arrivals: Counter = Counter()
    killed: dict = {}

    def kill_once_busy() -> None:
        """Kill the second node's raylet once a worker of it runs a cell (the driver goes on
        handing out cells meanwhile: a callback that blocked it could starve the node)."""
        killed["running"] = _wait_for_a_running_cell(raylet.pid)
        killed["stored"] = sum(arrivals.values())
        os.kill(raylet.pid, signal.SIGKILL)
        raylet.wait()

    killer = threading.Thread(target=kill_once_busy, daemon=True)

    def start_killer(result: dict) -> None:
        arrivals[result["session"]["cell"]] += 1
        if killer.ident is None and result["session"]["node"].endswith(second_id):
            killer.start()  # a cell came back from the second node: its workers are warm

    ray.init(address=cluster.address, logging_level="error")
    try:
        store = Store(tmp_path / "kill.sqlite")
        summary = run_study(study, store, ray_address=cluster.address, progress=False,
                            on_result=start_killer)
    finally:
        ray.shutdown()
    killer.join(60)
    assert killed.get("running"), "no cell was running on the second node when it was killed"
    assert raylet.returncode == -signal.SIGKILL  # the second node's raylet is gone
    assert (summary.ran, summary.failed, summary.lost) == (16, 0, 0)
    sessions = store.sessions("kill")
    assert sorted(arrivals) == sorted(row["cell"] for row in sessions) == sorted(
        cell.key for cell in study.cells)
    assert set(arrivals.values()) == {1}  # none stored twice
    after = sessions_by_time(sessions)[killed["stored"]:]
    from_second = [row for row in after if not row["node"].endswith(head_id)]
    # a cell the second node finished just before its raylet died may still be stored after it
    assert after and len(from_second) <= 2 and after[-1]["node"].endswith(head_id)
    assert all(row["failure"] is None for row in sessions)


def sessions_by_time(sessions: list[dict]) -> list[dict]:
    return sorted(sessions, key=lambda row: row["stored_at"])


def _wait_for_a_running_cell(raylet: int, timeout_s: float = 30) -> bool:
    """Whether a worker of the raylet ``raylet`` runs a cell (its title is the task's) within
    ``timeout_s``."""
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if any(_cmdline(pid).startswith("ray::run_ray_cell") for pid in _children(raylet)):
            return True
        time.sleep(0.01)
    return False


def _children(parent: int) -> list[int]:
    found = []
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                stat = Path(f"/proc/{entry}/stat").read_text()
            except OSError:
                continue
            if int(stat.rsplit(")", 1)[1].split()[1]) == parent:
                found.append(int(entry))
    return found


def _cmdline(pid: int) -> str:
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().replace(b"\0", b" ").decode()
    except OSError:
        return ""
