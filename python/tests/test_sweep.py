"""python3 -m srsplan.sweep on a real Dask cluster: a dask-scheduler and dask-worker processes on
127.0.0.1 started and stopped here; 12 cells of the circle scenario; the table equal to a 1-worker
LocalCluster run's; a worker killed mid-sweep; resume; a failing cell."""

import csv
import json
import pathlib
import re
import shutil
import signal
import socket
import subprocess
import time

import pytest

from dask_cluster import PYTHON, START_CAP_S, cluster, env, shared_cluster  # noqa: F401 (fixtures)
from sweep_cases import CELLS, SWEEP, run_module, table, write_sweep


@pytest.fixture(scope="module")
def one_worker(tmp_path_factory):
    """The sweep on a 1-worker LocalCluster: its folder and table (the reference of the other runs)."""
    tmp = tmp_path_factory.mktemp("one")
    # Dask's default HTTP port taken, as by any other cluster on the machine (a test beside this one): the
    # sweep's cluster must not need it (it warned on stderr when its scheduler tried 8787 first).
    with socket.socket() as taken:
        try:
            taken.bind(("127.0.0.1", 8787))
            taken.listen()
        except OSError:
            pass  # already taken by someone else: the same case
        r = run_module(write_sweep(tmp), "--out", tmp / "out", "--workers", "1")
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""  # quiet in a pipe
    assert f"{CELLS} cells, {CELLS} run, 0 finished before, 0 failed" in r.stdout
    assert re.search(r"; cluster \(1 local worker\) started in [0-9.]+ s$", r.stdout.strip()), r.stdout
    return tmp / "out", table(tmp / "out")


@pytest.fixture(scope="module")
def one_worker_table(one_worker):
    return one_worker[1]


def test_one_worker_table_holds_the_runs(one_worker_table):
    header, rows = one_worker_table[0], one_worker_table[1:]
    assert len(rows) == CELLS and all(r[header.index("status")] == "ok" for r in rows)
    assert [int(r[0]) for r in rows] == list(range(CELLS))
    drift = header.index("srs.final_drift_rad")
    for r in rows:
        if r[header.index("solver")] == "srs":
            assert float(r[drift]) <= 1e-9  # the SRS IK returns to its start


def test_two_workers_with_one_killed_mid_cell_give_the_same_table(tmp_path, cluster, one_worker_table):
    # One worker blocks in its first cell (blocking_cell.py: the cell staged, as a run stages it); once the
    # other has finished a cell, the blocked worker is killed: its cell goes to the other worker, no
    # finished cell is lost and its staging folder is removed. Every wait below is for an event that
    # must come; none decides the verdict.
    blocked_dir = tmp_path / "blocked"
    blocked_dir.mkdir()
    doomed = cluster.add_worker("--preload", pathlib.Path(__file__).with_name("blocking_cell.py"),
                                extra_env={"SRSPLAN_TEST_BLOCKED_DIR": str(blocked_dir)})
    cluster.add_worker()
    cluster.wait_for_workers(2)
    out = tmp_path / "out"
    proc = subprocess.Popen([PYTHON, "-m", "srsplan.sweep", str(write_sweep(tmp_path)), "--out", str(out), "--scheduler",
                             cluster.address], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env())
    cells = out / "cells"
    deadline = time.monotonic() + START_CAP_S
    while time.monotonic() < deadline and not (list(blocked_dir.iterdir()) and list(cells.glob("*/metrics.json"))):
        time.sleep(0.01)
    blocked = [p.name for p in blocked_dir.iterdir()]
    assert len(blocked) == 1, "the blocking worker took no cell"
    assert list(cells.glob(f".{blocked[0]}.tmp-*")), "the blocked cell's staging folder"
    done_before_kill = {p.parent.name for p in cells.glob("*/metrics.json")}
    assert done_before_kill and blocked[0] not in done_before_kill
    doomed.send_signal(signal.SIGKILL)
    doomed.wait()
    stdout, stderr = proc.communicate(timeout=600)
    assert proc.returncode == 0, stderr
    assert f"{CELLS} cells, {CELLS} run, 0 finished before, 0 failed" in stdout
    assert table(out) == one_worker_table
    assert (cells / blocked[0] / "metrics.json").is_file()  # run again by the other worker
    assert list(cells.glob(".*")) == []  # the killed worker's staging folder is removed
    for c in json.loads((out / "sweep.json").read_text())["cells"]:  # every cell a normal results folder
        assert json.loads((cells / c["id"] / "metrics.json").read_text()) == c["results"]


def test_resume_skips_finished_cells(tmp_path, one_worker, shared_cluster):
    out = tmp_path / "out"
    shutil.copytree(one_worker[0], out)
    ids = [c["id"] for c in json.loads((out / "sweep.json").read_text())["cells"]]
    kept = out / "cells" / ids[0] / "metrics.json"
    stamp = kept.stat().st_mtime_ns
    for i in (2, 5, 11):
        shutil.rmtree(out / "cells" / ids[i])
    # What a worker killed in an earlier sweep leaves: a cell's staging folder (StagedDirectory's name).
    stale = out / "cells" / f".{ids[5]}.tmp-999999"
    stale.mkdir()
    (stale / "trajectory_srs.csv").write_text("index\n")
    (out / "sweep.csv").unlink()
    r = run_module(write_sweep(tmp_path), "--out", out, "--scheduler", shared_cluster.address)
    assert r.returncode == 0, r.stderr
    assert f"{CELLS} cells, 3 run, 9 finished before, 0 failed" in r.stdout
    assert kept.stat().st_mtime_ns == stamp
    assert not stale.exists()
    assert table(out) == one_worker[1]


def test_a_failing_cell_is_recorded_and_the_others_go_on(tmp_path, shared_cluster):
    text = SWEEP.replace("task.radius_m: [0.1, 0.14]", "task.radius_m: [0.1, -1]").replace("[6, 8, 10]", "[6]")
    out = tmp_path / "out"
    r = run_module(write_sweep(tmp_path, text), "--out", out, "--scheduler", shared_cluster.address)
    assert r.returncode == 1
    assert "4 cells, 2 run, 0 finished before, 2 failed" in r.stdout
    rows = list(csv.DictReader(open(out / "sweep.csv")))
    for row in rows:
        if row["task.radius_m"] == "-1":
            assert row["status"] == "error"
            assert "task.radius_m: expected a positive number, got -1" in row["error"]
        else:
            assert row["status"] == "ok" and row["error"] == ""