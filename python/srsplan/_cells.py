"""One sweep cell, run on a Dask worker: a normal ``srsplan.run`` into the cell's own folder."""

import os
import time

FINISHED_FILE = "metrics.json"


def finished(folder):
    """A cell is finished when its results folder exists: srsplan.run stages the folder and renames it
    into place only once every file is written, so a folder is always complete."""
    return os.path.isfile(os.path.join(folder, FINISHED_FILE))


def run_cell(scenario, folder, overrides, solver):
    """Runs one cell; returns its wall time (s). A cell whose folder already exists (an earlier attempt
    finished it before its worker was lost) is not run again."""
    import srsplan  # on the worker

    start = time.perf_counter()
    if finished(folder):
        return 0.0
    try:
        srsplan.run(scenario, out=folder, solvers=None if solver is None else [solver], overrides=overrides, quiet=True,
                    report=False)
    except RuntimeError:
        if finished(folder):  # another attempt of the same cell won the rename
            return time.perf_counter() - start
        raise
    return time.perf_counter() - start
