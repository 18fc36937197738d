// srsplan._core.run_scenario: a scenario run through the C++ entry point (app::RunScenarioFile, the
// command line's run without its printing). The only file of the module that runs scenarios: re-pointed
// here when the scenario library moves below app.
#include <pybind11/stl.h>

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

}  // namespace

void BindRun(py::module_& m) {
  m.def("run_scenario", &RunScenarioPy, py::arg("path"), py::arg("out"), py::arg("force"), py::arg("solvers"),
        py::arg("overrides"), py::arg("simulate"), py::arg("progress"),
        "srsplan.run's C++ half: {'results': metrics.json as Python objects, 'folder': the results folder or None, "
        "'warnings': [...]}.");
}

}  // namespace srsplan::python
