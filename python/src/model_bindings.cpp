// srsplan.RobotModel and the module's exceptions.
#include <cmath>

#include <pybind11/stl.h>

#include "planner/scenario/srs_report.h"
#include "planner/scenario/robot_args.h"
#include "planner/scenario/scenario_error.h"
#include "ik/kinematics.h"
#include "python/src/arrays.h"
#include "python/src/bindings.h"

namespace srsplan::python {

namespace {

std::string JoinPath(const std::vector<std::string>& folders) {
  std::string out;
  for (const auto& f : folders) {
    if (f.find(':') != std::string::npos) {
      throw py::value_error("package_path: '" + f + "': a folder name with ':' cannot be searched");
    }
    out += (out.empty() ? "" : ":") + f;
  }
  return out;
}

PyRobotModel FromUrdf(const std::string& path, const std::optional<std::string>& base, const std::optional<std::string>& tip,
                      const std::vector<std::string>& package_path, const std::optional<double>& srs_tolerance_mm) {
  scenario::RobotArgs args;
  args.urdf = path;
  args.base_link = base.value_or("");
  args.tip_link = tip.value_or("");
  args.package_path = JoinPath(package_path);
  if (srs_tolerance_mm) {
    if (!(std::isfinite(*srs_tolerance_mm) && *srs_tolerance_mm > 0)) {
      throw py::value_error("srs_tolerance_mm: expected a positive number, got " + std::to_string(*srs_tolerance_mm));
    }
    args.srs_tolerance_mm = *srs_tolerance_mm;
  }
  PyRobotModel m;
  {
    py::gil_scoped_release release;  // meshes load for a while
    m.model = std::make_shared<const RobotModel>(scenario::LoadRobot(args, scenario::RobotArgsContext::kPython));
  }
  m.urdf = path;
  m.srs_tolerance_mm = args.srs_tolerance_mm;
  return m;
}

DoubleArray Vector(const Eigen::VectorXd& v) {
  DoubleArray a(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) a.mutable_data()[i] = v[i];
  return a;
}

// q as (n,) or (N, n): the number of configurations (0 for a single one) and the data.
struct Joints {
  DoubleArray array;
  py::ssize_t count{0};
  bool batch{false};
};
Joints ReadJoints(const RobotModel& model, const py::handle& q, const char* name) {
  const py::ssize_t n = model.num_joints();
  int which = 0;
  Joints j;
  j.array = ReadArray(q, name, {{n}, {-1, n}}, &which);
  j.batch = which == 1;
  j.count = j.batch ? j.array.shape(0) : 1;
  return j;
}

py::array ForwardKinematicsPy(const PyRobotModel& m, const py::handle& q) {
  const RobotModel& model = *m.model;
  const Joints j = ReadJoints(model, q, "q");
  const int n = model.num_joints();
  py::array_t<double> out = j.batch ? py::array_t<double>({j.count, py::ssize_t{4}, py::ssize_t{4}})
                                    : py::array_t<double>({py::ssize_t{4}, py::ssize_t{4}});
  double* o = out.mutable_data();
  const double* in = j.array.data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t k = 0; k < j.count; ++k) {
      const Eigen::Isometry3d X = ForwardKinematics(model, Eigen::Map<const Eigen::VectorXd>(in + k * n, n));
      for (int r = 0; r < 4; ++r) {
        for (int c = 0; c < 4; ++c) o[16 * k + 4 * r + c] = X.matrix()(r, c);
      }
    }
  }
  return out;
}

py::array JacobianPy(const PyRobotModel& m, const py::handle& q) {
  const RobotModel& model = *m.model;
  const Joints j = ReadJoints(model, q, "q");
  const int n = model.num_joints();
  py::array_t<double> out = j.batch ? py::array_t<double>({j.count, py::ssize_t{6}, py::ssize_t{n}})
                                    : py::array_t<double>({py::ssize_t{6}, py::ssize_t{n}});
  double* o = out.mutable_data();
  const double* in = j.array.data();
  {
    py::gil_scoped_release release;
    Jacobian J(6, n);
    for (py::ssize_t k = 0; k < j.count; ++k) {
      GeometricJacobian(model, Eigen::Map<const Eigen::VectorXd>(in + k * n, n), &J);
      for (int r = 0; r < 6; ++r) {
        for (int c = 0; c < n; ++c) o[6 * n * k + n * r + c] = J(r, c);
      }
    }
  }
  return out;
}

}  // namespace

