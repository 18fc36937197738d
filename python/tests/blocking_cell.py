"""A dask-worker preload (``--preload blocking_cell.py``) for the kill test: on this worker every sweep
cell stages its folder as a run does (``.ID.tmp-PID`` beside it, as the C++ StagedDirectory names it), writes
a file named after the cell into $SRSPLAN_TEST_BLOCKED_DIR, and then waits until the worker is killed.
The test so kills a worker in the middle of a cell whatever the machine's speed."""

import os
import pathlib
import threading


def dask_setup(worker):  # noqa: ARG001 (the preload protocol's argument)
    import srsplan._cells as cells

    marks = pathlib.Path(os.environ["SRSPLAN_TEST_BLOCKED_DIR"])

    def blocked_cell(scenario, folder, overrides, solver):  # noqa: ARG001 (run_cell's signature)
        parent, name = os.path.split(folder)
        os.makedirs(os.path.join(parent, f".{name}.tmp-{os.getpid()}"), exist_ok=True)
        (marks / name).touch()
        threading.Event().wait()  # until the worker is killed

    cells.run_cell = blocked_cell
