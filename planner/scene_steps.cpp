// The pipeline's scene steps: the world of obstacles, `q0: auto`, and every path's clearance.
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "planner/cancel.h"
#include "planner/run_steps.h"

namespace srsplan::planner {
namespace {

std::string Mm(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f mm", 1e3 * m);
  return buf;
}

class SceneStep final : public RunStep {
 public:
  const char* name() const override { return "scene"; }
  void Run(const RunSpec& spec, RunResults* results, const RunProgress&) const override {
    if (!spec.scene) return;
    try {
      // A caller running many scenes with one robot may hand the geometry in.
      if (!results->geometry) {
        RobotGeometryOptions options;
        options.srs_tolerance_m = spec.srs_tolerance_m;  // the elbow links of an arm SRS within the run's tolerance
        results->geometry = std::make_unique<const RobotGeometry>(RobotGeometry::FromModel(*spec.model, options));
      }
    } catch (const ModelError& e) {
      throw RunSpecError("robot.urdf", e.what());
    }
    try {
      results->world = std::make_unique<const CollisionWorld>(*spec.model, *results->geometry, spec.scene->obstacles,
                                                              spec.scene->world);
    } catch (const ModelError& e) {
      throw RunSpecError("scene", e.what());
    }
    // The start must be free: every solver starts there.
    const CollisionWorld& world = *results->world;
    auto ws = world.MakeWorkspace();
    ClearanceResult c;
    world.Evaluate(spec.initial_joints, *ws, &c);
    if (c.obstacle_collision) {
      const std::string link = results->geometry->link(c.closest_link).name;
      const std::string obstacle = world.obstacles()[static_cast<std::size_t>(c.closest_obstacle)].name;
      throw RunSpecError("initial_joints", "the start configuration is in collision: link '" + link +
                                               "' is " + Mm(c.min_clearance_m) + " from obstacle '" + obstacle +
                                               "' (penetration " + Mm(c.penetration_depth_m) + ", margin " +
                                               Mm(spec.scene->world.clearance_margin_m) + ")");
    }
    if (c.self_collision) {
      throw RunSpecError("initial_joints", "the start configuration collides with itself: links '" +
                                               results->geometry->link(c.self.link_a).name + "' and '" +
                                               results->geometry->link(c.self.link_b).name + "'");
    }
  }
};

class Q0SearchStep final : public RunStep {
 public:
  const char* name() const override { return "q0_search"; }
  void Run(const RunSpec& spec, RunResults* results, const RunProgress& progress) const override {
    for (std::size_t i = 0; i < results->solvers_run.size(); ++i) {
      SolverRunSpec& entry = results->solvers_run[i];
      if (!entry.q0_auto) continue;
      if (CancelRequested(spec.cancel)) return;
      if (!results->world) throw std::logic_error("q0_search: `q0: auto` without a scene (Validate refuses it)");
      if (progress) progress("q0_search", entry.label, 0, 1);
      results->q0_searches[i] = SearchQ0ForClearance(entry.config, *spec.model, results->path, spec.initial_joints,
                                                     spec.ik, *results->world, spec.scene->q0_search);
      if (progress) progress("q0_search", entry.label, 1, 1);
      entry.config.srs.q0 = results->q0_searches[i]->q0;
      entry.q0_auto = false;
    }
  }
};

class ClearanceStep final : public RunStep {
 public:
  const char* name() const override { return "clearance"; }
  void Run(const RunSpec& spec, RunResults* results, const RunProgress& progress) const override {
    if (!results->world) return;
    auto ws = results->world->MakeWorkspace();
    std::vector<Eigen::VectorXd> qs;
    for (SolverOutcome& o : results->solvers) {
      if (CancelRequested(spec.cancel)) return;
      if (progress) progress("clearance", o.label, 0, 1);
      qs.clear();
      for (const auto& p : o.solution.points) qs.push_back(p.q);
      if (qs.empty()) continue;  // a plan that found no path
      o.clearance = CheckTrajectory(*results->world, qs, spec.scene->check, *ws);
      {
        MotionCheckOptions motion = spec.scene->check.motion;
        motion.include_end = false;  // the first point is CheckTrajectory's
        MotionCheckResult start;
        CheckMotion(*results->world, spec.initial_joints, qs.front(), motion, *ws, &start);
        o.start_motion = std::move(start);
      }
      if (progress) progress("clearance", o.label, 1, 1);
    }
  }
};

}  // namespace

std::unique_ptr<RunStep> MakeSceneStep() { return std::make_unique<SceneStep>(); }
std::unique_ptr<RunStep> MakeQ0SearchStep() { return std::make_unique<Q0SearchStep>(); }
std::unique_ptr<RunStep> MakeClearanceStep() { return std::make_unique<ClearanceStep>(); }

}  // namespace srsplan::planner
