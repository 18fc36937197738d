"""python3 -m srsplan.sweep SWEEP.yaml: every cell of a sweep file's grid as one run, on a Dask cluster.

    python3 -m srsplan.sweep sweeps/circle_grid.yaml --workers 2          # a LocalCluster here
    python3 -m srsplan.sweep sweeps/circle_grid.yaml --scheduler tcp://HOST:8786   # an existing cluster

Results: OUT/cells/<cell id>/ (each a results folder of srsplan run), OUT/sweep.csv (one row per cell,
in cell order, with its grid values and headline figures), OUT/sweep.json (the same with every cell's
full metrics). A failing cell is recorded with its error and the others go on; finished cells are kept
when a worker dies (their folders are complete) and skipped when the sweep is run again.
"""

import argparse
import csv
import glob
import io
import json
import os
import shutil
import sys

from . import _cells, _cluster, _sweep_file
from ._core import ScenarioError

# Columns that vary from run to run (everything else is identical whatever the number of workers).
TIMING_COLUMNS_SUFFIX = ("solve_us_mean", "solve_us_median", "planning_time_s", "cell_s")
PATH_FIGURES = ("final_drift_rad", "max_position_error_m", "max_rotation_error_rad", "failures", "strict_failures",
                "elbow_max_displacement_mm", "w_avg", "min_clearance_m", "collision_points")
PLAN_FIGURES = ("status", "path_length_joint_rad", "max_violation", "min_clearance_m")


def headline(metrics):
    """The figures of one cell's metrics.json that sweep.csv shows: LABEL.FIGURE -> value."""
    row = {}
    for label, m in metrics.get("solvers", {}).items():
        for f in PATH_FIGURES:
            if f in m:
                row[f"{label}.{f}"] = m[f]
        row[f"{label}.solve_us_mean"] = m["solve_us"]["mean"]
        row[f"{label}.solve_us_median"] = m["solve_us"]["median"]
    for label, p in metrics.get("projections", {}).items():
        for f in PLAN_FIGURES:
            row[f"{label}.{f}"] = p.get(f)
        row[f"{label}.planning_time_s"] = p.get("planning_time_s")
    return row


def _text(value):
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    if isinstance(value, (list, dict)):
        return json.dumps(value)
    return str(value)


def _write_atomically(path, text):
    tmp = f"{path}.tmp-{os.getpid()}"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)


def _remove_stale_staging(cells_dir):
    # A worker killed mid-cell (in this sweep or an earlier one) leaves its staging folder (.ID.tmp-PID)
    # behind; called once every cell has ended, when none is running. Another attempt of a cell stages
    # under its own process id, so a stale folder never stands in a run's way before then.
    for stale in glob.glob(os.path.join(cells_dir, ".*.tmp-*")):
        shutil.rmtree(stale, ignore_errors=True)


def write_tables(sweep, out, errors, seconds):
    """sweep.csv and sweep.json from the cells' folders on disk (cells finished by earlier invocations
    included), in cell order."""
    cells_dir = os.path.join(out, "cells")
    rows, entries, figure_columns = [], [], []
    for cell in sweep.cells:
        folder = os.path.join(cells_dir, cell.id)
        metrics = None
        if _cells.finished(folder):
            with open(os.path.join(folder, _cells.FINISHED_FILE), encoding="utf-8") as f:
                metrics = json.load(f)
        status = "ok" if metrics is not None else ("error" if cell.id in errors else "not_run")
        figures = headline(metrics) if metrics is not None else {}
        for k in figures:
            if k not in figure_columns:
                figure_columns.append(k)
        rows.append((cell, status, figures))
        entries.append({"index": cell.index, "id": cell.id, "params": cell.params, "solver": cell.solver,
                        "overrides": cell.overrides, "status": status, "error": errors.get(cell.id),
                        "cell_s": seconds.get(cell.id), "results": metrics})
    value_columns = [c for c in figure_columns if not c.endswith(TIMING_COLUMNS_SUFFIX)]
    timing_columns = [c for c in figure_columns if c.endswith(TIMING_COLUMNS_SUFFIX)] + ["cell_s"]
    header = ["index", "id", *sweep.axes, "status", "error", *value_columns, *timing_columns]
    text = io.StringIO()
    w = csv.writer(text, lineterminator="\n")
    w.writerow(header)
    for cell, status, figures in rows:
        w.writerow([cell.index, cell.id, *[_text(cell.params[a]) for a in sweep.axes], status,
                    errors.get(cell.id, ""), *[_text(figures.get(c)) for c in value_columns],
                    *[_text(figures.get(c)) for c in timing_columns[:-1]], _text(seconds.get(cell.id))])
    _write_atomically(os.path.join(out, "sweep.csv"), text.getvalue())
    doc = {"sweep": sweep.name, "file": sweep.file, "scenario": sweep.scenario, "axes": sweep.axes,
           "timing_columns": timing_columns, "cells": entries}
    _write_atomically(os.path.join(out, "sweep.json"), json.dumps(doc, indent=2) + "\n")
    return [status for _, status, _ in rows]


