// srsplan._core.run_scenario: a scenario run through the C++ entry point (app::RunScenarioFile, the
// command line's run without its printing), and the parts of `bench clearance` split by scene. The only
// file of the module that runs scenarios: re-pointed here when the scenario library moves below app.
#include <pybind11/stl.h>

#include "app/bench_clearance_command.h"
#include "app/run_command.h"
#include "python/src/bindings.h"

namespace srsplan::python {

namespace {

py::dict RunScenarioPy(const std::string& path, const std::string& out, bool force, const std::vector<std::string>& solvers,
                       const std::vector<std::string>& overrides, bool simulate, bool progress) {
  app::RunRequest request;
  request.scenario = path;
  request.out = out;
  request.force = force;
  request.solvers = solvers;
  request.set = overrides;
  request.simulate = simulate;
  request.progress = progress;
  app::RunOutput output;
  {
    py::gil_scoped_release release;
    output = app::RunScenarioFile(request);
  }
  py::dict d;
  d["results"] = FromJson(output.results.dump());
  d["folder"] = output.folder.empty() ? py::object(py::none()) : py::object(py::str(output.folder));
  d["warnings"] = output.warnings;
  return d;
}

py::dict BenchClearancePartPy(const std::string& scenario, int scenes, int first_scene, int obstacles_per_scene,
                              unsigned long long seed, const std::vector<std::string>& solvers,
                              const std::vector<std::string>& overrides) {
  app::BenchClearanceArgs args;
  args.scenario = scenario;
  args.scenes = scenes;
  args.first_scene = first_scene;
  args.obstacles_per_scene = obstacles_per_scene;
  args.seed = seed;
  for (const auto& s : solvers) args.solvers += (args.solvers.empty() ? "" : ",") + s;
  args.set = overrides;
  nlohmann::json j;
  {
    py::gil_scoped_release release;
    j = app::BenchClearancePart(args);
  }
  return FromJson(j.dump());
}

nlohmann::json ToJson(const py::handle& value) {
  return nlohmann::json::parse(py::str(py::module_::import("json").attr("dumps")(value)).cast<std::string>());
}

}  // namespace

void BindRun(py::module_& m) {
  m.def("run_scenario", &RunScenarioPy, py::arg("path"), py::arg("out"), py::arg("force"), py::arg("solvers"),
        py::arg("overrides"), py::arg("simulate"), py::arg("progress"),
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
        return FromJson(app::MergeBenchClearance(in).dump());
      },
      py::arg("parts"), "`bench clearance --merge`: the parts as the object of one run of all their scenes.");
  m.def(
      "bench_clearance_table", [](const py::handle& result) { return app::BenchClearanceTable(ToJson(result)); },
      py::arg("result"), "The table `srsplan bench clearance` prints for such an object.");
}

}  // namespace srsplan::python
