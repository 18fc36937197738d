"""The sweep the tests run (12 cells of the circle scenario) and how they run and read it."""

import csv
import json
import subprocess

from conftest import SCENARIOS
from dask_cluster import PYTHON, env

CELLS = 12
SWEEP = f"""name: circle_grid
scenario: {SCENARIOS / 'circle.yaml'}
set: {{task.cycles: 1, outputs.plots: false}}
grid:
  task.points_per_cycle: [6, 8, 10]
  task.radius_m: [0.1, 0.14]
solvers: [srs, kdl]
"""


def write_sweep(tmp_path, text=SWEEP, name="grid.yaml"):
    path = tmp_path / name
    path.write_text(text)
    return path


def run_module(*args):
    return subprocess.run([PYTHON, "-m", "srsplan.sweep", *map(str, args)], capture_output=True, text=True, env=env())


def table(out):
    """sweep.csv without its timing columns (those vary from run to run)."""
    with open(out / "sweep.csv", newline="") as f:
        rows = list(csv.reader(f))
    timing = set(json.loads((out / "sweep.json").read_text())["timing_columns"])
    keep = [i for i, h in enumerate(rows[0]) if h not in timing]
    return [[r[i] for i in keep] for r in rows]
