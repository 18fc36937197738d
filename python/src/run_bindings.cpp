// srsplan._core.run_scenario: a scenario run through the scenario library's entry point
// (scenario::RunScenarioFile, what `srsplan run` runs), and the parts of `bench clearance` split by scene
// (bench/clearance_experiment.h).
#include <sstream>

#include <pybind11/stl.h>

#include "app/report.h"
#include "bench/clearance_experiment.h"
#include "bench/plan_benchmark_report.h"
#include "bench/plan_experiment.h"
#include "planner/scenario/scenario_run.h"
#include "python/src/bindings.h"

namespace srsplan::python {

namespace {

py::dict RunScenarioPy(const std::string& path, const std::string& out, bool force, const std::vector<std::string>& solvers,
                       const std::vector<std::string>& overrides, bool simulate, bool progress, bool report) {
  scenario::RunRequest request;
  request.scenario = path;
  request.out = out;
  request.force = force;
  request.force_option = "force=True";
  request.solvers = solvers;
  request.set = overrides;
  request.simulate = simulate;
  request.progress = progress;
  if (report) request.finish_folder = app::WriteRunReport;  // report.html, as `srsplan run` writes it
  scenario::RunOutput output;
  {
    py::gil_scoped_release release;
    output = scenario::RunScenarioFile(request);
  }
  py::dict d;
  d["results"] = FromJson(output.json.dump());
  d["folder"] = output.folder.empty() ? py::object(py::none()) : py::object(py::str(output.folder));
  d["warnings"] = output.warnings;
  return d;
}

py::dict BenchClearancePartPy(const std::string& scenario_path, int scenes, int first_scene, int obstacles_per_scene,
                              unsigned long long seed, const std::vector<std::string>& solvers,
                              const std::vector<std::string>& overrides) {
  bench::ClearanceExperimentRequest request;
  request.scenario = scenario_path;
  request.options.scenes = scenes;
  request.options.first_scene = first_scene;
  request.options.obstacles_per_scene = obstacles_per_scene;
  request.options.seed = seed;
  request.solvers = solvers;
  request.set = overrides;
  nlohmann::json j;
  {
    py::gil_scoped_release release;
    j = bench::RunClearanceExperiment(request).json;
  }
  return FromJson(j.dump());
}

bench::PlanBenchmarkFlags PlanFlags(const py::dict& d) {
  bench::PlanBenchmarkFlags f;
  for (const auto& [key, value] : d) {
    const std::string k = py::str(key);
    const std::string v = py::str(value);
    if (k == "runs") f.runs = v;
    else if (k == "rrtconnect_runs") f.rrtconnect_runs = v;
    else if (k == "projections") f.projections = v;
    else if (k == "planners") f.planners = v;
    else if (k == "time_limit") f.time_limit_s = v;
    else if (k == "optimal_times") f.optimal_times = v;
    else throw py::value_error("bench plan: unknown option '" + k + "'");
  }
  return f;
}

// {'header': the benchmark's first line, 'max_runs': the runs of the largest cell}; checks the scenario and
// the options as `srsplan bench plan` does.
py::dict BenchPlanHeaderPy(const std::string& scenario_path, const std::vector<std::string>& overrides,
                           const py::dict& flags) {
  const bench::PlanBenchmarkOptions o = bench::ParsePlanBenchmarkFlags(PlanFlags(flags));
  const scenario::ScenarioPlan plan = bench::LoadPlanBenchmarkScenario(scenario_path, overrides);
  py::dict d;
  d["header"] = bench::PlanBenchmarkHeader(plan.runs.front(), o);
  d["max_runs"] = bench::PlanBenchmarkMaxRuns(o);
  return d;
}

std::string BenchPlanPartPy(const std::string& scenario_path, const std::vector<std::string>& overrides,
                            const py::dict& flags, int first_run, int run_count) {
  bench::PlanBenchmarkOptions o = bench::ParsePlanBenchmarkFlags(PlanFlags(flags));
  o.first_run = first_run;
  o.run_count = run_count;
  py::gil_scoped_release release;
  const scenario::ScenarioPlan plan = bench::LoadPlanBenchmarkScenario(scenario_path, overrides);
  const scenario::Scenario& s = plan.runs.front();
  try {
    return bench::PlanCellsToText(bench::RunPlanBenchmark(s.spec, o, nullptr));
  } catch (const planner::RunSpecError& e) {
    throw scenario::ScenarioError(s.file + ": " + e.field() + ": " + e.what());
  }
}

nlohmann::json ToJson(const py::handle& value) {
  return nlohmann::json::parse(py::str(py::module_::import("json").attr("dumps")(value)).cast<std::string>());
}

}  // namespace

void BindRun(py::module_& m) {
  m.def("run_scenario", &RunScenarioPy, py::arg("path"), py::arg("out"), py::arg("force"), py::arg("solvers"),
        py::arg("overrides"), py::arg("simulate"), py::arg("progress"), py::arg("report"),
        "srsplan.run's C++ half: {'results': metrics.json as Python objects, 'folder': the results folder or None, "
        "'warnings': [...]}.");
  m.def("bench_clearance_part", &BenchClearancePartPy, py::arg("scenario"), py::arg("scenes"), py::arg("first_scene"),
        py::arg("obstacles_per_scene"), py::arg("seed"), py::arg("solvers"), py::arg("overrides"),
        "`srsplan bench clearance --first-scene --json`'s object: scenes first_scene.. of the seed's sequence.");
  m.def(
      "merge_bench_clearance",
      [](const py::list& parts) {
        std::vector<nlohmann::json> in;
        for (const auto& p : parts) in.push_back(ToJson(p));
        return FromJson(bench::MergeClearanceParts(in).dump());
      },
      py::arg("parts"), "`bench clearance --merge`: the parts as the object of one run of all their scenes.");
  m.def(
      "bench_clearance_table", [](const py::handle& result) { return bench::ClearanceTable(ToJson(result)); },
      py::arg("result"), "The table `srsplan bench clearance` prints for such an object.");
  m.def("bench_plan_header", &BenchPlanHeaderPy, py::arg("scenario"), py::arg("overrides"), py::arg("flags"),
        "`srsplan bench plan`'s first line and the runs of its largest cell; flags: runs, rrtconnect_runs, "
        "projections, planners, time_limit, optimal_times (strings, as on the command line).");
  m.def("bench_plan_part", &BenchPlanPartPy, py::arg("scenario"), py::arg("overrides"), py::arg("flags"),
        py::arg("first_run"), py::arg("run_count"),
        "Runs first_run .. first_run + run_count - 1 of every cell of `srsplan bench plan`: the part's cells as text.");
  m.def(
      "merge_bench_plan",
      [](const std::vector<std::string>& parts) {
        std::vector<std::vector<bench::PlanCell>> cells;
        for (const auto& p : parts) cells.push_back(bench::PlanCellsFromText(p));
        std::ostringstream table;
        bench::PrintPlanTable(bench::MergePlanParts(cells), table);
        return table.str();
      },
      py::arg("parts"), "The parts (in run order) merged: the table `srsplan bench plan` prints after its first line.");
}

}  // namespace srsplan::python
