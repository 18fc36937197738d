// srsplan.solver_names, srsplan._core.make_solver and Solver (solve, solve_batch).
#include <mutex>

#include <pybind11/stl.h>

#include "planner/scenario/scenario_loader.h"
#include "ik/solver_registry.h"
#include "python/src/arrays.h"
#include "python/src/bindings.h"
#include "python/src/solve_batch.h"

namespace srsplan::python {

namespace {

/** A solver with the model it was made for (kept alive) and its tolerances. solve() reuses one workspace
 *  (a TRAC-IK workspace owns a helper thread: never one per solve) under a mutex. */
struct PySolver {
  std::shared_ptr<const RobotModel> model;
  std::unique_ptr<IkSolver> solver;
  IkOptions options;
  std::mutex mutex;
  std::unique_ptr<IkWorkspace> workspace;
};

/** One solve's answer. */
struct PyIkResult {
  IkStatus status{IkStatus::kNoConvergence};
  DoubleArray q;
  double position_error_m{0};
  double rotation_error_rad{0};
  int iterations{0};
  double solve_time_s{0};
  std::string reason;
};

/** A batch's answers, one entry per pose. */
struct PyBatchResult {
  py::array q, status, position_error_m, rotation_error_rad, iterations, solve_time_s;
  int threads{1};
};

std::unique_ptr<PySolver> MakeSolverPy(const PyRobotModel& model, const std::string& name, const std::string& options_json,
                                       const std::string& tolerances_json) {
  const scenario::SolverOptions parsed =
      scenario::ParseSolverOptions(*model.model, 1e-3 * model.srs_tolerance_mm, name, options_json, tolerances_json,
                              "make_solver('" + name + "')");
  auto s = std::make_unique<PySolver>();
  s->model = model.model;
  s->options = parsed.ik;
  s->solver = MakeSolver(parsed.entry.config, *s->model);
  s->workspace = s->solver->MakeWorkspace();
  return s;
}

// The seeds of `n` poses: None (zeros), one joint vector for all, or one per pose.
DoubleArray ReadSeeds(const py::handle& seeds, int joints, py::ssize_t n, std::int64_t* rows) {
  if (seeds.is_none()) {
    DoubleArray zeros(joints);
    std::fill(zeros.mutable_data(), zeros.mutable_data() + joints, 0.0);
    *rows = 1;
    return zeros;
  }
  int which = 0;
  DoubleArray a = ReadArray(seeds, "seeds", {{joints}, {n, joints}}, &which);
  *rows = which == 0 ? 1 : n;
  return a;
}

PyIkResult SolvePy(PySolver& s, const py::handle& pose, const py::handle& seed) {
  const int joints = s.model->num_joints();
  const DoubleArray p = ReadArray(pose, "pose", {{4, 4}});
  const Eigen::Isometry3d X = ReadPose(p.data(), "pose");
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(joints);
  if (!seed.is_none()) {
    const DoubleArray q = ReadArray(seed, "seed", {{joints}});
    theta = Eigen::Map<const Eigen::VectorXd>(q.data(), joints);
  }
  IkResult r;
  {
    py::gil_scoped_release release;
    const std::lock_guard<std::mutex> lock(s.mutex);
    s.solver->Solve(X, theta, s.options, *s.workspace, &r);
  }
  PyIkResult out;
  out.status = r.status;
  out.q = DoubleArray(joints);
  for (int k = 0; k < joints; ++k) out.q.mutable_data()[k] = k < r.q.size() ? r.q[k] : 0.0;
  out.position_error_m = r.position_error_m;
  out.rotation_error_rad = r.rotation_error_rad;
  out.iterations = r.iterations;
  out.solve_time_s = r.solve_time_s;
  out.reason = r.reason;
  return out;
}

PyBatchResult SolveBatchPy(PySolver& s, const py::handle& poses, const py::handle& seeds, int threads) {
  if (threads < 0) throw py::value_error("threads: expected 0 (one per core) or a positive number, got " + std::to_string(threads));
  const int joints = s.model->num_joints();
  const DoubleArray p = ReadArray(poses, "poses", {{-1, 4, 4}});
  const py::ssize_t n = p.shape(0);
  std::vector<Eigen::Isometry3d> X(static_cast<std::size_t>(n));
  for (py::ssize_t i = 0; i < n; ++i) X[static_cast<std::size_t>(i)] = ReadPose(p.data() + 16 * i, "poses[" + std::to_string(i) + "]");
  BatchInput in;
  in.poses = &X;
  const DoubleArray seed_array = ReadSeeds(seeds, joints, n, &in.seed_rows);
  in.seeds = seed_array.data();

  py::array_t<double> q({n, py::ssize_t{joints}});
  py::array_t<std::int8_t> status(n);
  py::array_t<double> pos(n), rot(n), time(n);
  py::array_t<std::int32_t> iterations(n);
  BatchOutput out{q.mutable_data(), status.mutable_data(), pos.mutable_data(), rot.mutable_data(), iterations.mutable_data(),
                  time.mutable_data()};
  // Ctrl-C (any signal with a Python handler that raises) stops the batch: the calling thread takes the
  // GIL between blocks to run the signal handlers.
  in.keep_going = [] {
    py::gil_scoped_acquire acquire;
    return PyErr_CheckSignals() == 0;
  };
  PyBatchResult r;
  if (n > 0) {
    {
      py::gil_scoped_release release;
      r.threads = SolveBatch(*s.solver, s.options, in, out, threads);
    }
    if (r.threads == 0) throw py::error_already_set();  // the handler's exception (KeyboardInterrupt)
  }
  r.q = q;
  r.status = status;
  r.position_error_m = pos;
  r.rotation_error_rad = rot;
  r.iterations = iterations;
  r.solve_time_s = time;
  return r;
}

}  // namespace

void BindSolvers(py::module_& m) {
  py::enum_<IkStatus>(m, "IkStatus", py::arithmetic(), "Outcome of one solve (values as in status arrays).")
      .value(to_string(IkStatus::kSolved), IkStatus::kSolved)
      .value(to_string(IkStatus::kOutOfReach), IkStatus::kOutOfReach)
      .value(to_string(IkStatus::kNoConvergence), IkStatus::kNoConvergence)
      .value(to_string(IkStatus::kNoCandidateInLimits), IkStatus::kNoCandidateInLimits)
      .value(to_string(IkStatus::kTimeout), IkStatus::kTimeout)
      .value(to_string(IkStatus::kInvalidInput), IkStatus::kInvalidInput);

  m.def("solver_names", &SolverNames, "Every registered solver name, in the registry's order.");
  m.def(
      "solver_summaries",
      [] {
        std::vector<std::pair<std::string, std::string>> out;
        for (const auto& s : RegisteredSolvers()) out.emplace_back(s.name, s.summary);
        return out;
      },
      "(name, one-line summary) of every registered solver.");

  py::class_<PyIkResult>(m, "IkResult", "One solve's answer; errors are Eq. (40)'s at q by the model's FK.")
      .def_readonly("status", &PyIkResult::status)
      .def_readonly("q", &PyIkResult::q, "Joint angles (rad, URDF convention); the best iterate when not solved.")
      .def_readonly("position_error_m", &PyIkResult::position_error_m)
      .def_readonly("rotation_error_rad", &PyIkResult::rotation_error_rad)
      .def_readonly("iterations", &PyIkResult::iterations)
      .def_readonly("solve_time_s", &PyIkResult::solve_time_s)
      .def_readonly("reason", &PyIkResult::reason, "Why, for a status other than solved.")
      .def_property_readonly("solved", [](const PyIkResult& r) { return r.status == IkStatus::kSolved; })
      .def("__repr__", [](const PyIkResult& r) {
        return std::string("IkResult(status=") + to_string(r.status) + ", position_error_m=" +
               std::to_string(r.position_error_m) + ", iterations=" + std::to_string(r.iterations) + ")";
      });

  py::class_<PyBatchResult>(m, "BatchResult", "A batch's answers: arrays with one entry per pose.")
      .def_readonly("q", &PyBatchResult::q, "(N, n) joint angles (rad).")
      .def_readonly("status", &PyBatchResult::status, "(N,) int8 IkStatus values.")
      .def_readonly("position_error_m", &PyBatchResult::position_error_m)
      .def_readonly("rotation_error_rad", &PyBatchResult::rotation_error_rad)
      .def_readonly("iterations", &PyBatchResult::iterations, "(N,) int32.")
      .def_readonly("solve_time_s", &PyBatchResult::solve_time_s)
      .def_readonly("threads", &PyBatchResult::threads, "Threads the batch ran on.")
      .def_property_readonly("solved", [](const PyBatchResult& r) {
        return py::module_::import("numpy").attr("equal")(r.status, static_cast<int>(IkStatus::kSolved));
      }, "(N,) bool: status == solved.")
      .def("__len__", [](const PyBatchResult& r) { return r.status.shape(0); });

  py::class_<PySolver>(m, "Solver", "An IK solver made by make_solver; immutable, reusable from any thread.")
      .def_property_readonly("name", [](const PySolver& s) { return s.solver->name(); }, "Its registered name.")
      .def_property_readonly("position_tolerance_m", [](const PySolver& s) { return s.options.position_tolerance_m; })
      .def_property_readonly("rotation_tolerance_rad", [](const PySolver& s) { return s.options.rotation_tolerance_rad; })
      .def("solve", &SolvePy, py::arg("pose"), py::arg("seed") = py::none(),
           "Solves for the 4x4 tip pose (base frame) from `seed` (initial joints, rad; default zeros). Raises "
           "ValueError for a wrong shape or dtype, NaN or inf, or a pose that is not a rigid transform.")
      .def("solve_batch", &SolveBatchPy, py::arg("poses"), py::arg("seeds") = py::none(), py::arg("threads") = 0,
           "Solves (N, 4, 4) poses from `seeds` ((N, n), one (n,) for all, or None for zeros) on `threads` threads "
           "(0 = one per core), each with its own workspace, with the GIL released. Answers do not depend on "
           "the number of threads.")
      .def("__repr__", [](const PySolver& s) { return "Solver('" + s.solver->name() + "')"; });

  m.def("_make_solver", &MakeSolverPy, py::arg("model"), py::arg("name"), py::arg("options_json"),
        py::arg("tolerances_json"), "make_solver's C++ half: the options as JSON, read by the scenario field table.");
}

}  // namespace srsplan::python
