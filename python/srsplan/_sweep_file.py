"""Sweep files: a scenario and a grid of its fields; every cell of the grid is one run.

    name: circle_grid                    # names OUT (default: the file's name without extension)
    scenario: ../scenarios/circle.yaml   # relative to the sweep file
    set: {outputs.plots: false}          # overrides of every cell (the --set syntax: FIELD -> value)
    grid:                                # FIELD -> list of values: the cells are every combination,
      task.cycles: [1, 2]                #   the last field changing fastest
      tolerances.position_m: [1.0e-6, 1.0e-5]
    seeds: {field: solvers.tracik.seed, values: [1, 2, 3]}   # or {field, from, count}: one more axis
    solvers: [srs, kdl]                  # one more axis: each cell runs one of the file's solvers

Errors name the file and the field (srsplan.ScenarioError), as a scenario file's do.
"""

import hashlib
import itertools
import json
import os
import re

import yaml

from ._core import ScenarioError

# The keys of a sweep file, and of its seeds map: written once, here.
TOP_KEYS = ("name", "description", "scenario", "set", "grid", "seeds", "solvers")
SEED_KEYS = ("field", "values", "from", "count")
_NAME = re.compile(r"^[A-Za-z0-9_-][A-Za-z0-9_.-]*$")
_FIELD = re.compile(r"^[A-Za-z0-9_]+(\.[A-Za-z0-9_]+)*$")  # the --set syntax: keys and list indices by dots
_LABEL = re.compile(r"^[a-z0-9_]+$")


def fail(file, field, what):
    e = ScenarioError(f"{file}: {field + ': ' if field else ''}{what}")
    e.file, e.field = file, field
    raise e


def _describe(value):
    if value is None:
        return "nothing"
    if isinstance(value, list):
        return f"a list of {len(value)}"
    if isinstance(value, dict):
        return "a map" if value else "an empty map"
    return json.dumps(value) if isinstance(value, str) else str(value)


def _check_keys(file, node, field, allowed):
    if not isinstance(node, dict):
        fail(file, field, f"expected a map, got {_describe(node)}")
    for key in node:
        if key not in allowed:
            path = f"{field}.{key}" if field else str(key)
            fail(file, path, f"unknown key (expected one of: {', '.join(allowed)})")


def _field_name(file, where, key):
    if not isinstance(key, str) or not _FIELD.match(key):
        fail(file, where, f"expected scenario fields like task.cycles or solvers.srs.eps1, got {_describe(key)}")
    return key


def _scalar_list(file, field, value):
    if not isinstance(value, list) or not value:
        fail(file, field, f"expected a non-empty list of values, got {_describe(value)}")
    return value


class Cell:
    """One run of the sweep: its index, its id (folder name), its overrides and its solver."""

    def __init__(self, index, params, overrides, solver):
        self.index = index
        self.params = params  # {axis: value} in axis order, as the csv shows them
        self.overrides = overrides  # --set strings
        self.solver = solver  # a label, or None for all of the file's
        digest = hashlib.sha1(json.dumps([overrides, solver], sort_keys=True).encode()).hexdigest()[:8]
        self.id = f"{index:04d}_{digest}"


class Sweep:
    def __init__(self, file, name, scenario, fixed, axes, cells):
        self.file = file
        self.name = name
        self.scenario = scenario
        self.fixed = fixed  # --set strings of every cell
        self.axes = axes  # axis names in order
        self.cells = cells


def _yaml_text(value):
    return json.dumps(value)  # JSON is YAML: the scenario loader reads it back exactly


