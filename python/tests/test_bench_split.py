"""bench clearance split by scene: the command line's --first-scene parts merged by --merge, and
python3 -m srsplan.bench_split on a real Dask cluster, both giving the serial command's table and figures."""

import json
import subprocess

from conftest import SCENARIOS, run_cli
from dask_cluster import PYTHON, env, shared_cluster  # noqa: F401 (fixture)


# The plain screw task: its nearest obstacle is a random one, so every scene has figures of its own.
SCREW = SCENARIOS / "screw.yaml"
BENCH = ["--set", "task.screw_points=40", "--set", "task.reset_points=20", "--solvers", "kdl,srs", "--seed", "3"]


def serial_bench_clearance(tmp_path, scenes):
    out = tmp_path / "serial.json"
    r = run_cli("bench", "clearance", SCREW, *BENCH, "--random-obstacles", scenes, "--quiet", "--json", out)
    assert r.returncode == 0, r.stderr
    serial = json.loads(out.read_text())
    assert len(set(serial["per_scene"]["srs"]["min_clearance_m"])) == scenes  # a part of the wrong scenes would differ
    return r.stdout, serial


def test_bench_clearance_parts_merge_into_the_serial_table(tmp_path):
    # The command line's own split: parts by --first-scene, merged by --merge.
    table_text, serial = serial_bench_clearance(tmp_path, 5)
    parts = []
    for first, n in sweep_parts(5, 3):
        part = tmp_path / f"part{first}.json"
        r = run_cli("bench", "clearance", SCREW, *BENCH, "--random-obstacles", n, "--first-scene", first, "--quiet",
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
    r = subprocess.run([PYTHON, "-m", "srsplan.bench_split", "clearance", str(SCREW), *BENCH, "--random-obstacles", "5",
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