void BindErrors(py::module_& m) {
  static py::exception<ModelError> model_error(m, "ModelError", PyExc_ValueError);
  model_error.doc() = "A robot description that cannot be loaded or does not fit what is asked of it (the message "
                      "names the file, the element and what was expected).";
  static py::exception<scenario::ScenarioError> scenario_error(m, "ScenarioError", PyExc_ValueError);
  scenario_error.doc() = "An invalid scenario or sweep file, or an invalid option given as it would be in one. The "
                         "message is the command line's (`file: field: what was expected`); `file` and `field` "
                         "hold its parts (None when the error is not about one field of one file).";
  scenario_error.attr("file") = py::none();
  scenario_error.attr("field") = py::none();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ModelError& e) {
      model_error(e.what());
    } catch (const scenario::ScenarioError& e) {
      py::object error = py::handle(scenario_error)(e.what());  // an instance (operator() would only raise)
      if (!e.file().empty()) {
        error.attr("file") = e.file();
        error.attr("field") = e.field();
      }
      PyErr_SetObject(scenario_error.ptr(), error.ptr());
    }
  });
}

void BindModel(py::module_& m) {
  py::class_<PyRobotModel>(m, "RobotModel", "An immutable serial chain loaded from a URDF (joints, limits, shapes).")
      .def_static("from_urdf", &FromUrdf, py::arg("path"), py::arg("base") = py::none(), py::arg("tip") = py::none(),
                  py::arg("package_path") = std::vector<std::string>{}, py::arg("srs_tolerance_mm") = py::none(),
                  "Loads the chain from `base` (default: the URDF's root) to `tip` (default: the single leaf). "
                  "`package_path`: folders searched for package:// URIs before ROS_PACKAGE_PATH. "
                  "`srs_tolerance_mm`: how far axes that must meet may miss for the arm to count as SRS "
                  "(default 0.1). Raises ModelError naming the file and the problem.")
      .def_property_readonly("name", [](const PyRobotModel& r) { return r.model->name(); })
      .def_property_readonly("urdf", [](const PyRobotModel& r) { return r.urdf; }, "The URDF file as given.")
      .def_property_readonly("base_link", [](const PyRobotModel& r) { return r.model->base_link(); })
      .def_property_readonly("tip_link", [](const PyRobotModel& r) { return r.model->tip_link(); })
      .def_property_readonly("num_joints", [](const PyRobotModel& r) { return r.model->num_joints(); })
      .def_property_readonly("srs_tolerance_mm", [](const PyRobotModel& r) { return r.srs_tolerance_mm; })
      .def_property_readonly(
          "joint_names",
          [](const PyRobotModel& r) {
            std::vector<std::string> names;
            for (const Joint& j : r.model->joints()) names.push_back(j.name);
            return names;
          },
          "Movable joints, base to tip.")
      .def_property_readonly("lower", [](const PyRobotModel& r) { return Vector(r.model->lower_limits()); },
                             "Lower joint limits (rad), a new array.")
      .def_property_readonly("upper", [](const PyRobotModel& r) { return Vector(r.model->upper_limits()); },
                             "Upper joint limits (rad), a new array.")
      .def_property_readonly(
          "srs",
          [](const PyRobotModel& r) {
            return FromJson(scenario::SrsReportJson(scenario::CheckSrs(*r.model, r.srs_tolerance_mm, scenario::RobotArgsContext::kPython)).dump());
          },
          "The SRS check as `srsplan model --json` reports it: is_srs, tolerance_mm, error, lengths_m (l1..l4), "
          "sign, offsets_mm, paper_frame.")
      .def("forward_kinematics", &ForwardKinematicsPy, py::arg("q"),
           "Pose of the tip in the base frame: q of shape (n,) gives a 4x4 array, (N, n) gives (N, 4, 4). Joint "
           "angles in rad (URDF convention).")
      .def("jacobian", &JacobianPy, py::arg("q"),
           "Geometric Jacobian of the tip origin in the base frame: rows 0-2 linear, 3-5 angular velocity; q of "
           "shape (n,) gives 6 x n, (N, n) gives (N, 6, n).")
      .def("__repr__", [](const PyRobotModel& r) {
        return "RobotModel('" + r.model->name() + "', " + std::to_string(r.model->num_joints()) + " joints, '" +
               r.model->base_link() + "' -> '" + r.model->tip_link() + "')";
      });
}

}  // namespace srsplan::python
