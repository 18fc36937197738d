// srsplan._core: the C++ libraries for Python (the srsplan package re-exports it; see
// python/srsplan/__init__.py and docs/python.md).
#include "python/src/bindings.h"

namespace srsplan::python {

py::object FromJson(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

}  // namespace srsplan::python

PYBIND11_MODULE(_core, m) {
  m.doc() = "srsplan's C++ libraries: robot models, IK solvers (single and batched), scene clearance, runs.";
  srsplan::python::BindErrors(m);
  srsplan::python::BindModel(m);
  srsplan::python::BindSolvers(m);
  srsplan::python::BindScene(m);
  srsplan::python::BindRun(m);
}
