"""Sweep speed: a 40-cell sweep on 1 and on 2 local workers, and the engine's per-cell overhead.

    PYTHONPATH=build/python /usr/bin/python3 python/bench/bench_sweep.py

The 40 cells: the circle scenario (srs and kdl), 100 cycles, points_per_cycle 50..140 x radius 0.10,
0.14 m, no plots: cells of 0.08 to 0.6 s of work, 11 s in all, so that the work, not the start of Python
and Dask, is timed (with 40 cycles, cells of 0.03 to 0.24 s, the fixed 0.6 s of start-up and the shared
cores held the speed-up to 1.56-1.71x). The two sweeps are run REPEATS times, alternately, and the
medians are compared: one pair varies by 10 % or more on this machine. The per-cell overhead: a trivial cell (a 2-point joint line, one solver) run 20 times as a
sweep on 1 worker, minus the same srsplan.run called in this process (wall time per cell, median).
"""

import json
import os
import re
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import srsplan

ROOT = pathlib.Path(__file__).resolve().parents[2]
CIRCLE = ROOT / "scenarios" / "circle.yaml"
REPEATS = 3

GRID = f"""name: bench40
scenario: {CIRCLE}
set: {{task.cycles: 100, outputs.plots: false}}
grid:
  task.points_per_cycle: [50, 60, 70, 80, 90, 100, 110, 120, 130, 140]
  task.radius_m: [0.10, 0.14]
solvers: [srs, kdl]
"""
TRIVIAL_TASK = {"kind": "joint_line", "to": [0.5, -0.5, 0, 1.4, 0, -1.1, 0.5], "points": 2}
TRIVIAL = f"""name: trivial
scenario: {CIRCLE}
set: {{task: {{kind: joint_line, to: [0.5, -0.5, 0, 1.4, 0, -1.1, 0.5], points: 2}}, outputs.plots: false}}
grid:
  description: [{', '.join(f'"cell {i}"' for i in range(20))}]
solvers: [srs]
"""


def sweep(path, out, workers):
    """(wall time of the whole command, its cluster start as the command prints it) in seconds."""
    start = time.perf_counter()
    r = subprocess.run([sys.executable, "-m", "srsplan.sweep", str(path), "--out", str(out), "--workers", str(workers),
                        "--quiet"], check=True, stdout=subprocess.PIPE, text=True)
    wall = time.perf_counter() - start
    started = re.search(r"started in ([0-9.]+) s", r.stdout)
    return wall, float(started.group(1))


def main():
    with tempfile.TemporaryDirectory() as tmp:
        tmp = pathlib.Path(tmp)
        grid = tmp / "grid.yaml"
        grid.write_text(GRID)  # 10 x 2 x 2 solvers = 40 cells
        one, two = [], []
        for k in range(REPEATS):
            one.append(sweep(grid, tmp / f"one{k}", 1))
            two.append(sweep(grid, tmp / f"two{k}", 2))
        t1 = statistics.median(t for t, _ in one)
        t2 = statistics.median(t for t, _ in two)
        c1 = statistics.median(c for _, c in one)
        c2 = statistics.median(c for _, c in two)
        work = sum(c["cell_s"] for c in json.loads((tmp / "one0" / "sweep.json").read_text())["cells"])
        print(f"40-cell sweep: 1 worker {t1:.2f} s, 2 workers {t2:.2f} s: {t1 / t2:.2f}x "
              f"(wall time of python3 -m srsplan.sweep, cluster start included; medians of {REPEATS}); "
              f"{os.cpu_count()} cores")
        print(f"  each: 1 worker {', '.join(f'{t:.2f}' for t, _ in one)} s; 2 workers {', '.join(f'{t:.2f}' for t, _ in two)} s; "
              f"the cells' own time on 1 worker {work:.2f} s")
        print(f"  of which the cluster's start: 1 worker {c1:.2f} s, 2 workers {c2:.2f} s")

        trivial = tmp / "trivial.yaml"
        trivial.write_text(TRIVIAL)
        t_sweep, _ = sweep(trivial, tmp / "trivial", 1)
        inproc = []
        for i in range(20):
            start = time.perf_counter()
            srsplan.run(CIRCLE, out=tmp / f"inproc{i}", solvers=["srs"], quiet=True,
                        overrides={"task": TRIVIAL_TASK, "outputs.plots": False, "description": f"cell {i}"})
            inproc.append(time.perf_counter() - start)
        cells = json.loads((tmp / "trivial" / "sweep.json").read_text())["cells"]
        cell_s = statistics.median(c["cell_s"] for c in cells)
        run_s = statistics.median(inproc)
        print(f"trivial cell: srsplan.run in-process {1e3 * run_s:.1f} ms (median of 20); as a sweep cell "
              f"{1e3 * cell_s:.1f} ms on the worker, {1e3 * t_sweep / 20:.1f} ms per cell of the whole 20-cell sweep "
              f"({t_sweep:.2f} s, cluster start included)")


if __name__ == "__main__":
    sys.exit(main())
