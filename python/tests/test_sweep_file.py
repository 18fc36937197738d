"""Sweep files: the cells of a grid, the seeds axis, and bad files refused naming the file and field."""

import pytest

import srsplan
from srsplan import _sweep_file, sweep
from conftest import SCENARIOS
from sweep_cases import CELLS, SWEEP, run_module, write_sweep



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
