// srsplan._core.run_scenario: a scenario run through the scenario library's entry point
// (scenario::RunScenarioFile, what `srsplan run` runs), and the parts of `bench clearance` split by scene
// (bench/clearance_experiment.h).
#include <pybind11/stl.h>

#include "app/report.h"
#include "bench/clearance_experiment.h"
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
}

}  // namespace srsplan::python
