"""python3 -m srsplan.sweep on a real Dask cluster: a dask-scheduler and dask-worker processes on
127.0.0.1 started and stopped here; 12 cells of the circle scenario; the table equal to a 1-worker
LocalCluster run's; a worker killed mid-sweep; resume; bad sweep files."""

import csv
import json
import os
import pathlib
import shutil
import signal
import subprocess
import sys
import time

import pytest

import srsplan
from srsplan import _sweep_file, sweep
from conftest import SCENARIOS, run_cli

PYTHON = sys.executable
CELLS = 12
SWEEP = f"""name: circle_grid
scenario: {SCENARIOS / 'circle.yaml'}
set: {{task.cycles: 1, outputs.plots: false}}
grid:
  task.points_per_cycle: [6, 8, 10]
  task.radius_m: [0.1, 0.14]
solvers: [srs, kdl]
"""
# Generous caps on waiting for processes (a verdict never depends on them: they only stop a hung test).
START_CAP_S = 120


def write_sweep(tmp_path, text=SWEEP, name="grid.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def env():
    e = dict(os.environ)
    e["PYTHONPATH"] = os.pathsep.join(p for p in [str(pathlib.Path(srsplan.__file__).parents[1]), e.get("PYTHONPATH")] if p)
    return e


class Cluster:
    """A dask-scheduler on 127.0.0.1 (a free port) and worker processes, without nannies."""

    def __init__(self, tmp_path):
        self.file = tmp_path / "scheduler.json"
        self.workers = []
        self.log = open(tmp_path / "dask.log", "w")
        self.scheduler = subprocess.Popen(
            [PYTHON, "-m", "distributed.cli.dask_scheduler", "--host", "127.0.0.1", "--port", "0",
             "--scheduler-file", str(self.file), "--no-dashboard"], stdout=self.log, stderr=subprocess.STDOUT, env=env())
        deadline = time.monotonic() + START_CAP_S
        while not self.file.exists() and time.monotonic() < deadline:
            time.sleep(0.05)
        self.address = json.loads(self.file.read_text())["address"]
        assert self.address.startswith("tcp://127.0.0.1:")

    def add_worker(self):
        w = subprocess.Popen(
            [PYTHON, "-m", "distributed.cli.dask_worker", self.address, "--nthreads", "1", "--nworkers", "1",
             "--no-nanny", "--no-dashboard", "--host", "127.0.0.1"], stdout=self.log, stderr=subprocess.STDOUT, env=env())
        self.workers.append(w)
        return w

    def wait_for_workers(self, n):
        from distributed import Client

        with Client(self.address, timeout=START_CAP_S) as c:
            c.wait_for_workers(n, timeout=START_CAP_S)

    def stop(self):
        for p in self.workers + [self.scheduler]:
            if p.poll() is None:
                p.terminate()
        for p in self.workers + [self.scheduler]:
            try:
                p.wait(timeout=30)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        self.log.close()


@pytest.fixture()
def cluster(tmp_path):
    c = Cluster(tmp_path)
    yield c
    c.stop()


@pytest.fixture(scope="module")
def shared_cluster(tmp_path_factory):
    """A scheduler and two workers for the tests that kill none."""
    c = Cluster(tmp_path_factory.mktemp("cluster"))
    c.add_worker()
    c.add_worker()
    c.wait_for_workers(2)
    yield c
    c.stop()


def run_module(*args):
    return subprocess.run([PYTHON, "-m", "srsplan.sweep", *map(str, args)], capture_output=True, text=True, env=env())


def table(out):
    """sweep.csv without its timing columns (those vary from run to run)."""
    with open(out / "sweep.csv", newline="") as f:
        rows = list(csv.reader(f))
    timing = set(json.loads((out / "sweep.json").read_text())["timing_columns"])
    keep = [i for i, h in enumerate(rows[0]) if h not in timing]
    return [[r[i] for i in keep] for r in rows]


@pytest.fixture(scope="module")
def one_worker(tmp_path_factory):
    """The sweep on a 1-worker LocalCluster: its folder and table (the reference of the other runs)."""
    tmp = tmp_path_factory.mktemp("one")
    r = run_module(write_sweep(tmp), "--out", tmp / "out", "--workers", "1")
    assert r.returncode == 0, r.stderr
    assert r.stderr == ""  # quiet in a pipe
    assert f"{CELLS} cells, {CELLS} run, 0 finished before, 0 failed" in r.stdout
    return tmp / "out", table(tmp / "out")


@pytest.fixture(scope="module")
def one_worker_table(one_worker):
    return one_worker[1]


def test_the_cells_are_the_grid(tmp_path):
    s = _sweep_file.load(write_sweep(tmp_path))
    assert len(s.cells) == CELLS
    assert s.axes == ["task.points_per_cycle", "task.radius_m", "solver"]
    assert [c.params for c in s.cells[:3]] == [
        {"task.points_per_cycle": 6, "task.radius_m": 0.1, "solver": "srs"},
        {"task.points_per_cycle": 6, "task.radius_m": 0.1, "solver": "kdl"},
        {"task.points_per_cycle": 6, "task.radius_m": 0.14, "solver": "srs"}]
    assert s.cells[1].overrides == ["task.cycles=1", "outputs.plots=false", "task.points_per_cycle=6", "task.radius_m=0.1"]
    assert len({c.id for c in s.cells}) == CELLS


def test_seeds_are_one_more_axis(tmp_path):
    text = SWEEP.replace("solvers: [srs, kdl]\n", "seeds: {field: solvers.tracik.seed, from: 7, count: 3}\n")
    s = _sweep_file.load(write_sweep(tmp_path, text))
    assert s.axes == ["task.points_per_cycle", "task.radius_m", "solvers.tracik.seed"]
    assert len(s.cells) == 18
    assert [c.params["solvers.tracik.seed"] for c in s.cells[:4]] == [7, 8, 9, 7]
    assert s.cells[1].overrides[-1] == "solvers.tracik.seed=8" and s.cells[1].solver is None
    listed = _sweep_file.load(write_sweep(tmp_path, text.replace("from: 7, count: 3", "values: [7, 8, 9]"), "b.yaml"))
    assert [c.overrides for c in listed.cells] == [c.overrides for c in s.cells]
    assert [c.id for c in listed.cells] == [c.id for c in s.cells]  # the id is the cell's settings


def test_one_worker_table_holds_the_runs(one_worker_table):
    header, rows = one_worker_table[0], one_worker_table[1:]
    assert len(rows) == CELLS and all(r[header.index("status")] == "ok" for r in rows)
    assert [int(r[0]) for r in rows] == list(range(CELLS))
    drift = header.index("srs.final_drift_rad")
    for r in rows:
        if r[header.index("solver")] == "srs":
            assert float(r[drift]) <= 1e-9  # the SRS IK returns to its start


def test_two_workers_with_one_killed_mid_sweep_give_the_same_table(tmp_path, cluster, one_worker_table):
    first = cluster.add_worker()
    cluster.add_worker()
    cluster.wait_for_workers(2)
    out = tmp_path / "out"
    proc = subprocess.Popen([PYTHON, "-m", "srsplan.sweep", str(write_sweep(tmp_path)), "--out", str(out), "--scheduler",
                             cluster.address], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env())
    # Once a cell is finished, kill one of the two workers: its running and queued cells go to the other.
    cells = out / "cells"
    deadline = time.monotonic() + START_CAP_S
    while time.monotonic() < deadline and not list(cells.glob("*/metrics.json")):
        time.sleep(0.01)
    done_before_kill = len(list(cells.glob("*/metrics.json")))
    first.send_signal(signal.SIGKILL)
    first.wait()
    assert 1 <= done_before_kill < CELLS
    stdout, stderr = proc.communicate(timeout=600)
    assert proc.returncode == 0, stderr
    assert f"{CELLS} cells, {CELLS} run, 0 finished before, 0 failed" in stdout
    assert table(out) == one_worker_table
    assert list(cells.glob(".*")) == []  # a killed worker's staging folder is removed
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
    (out / "sweep.csv").unlink()
    r = run_module(write_sweep(tmp_path), "--out", out, "--scheduler", shared_cluster.address)
    assert r.returncode == 0, r.stderr
    assert f"{CELLS} cells, 3 run, 9 finished before, 0 failed" in r.stdout
    assert kept.stat().st_mtime_ns == stamp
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


@pytest.mark.parametrize(
    "text, message",
    [
        (SWEEP + "colour: red\n", r"grid.yaml: colour: unknown key \(expected one of: name, description, scenario"),
        (SWEEP.split("grid:")[0] + "grid: {}\n", r"grid.yaml: grid: expected a non-empty map of scenario fields"),
        (SWEEP.replace("[6, 8, 10]", "[]"), r"grid.yaml: grid.task.points_per_cycle: expected a non-empty list of values"),
        (SWEEP.replace("solvers: [srs, kdl]", "solvers: []"), r"grid.yaml: solvers: expected a non-empty list"),
        (SWEEP.replace(str(SCENARIOS / "circle.yaml"), "nowhere.yaml"), r"grid.yaml: scenario: no such file"),
        (SWEEP + "seeds: {field: task.seed}\n", r"grid.yaml: seeds: expected values or from and count|seeds.from"),
        (SWEEP + "seeds: {values: [1]}\n", r"grid.yaml: seeds.field: missing"),
        ("grid: [1, 2]\n", r"grid.yaml: scenario: missing"),
        ("[1, 2]\n", r"grid.yaml: expected a map of sweep fields"),
    ],
)
def test_a_bad_sweep_file_names_the_file_and_field(tmp_path, text, message):
    path = write_sweep(tmp_path, text)
    with pytest.raises(srsplan.ScenarioError, match=message) as e:
        _sweep_file.load(path)
    assert e.value.file == str(path)
    r = run_module(path, "--out", tmp_path / "out", "--workers", "1")
    assert r.returncode == 1
    assert r.stderr.startswith("srsplan.sweep: error: " + str(path) + ": ")
    assert not (tmp_path / "out").exists()


def test_headline_figures_of_a_plan_and_a_path():
    row = sweep.headline({"solvers": {"srs": {"final_drift_rad": 0.0, "failures": 0, "solve_us": {"mean": 1, "median": 2}}}})
    assert row == {"srs.final_drift_rad": 0.0, "srs.failures": 0, "srs.solve_us_mean": 1, "srs.solve_us_median": 2}


PILLAR = SCENARIOS / "screw_near_pillar.yaml"
BENCH = ["--set", "task.screw_points=40", "--set", "task.reset_points=20", "--solvers", "kdl,srs", "--seed", "3"]


def serial_bench_clearance(tmp_path, scenes):
    out = tmp_path / "serial.json"
    r = run_cli("bench", "clearance", PILLAR, *BENCH, "--random-obstacles", scenes, "--quiet", "--json", out)
    assert r.returncode == 0, r.stderr
    return r.stdout, json.loads(out.read_text())


def test_bench_clearance_parts_merge_into_the_serial_table(tmp_path):
    # The command line's own split: parts by --first-scene, merged by --merge.
    table_text, serial = serial_bench_clearance(tmp_path, 5)
    parts = []
    for first, n in sweep_parts(5, 3):
        part = tmp_path / f"part{first}.json"
        r = run_cli("bench", "clearance", PILLAR, *BENCH, "--random-obstacles", n, "--first-scene", first, "--quiet",
                    "--json", part)
        assert r.returncode == 0, r.stderr
        parts += ["--merge", part]
    merged = tmp_path / "merged.json"
    r = run_cli("bench", "clearance", *parts[2:], *parts[:2], "--json", merged)  # in any order
    assert r.returncode == 0, r.stderr
    assert r.stdout == table_text
    assert json.loads(merged.read_text())["solvers"] == serial["solvers"]
    r = run_cli("bench", "clearance", *parts[:2], *parts[4:])  # a gap
    assert r.returncode == 1 and "without gap or overlap (a part starts at scene 4, expected 2)" in r.stderr


def test_bench_clearance_split_over_workers_gives_the_serial_table(tmp_path, shared_cluster):
    table_text, serial = serial_bench_clearance(tmp_path, 5)
    out = tmp_path / "split.json"
    r = subprocess.run([PYTHON, "-m", "srsplan.bench_split", "clearance", str(PILLAR), *BENCH, "--random-obstacles", "5",
                        "--parts", "3", "--scheduler", shared_cluster.address, "--json", str(out)],
                       capture_output=True, text=True, env=env())
    assert r.returncode == 0, r.stderr
    assert r.stdout == table_text
    split = json.loads(out.read_text())
    assert split["solvers"] == serial["solvers"] and split["per_scene"] == serial["per_scene"]


def sweep_parts(scenes, parts):
    from srsplan.bench_split import part_ranges

    ranges = part_ranges(scenes, parts)
    assert sum(n for _, n in ranges) == scenes and [f for f, _ in ranges] == [0, 2, 4]
    return ranges
