"""bench clearance split by scene: the command line's --first-scene parts merged by --merge, and
python3 -m srsplan.bench_split on a real Dask cluster, both giving the serial command's table and figures."""

import json
import re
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


# bench plan: a cheap plan (RRTConnect solves it in milliseconds on either space, well inside the time
# limit, so every run's result depends on its seed only) with figures that differ from seed to seed.
PLAN = SCENARIOS / "plan_insert_beside_plate.yaml"
PLAN_ARGS = ["--runs", "5", "--planners", "RRTConnect", "--projections", "srs_chart,atlas"]
# The table's timing columns (they vary from run to run); every other column is the serial one.
PLAN_TIMING_COLUMNS = {"median_s", "p90_s", "mean_s", "simplify_s", "ik_med_us", "ik_p99_us"}


def plan_table(text):
    """(first line, [{column: value} per cell row], comparison lines without their times) of a bench plan table."""
    lines = text.splitlines()
    header = lines[1].split()
    rows, comparison = [], []
    for line in lines[2:]:
        if line.startswith("srs_chart "):
            comparison.append(re.sub(r"; median [^;]*", "", line))
        else:
            rows.append({k: v for k, v in zip(header, line.split()) if k not in PLAN_TIMING_COLUMNS})
    return lines[0], rows, comparison


def serial_bench_plan(*args):
    r = run_cli("bench", "plan", PLAN, *(args or PLAN_ARGS), "--quiet")
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_bench_plan_split_over_workers_gives_the_serial_table(shared_cluster):
    serial = serial_bench_plan()
    first, rows, comparison = plan_table(serial)
    assert [r["space"] for r in rows] == ["srs_chart", "atlas"] and len(comparison) == 1
    # The runs differ by seed: a part that planned other seeds than the serial run's would show. On atlas's
    # row: srs_chart solves this problem by its direct start-goal motion, the same for every seed.
    later = plan_table(serial_bench_plan(*PLAN_ARGS[2:], "--set", "task.seed=4", "--runs", "2"))[1]
    assert rows[1]["checked"] != later[1]["checked"]
    r = subprocess.run([PYTHON, "-m", "srsplan.bench_split", "plan", str(PLAN), *PLAN_ARGS, "--parts", "3",
                        "--scheduler", shared_cluster.address], capture_output=True, text=True, env=env())
    assert r.returncode == 0, r.stderr
    assert plan_table(r.stdout) == (first, rows, comparison)


def test_bench_plan_parts_merge_in_seed_order_only():
    import srsplan

    flags = {"runs": "5", "planners": "RRTConnect", "projections": "srs_chart"}
    parts = [srsplan._core.bench_plan_part(str(PLAN), [], flags, first, n) for first, n in [(0, 2), (2, 3)]]
    assert plan_table("first line\n" + srsplan._core.merge_bench_plan(parts))[1] == plan_table(serial_bench_plan(
        "--runs", "5", "--planners", "RRTConnect", "--projections", "srs_chart"))[1]
    try:
        srsplan._core.merge_bench_plan(parts[::-1])
    except ValueError as e:
        assert "part 2 starts at seed 1, expected 6" in str(e)
    else:
        raise AssertionError("parts out of order were merged")
    r = subprocess.run([PYTHON, "-m", "srsplan.bench_split", "plan", str(PLAN), "--runs", "0"], capture_output=True,
                       text=True, env=env())
    assert r.returncode == 1 and "--runs: " in r.stderr
