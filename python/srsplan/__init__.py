"""srsplan for Python: robot models, IK solvers (one pose or a batch on all cores), scene clearance,
scenario runs and sweeps (``python3 -m srsplan.sweep``).

The C++ libraries do the work (``srsplan._core``); this package adds the keyword forms. See
docs/python.md.
"""

import json as _json
import os as _os
import sys as _sys

import numpy as _np

from . import _core
from ._core import (  # noqa: F401 (re-exported)
    BatchResult,
    Clearance,
    IkResult,
    IkStatus,
    ModelError,
    RobotModel,
    ScenarioError,
    Scene,
    Solver,
    solver_names,
    solver_summaries,
)

__all__ = [
    "BatchResult",
    "Clearance",
    "IkResult",
    "IkStatus",
    "ModelError",
    "RobotModel",
    "ScenarioError",
    "Scene",
    "Solver",
    "make_solver",
    "overrides_list",
    "run",
    "solver_names",
    "solver_summaries",
]


def _plain(value):
    """numpy values as JSON can hold them (the options are read by the scenario field table)."""
    if isinstance(value, _np.ndarray):
        return value.tolist()
    if isinstance(value, _np.generic):
        return value.item()
    raise TypeError(f"expected numbers, booleans, text or lists of them, got {type(value).__name__}")


def _options_text(options, where):
    try:
        return _json.dumps(options, default=_plain)
    except (TypeError, ValueError) as e:
        raise ScenarioError(f"{where}: {e}") from None


def make_solver(model, name, tolerances=None, **options):
    """The registered solver ``name`` (see solver_names()) for ``model``, with its options as keywords.

    The keywords are the options of a scenario file's ``solvers:`` entry, read by the same field table
    with the same checks and messages (an unknown key or a bad value raises ScenarioError).
    ``tolerances``: ``{"position_m": ..., "rotation_rad": ...}`` as a file's ``tolerances:`` section
    (default 1e-6 each).
    """
    where = f"make_solver('{name}')"
    return _core._make_solver(model, name, _options_text(options, where),
                              _options_text({} if tolerances is None else tolerances, where))


def overrides_list(overrides):
    """``--set`` strings from ``{"task.cycles": 1, ...}`` (values written as YAML, via JSON) or from a list
    of ``"FIELD=VALUE"`` strings (kept as they are)."""
    if overrides is None:
        return []
    if isinstance(overrides, dict):
        out = []
        for key, value in overrides.items():
            if not isinstance(key, str):
                raise ScenarioError(f"overrides: expected text keys (scenario fields), got {key!r}")
            out.append(f"{key}={_options_text(value, 'overrides: ' + key)}")
        return out
    if isinstance(overrides, str):
        return [overrides]
    return [str(o) for o in overrides]


def _labels(solvers):
    if solvers is None:
        return []
    if isinstance(solvers, str):
        solvers = solvers.split(",")
    labels = [str(s) for s in solvers]
    if any(not s for s in labels):
        raise ScenarioError(f"solvers: empty solver label in {solvers!r}")
    return labels


def run(scenario_path, out=None, solvers=None, overrides=None, simulate=False, force=False, quiet=False,
        report=True):
    """Runs a scenario file as ``srsplan run`` does and returns its results: the metrics.json object as
    Python values (for a sweep file, its sweep.json object; for a plan scenario, its metrics.json).

    ``out``: also write the results folder there (trajectories, metrics.json, plots and, unless
    ``report=False``, report.html: the same folder as ``srsplan run``), staged and renamed into place; an
    existing folder is refused unless ``force``. ``solvers``: labels to run
    (default: the file's). ``overrides``: ``{"task.cycles": 1}`` or ``["task.cycles=1"]`` (``--set``).
    ``simulate``: ``--simulate``. Progress goes to a terminal's stderr unless ``quiet``.

    Invalid input raises ScenarioError with the command line's message (``file``, ``field`` set),
    ModelError, or RuntimeError (the results folder); nothing is left behind then.
    """
    progress = not quiet and _sys.stderr.isatty()
    output = _core.run_scenario(_os.fspath(scenario_path), "" if out is None else _os.fspath(out), bool(force),
                                _labels(solvers), overrides_list(overrides), bool(simulate), progress,
                                bool(report))
    for w in output["warnings"]:
        print(f"srsplan: warning: {w}", file=_sys.stderr)
    return output["results"]
