// The pipeline's path steps: the task's path (and its reach), and every solver along it.
#include <cstdio>
#include <optional>

#include "ik/srs_structure.h"
#include "planner/reach_check.h"
#include "planner/run_steps.h"

namespace srsplan::planner {
namespace {

std::string Fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

class PathStep final : public RunStep {
 public:
  const char* name() const override { return "path"; }
  void Run(const RunSpec& spec, RunResults* results, const RunProgress&) const override {
    try {
      results->path = GeneratePath(*spec.model, spec.task, spec.initial_joints);
    } catch (const std::invalid_argument& e) {
      throw RunSpecError("task", e.what());
    }
    std::optional<SrsStructure> srs;
    try {
      srs = ExtractSrsStructure(*spec.model, spec.srs_tolerance_m);
    } catch (const ModelError&) {
      return;  // not an SRS arm: KDL and TRAC-IK still run; the reach check needs the SRS structure
    }
    if (const auto v = FindPointOutOfReach(*spec.model, *srs, results->path)) {
      const Eigen::Vector3d p = results->path.X_BT[static_cast<std::size_t>(v->point)].translation();
      throw RunSpecError("task", "path point " + std::to_string(v->point) + " at (" + Fmt(p.x()) + ", " + Fmt(p.y()) +
                                     ", " + Fmt(p.z()) + ") m is out of the arm's reach: its wrist point would be " +
                                     Fmt(v->distance_m) + " m from the shoulder, the arm spans " + Fmt(v->min_m) +
                                     " to " + Fmt(v->max_m) + " m");
    }
  }
};

class SolveStep final : public RunStep {
 public:
  const char* name() const override { return "solve"; }
  void Run(const RunSpec& spec, RunResults* results, const RunProgress& progress) const override {
    for (std::size_t i = 0; i < results->solvers_run.size(); ++i) {
      const SolverRunSpec& entry = results->solvers_run[i];
      std::unique_ptr<IkSolver> solver;
      try {
        solver = MakeSolver(entry.config, *spec.model);
      } catch (const std::invalid_argument& e) {
        throw RunSpecError("solvers." + entry.label, e.what());
      } catch (const ModelError& e) {
        throw RunSpecError("solvers." + entry.label, e.what());
      }
      PathRunOptions options;
      options.ik = spec.ik;
      if (progress) {
        options.progress = [&progress, &entry](int done, int total) { progress("solve", entry.label, done, total); };
      }
      SolverOutcome o;
      o.label = entry.label;
      o.solver_name = solver->name();
      o.solution = SolvePath(*solver, results->path, spec.initial_joints, options);
      o.metrics = ComputePathMetrics(*spec.model, results->path, o.solution, spec.ik);
      o.q0_search = results->q0_searches[i];
      results->solvers.push_back(std::move(o));
    }
  }
};

}  // namespace

std::unique_ptr<RunStep> MakePathStep() { return std::make_unique<PathStep>(); }
std::unique_ptr<RunStep> MakeSolveStep() { return std::make_unique<SolveStep>(); }

}  // namespace srsplan::planner
