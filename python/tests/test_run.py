"""srsplan.run: the same results as `srsplan run` for the same scenario (its metrics.json), the same
errors, and the results folder when asked for."""

import json

import pytest

import srsplan
from conftest import SCENARIOS, run_cli

CIRCLE = SCENARIOS / "circle.yaml"
SHORT = {"task.cycles": 2, "task.points_per_cycle": 12, "outputs.plots": False}
SHORT_SET = ["task.cycles=2", "task.points_per_cycle=12", "outputs.plots=false"]
TIMING = ("solve_us",)


def without_timing(metrics):
    m = json.loads(json.dumps(metrics))
    for s in m.get("solvers", {}).values():
        for k in TIMING:
            s.pop(k, None)
    return m


def cli_metrics(tmp_path, *args):
    out = tmp_path / "cli"
    sets = [a for s in SHORT_SET for a in ("--set", s)]
    cli = run_cli("run", CIRCLE, "--out", out, *sets, *args)
    assert cli.returncode == 0, cli.stderr
    return json.loads((out / "metrics.json").read_text())


def test_results_equal_the_command_lines(tmp_path):
    expected = cli_metrics(tmp_path, "--solvers", "srs,kdl")
    got = srsplan.run(CIRCLE, overrides=SHORT, solvers=["srs", "kdl"])
    assert sorted(got["solvers"]) == ["kdl", "srs"]
    assert without_timing(got) == without_timing(expected)
    assert got["solvers"]["srs"]["final_drift_rad"] <= 1e-9  # the paper's result, as the CLI measures it
    assert got["solvers"]["kdl"]["final_drift_rad"] > 1e-3


def test_the_folder_is_written_when_out_is_given(tmp_path):
    out = tmp_path / "py"
    got = srsplan.run(str(CIRCLE), out=out, overrides=SHORT_SET, solvers="srs")
    assert json.loads((out / "metrics.json").read_text()) == got
    assert (out / "trajectory_srs.csv").is_file()
    assert "THREE" in (out / "report.html").read_text()  # the same folder as `srsplan run`: the report too
    bare = tmp_path / "bare"
    srsplan.run(str(CIRCLE), out=bare, overrides=SHORT_SET, solvers="srs", report=False)
    assert (bare / "metrics.json").is_file() and not (bare / "report.html").exists()
    with pytest.raises(RuntimeError, match=r"already exists \(pass force=True to replace it\)"):
        srsplan.run(CIRCLE, out=out, overrides=SHORT, solvers="srs")
    again = srsplan.run(CIRCLE, out=out, overrides=SHORT, solvers="srs", force=True)
    assert without_timing(again) == without_timing(got)


def test_a_bad_field_is_the_command_lines_error(tmp_path):
    cli = run_cli("run", CIRCLE, "--out", tmp_path / "cli", "--set", "task.radius_m=-0.1")
    assert cli.returncode == 1
    out = tmp_path / "py"
    with pytest.raises(srsplan.ScenarioError) as e:
        srsplan.run(CIRCLE, out=out, overrides={"task.radius_m": -0.1})
    assert "srsplan: error: " + str(e.value) == cli.stderr.strip()
    assert e.value.file == str(CIRCLE)
    assert e.value.field == "task.radius_m"
    assert not out.exists()
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".py")] == []  # no staging folder left


def test_unknown_keys_and_solvers_are_refused(tmp_path):
    with pytest.raises(srsplan.ScenarioError, match=r"task.no_such_key: unknown key") as e:
        srsplan.run(CIRCLE, overrides={"task.no_such_key": 1})
    assert e.value.field == "task.no_such_key"
    with pytest.raises(srsplan.ScenarioError, match="'nope' is neither a solver of"):
        srsplan.run(CIRCLE, solvers=["nope"])
    with pytest.raises(srsplan.ScenarioError, match="cannot read the scenario file"):
        srsplan.run(tmp_path / "missing.yaml")


def test_an_error_only_the_run_finds_names_the_field(tmp_path):
    # A circle too large for the arm: the reach check of the run's path step, not the loader.
    cli = run_cli("run", CIRCLE, "--out", tmp_path / "cli", "--set", "task.radius_m=2.0")
    assert cli.returncode == 1
    with pytest.raises(srsplan.ScenarioError) as e:
        srsplan.run(CIRCLE, overrides={"task.radius_m": 2.0})
    assert "srsplan: error: " + str(e.value) == cli.stderr.strip()
    assert e.value.file == str(CIRCLE) and e.value.field.startswith("task")