def load(path):
    """Reads and checks a sweep file; returns a Sweep with its cells in order."""
    file = os.fspath(path)
    try:
        with open(file, encoding="utf-8") as f:
            root = yaml.safe_load(f)
    except OSError as e:
        fail(file, "", f"cannot read the sweep file ({e.strerror})")
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f"{mark.line + 1}:{mark.column + 1}: " if mark else ""
        fail(file, "", f"{where}malformed YAML: {getattr(e, 'problem', e)}")
    if not isinstance(root, dict):
        fail(file, "", f"expected a map of sweep fields at the top level, got {_describe(root)}")
    _check_keys(file, root, "", TOP_KEYS)
    base = os.path.dirname(file)

    name = root.get("name", os.path.splitext(os.path.basename(file))[0])
    if not isinstance(name, str) or not _NAME.match(name):
        fail(file, "name", f"expected letters, digits, '_', '-', '.' (not starting with '.'), got {_describe(name)}")
    if "scenario" not in root:
        fail(file, "scenario", "missing (expected the scenario file to sweep, relative to this file)")
    scenario = root["scenario"]
    if not isinstance(scenario, str) or not scenario:
        fail(file, "scenario", f"expected a file name, got {_describe(scenario)}")
    scenario = os.path.abspath(os.path.join(base, scenario))
    if not os.path.isfile(scenario):
        fail(file, "scenario", f"no such file: {scenario}")

    fixed = []
    if "set" in root:
        node = root["set"]
        if not isinstance(node, dict):
            fail(file, "set", f"expected a map of scenario fields to values, got {_describe(node)}")
        for key, value in node.items():
            fixed.append(f"{_field_name(file, 'set', key)}={_yaml_text(value)}")

    axes = []  # (axis name, field or None for solvers, values)
    if "grid" not in root:
        fail(file, "grid", "missing (expected a map of scenario fields to lists of values)")
    grid = root["grid"]
    if not isinstance(grid, dict) or not grid:
        fail(file, "grid", f"expected a non-empty map of scenario fields to lists of values, got {_describe(grid)}")
    for key, values in grid.items():
        _field_name(file, "grid", key)
        axes.append((key, key, _scalar_list(file, f"grid.{key}", values)))

    if "seeds" in root:
        seeds = root["seeds"]
        _check_keys(file, seeds, "seeds", SEED_KEYS)
        if "field" not in seeds:
            fail(file, "seeds.field", "missing (expected the scenario field that takes the seed, e.g. task.seed)")
        field = _field_name(file, "seeds.field", seeds["field"])
        if "values" in seeds:
            if "from" in seeds or "count" in seeds:
                fail(file, "seeds", "expected values or from and count, not both")
            values = _scalar_list(file, "seeds.values", seeds["values"])
            for i, v in enumerate(values):
                if not isinstance(v, int) or isinstance(v, bool) or v < 0:
                    fail(file, f"seeds.values[{i}]", f"expected a non-negative integer, got {_describe(v)}")
        else:
            for k in ("from", "count"):
                v = seeds.get(k)
                if not isinstance(v, int) or isinstance(v, bool) or v < (1 if k == "count" else 0):
                    fail(file, f"seeds.{k}", f"expected a{' positive' if k == 'count' else ' non-negative'} integer, got "
                                            f"{_describe(v)}")
            values = list(range(seeds["from"], seeds["from"] + seeds["count"]))
        if field in grid:
            fail(file, "seeds.field", f"{field} is also a grid field")
        axes.append((field, field, values))

    if "solvers" in root:
        labels = _scalar_list(file, "solvers", root["solvers"])
        for i, label in enumerate(labels):
            if not isinstance(label, str) or not _LABEL.match(label):
                fail(file, f"solvers[{i}]", f"expected a solver label of the scenario, got {_describe(label)}")
        if len(set(labels)) != len(labels):
            fail(file, "solvers", "expected every label once")
        axes.append(("solver", None, labels))

    cells = []
    for index, combo in enumerate(itertools.product(*[values for _, _, values in axes])):
        params, overrides, solver = {}, list(fixed), None
        for (axis, field, _), value in zip(axes, combo):
            params[axis] = value
            if field is None:
                solver = value
            else:
                overrides.append(f"{field}={_yaml_text(value)}")
        cells.append(Cell(index, params, overrides, solver))
    return Sweep(file, name, scenario, fixed, [a for a, _, _ in axes], cells)