def run_sweep(sweep, out, client, progress=False):
    """Runs every unfinished cell of `sweep` on the Dask `client`; returns {'ok': n, 'error': n,
    'skipped': n} (skipped: finished before). Writes sweep.csv and sweep.json at the end."""
    from distributed import as_completed

    cells_dir = os.path.join(out, "cells")
    os.makedirs(cells_dir, exist_ok=True)
    todo = [c for c in sweep.cells if not _cells.finished(os.path.join(cells_dir, c.id))]
    skipped = len(sweep.cells) - len(todo)
    # Every cell in one call: a submit per cell would cost a graph message, and distributed's look-up of
    # the calling code, per cell (tens of milliseconds each on a loaded machine).
    folder = os.path.abspath(cells_dir)
    futures = dict(zip(client.map(_cells.run_cell, [sweep.scenario] * len(todo),
                                  [os.path.join(folder, c.id) for c in todo], [c.overrides for c in todo],
                                  [c.solver for c in todo], key=[f"srsplan-cell-{sweep.name}-{c.id}" for c in todo],
                                  pure=False), todo)) if todo else {}
    errors, seconds = {}, {}
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=len(sweep.cells), initial=skipped, unit="cell", desc=sweep.name, file=sys.stderr)
    for f in as_completed(list(futures)):
        c = futures[f]
        try:
            seconds[c.id] = f.result()
        except Exception as e:  # a cell's error is recorded; the others go on
            errors[c.id] = f"{type(e).__name__}: {e}"
        if bar is not None:
            bar.update(1)
            if errors:
                bar.set_postfix(failed=len(errors))
    if bar is not None:
        bar.close()
    _remove_stale_staging(cells_dir)
    statuses = write_tables(sweep, out, errors, seconds)
    return {"ok": statuses.count("ok") - skipped, "error": statuses.count("error"), "skipped": skipped}


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python3 -m srsplan.sweep", description=__doc__.split("\n\n")[0])
    parser.add_argument("sweep", help="Sweep file (YAML): a scenario and a grid of its fields")
    parser.add_argument("--out", help="Results folder (default: results/<sweep name>)")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--workers", type=int, default=None, help="Worker processes of a local cluster (default: one per core)")
    where.add_argument("--scheduler", help="Address of a running dask-scheduler (tcp://HOST:PORT) instead of a local cluster")
    parser.add_argument("--quiet", action="store_true", help="No progress display")
    args = parser.parse_args(argv)

    try:
        sweep = _sweep_file.load(args.sweep)
    except ScenarioError as e:
        print(f"srsplan.sweep: error: {e}", file=sys.stderr)
        return 1
    if args.workers is not None and args.workers < 1:
        print("srsplan.sweep: error: --workers: expected a positive number", file=sys.stderr)
        return 2
    out = args.out or os.path.join("results", sweep.name)
    progress = not args.quiet and sys.stderr.isatty()

    client, cluster, start_s = _cluster.connect(args.scheduler, args.workers)
    n = len(cluster.workers) if cluster is not None else 0
    where = f"scheduler {args.scheduler}" if args.scheduler else f"{n} local worker{'' if n == 1 else 's'}"
    try:
        summary = run_sweep(sweep, out, client, progress)
    finally:
        _cluster.close(client, cluster)
    print(f"sweep {sweep.name}: {len(sweep.cells)} cells, {summary['ok']} run, {summary['skipped']} finished before, "
          f"{summary['error']} failed; results: {out}; cluster ({where}) started in {start_s:.2f} s")
    return 1 if summary["error"] else 0


if __name__ == "__main__":
    sys.exit(main())
