#pragma once
// The pieces of the srsplan._core module, one Bind function per file; module.cpp calls them in order.

#include <memory>
#include <string>

#include <pybind11/pybind11.h>

#include "ik/robot_model.h"

namespace srsplan::python {

namespace py = pybind11;

/** A loaded robot as Python holds it: the immutable model (shared with every solver and scene made from
 *  it, so it outlives them) and how it was loaded. */
struct PyRobotModel {
  std::shared_ptr<const RobotModel> model;
  std::string urdf;
  double srs_tolerance_mm{0.1};
};

/** Exceptions: srsplan.ModelError, srsplan.ScenarioError (with file and field), and the translators
 *  from the C++ errors. */
void BindErrors(py::module_& m);
void BindModel(py::module_& m);
void BindSolvers(py::module_& m);
void BindScene(py::module_& m);
void BindRun(py::module_& m);

/** The JSON text as Python objects (json.loads). */
py::object FromJson(const std::string& text);

}  // namespace srsplan::python
