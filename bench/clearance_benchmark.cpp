#include "bench/clearance_benchmark.h"

#include <random>
#include <stdexcept>
#include <utility>

#include "planner/cancel.h"
#include "planner/random_scene.h"
#include "planner/run_results.h"
#include "planner/run_steps.h"

namespace srsplan::bench {

ClearanceBenchmarkResult RunClearanceBenchmark(const planner::RunSpec& file_spec, const ClearanceBenchmarkOptions& options,
                                               const std::function<void(int, int)>& progress) {
  if (file_spec.kind() != planner::RunKind::kPath) {
    throw std::invalid_argument("the clearance benchmark runs path tasks (not a plan)");
  }
  planner::RunSpec spec = file_spec;  // the scene's own obstacles and settings stay; random ones are added per scene
  if (!spec.scene) spec.scene = planner::SceneSpec{};
  if (auto problem = planner::Validate(spec)) throw planner::RunSpecError(problem->field, problem->message);

  // The path and the scene of the file, once: the start checked, the geometry reused by every scene.
  planner::RunResults base;
  base.solvers_run = spec.solvers;
  base.q0_searches.resize(spec.solvers.size());
  planner::MakePathStep()->Run(spec, &base, {});
  planner::MakeSceneStep()->Run(spec, &base, {});
  // The solvers with a fixed q0 trace the path once: their answers do not depend on the scene.
  planner::RunResults fixed;
  fixed.path = base.path;
  for (const auto& entry : spec.solvers) {
    if (!entry.q0_auto) fixed.solvers_run.push_back(entry);
  }
  fixed.q0_searches.resize(fixed.solvers_run.size());
  planner::MakeSolveStep()->Run(spec, &fixed, {});

  ClearanceBenchmarkResult out;
  out.scenes = options.scenes;
  for (const auto& entry : spec.solvers) {
    ClearanceTally tally;
    tally.label = entry.label;
    out.solvers.push_back(std::move(tally));
  }
  std::mt19937_64 rng(options.seed);
  const std::vector<Obstacle> own = spec.scene->obstacles;
  for (int k = 0; k < options.first_scene; ++k) {  // the scenes of the parts before this one
    planner::DrawRandomObstacles(*spec.model, *base.geometry, base.path, spec.initial_joints, options.obstacles_per_scene, rng);
  }
  for (int k = 0; k < options.scenes; ++k) {
    if (progress) progress(k + 1, options.scenes);
    planner::RunSpec scene_spec = spec;
    const std::vector<Obstacle> random = planner::DrawRandomObstacles(*spec.model, *base.geometry, base.path,
                                                                      spec.initial_joints, options.obstacles_per_scene, rng);
    out.short_placements += options.obstacles_per_scene - static_cast<int>(random.size());
    scene_spec.scene->obstacles = own;
    scene_spec.scene->obstacles.insert(scene_spec.scene->obstacles.end(), random.begin(), random.end());
    // This scene's world (the run's scene step); `q0: auto` searches in it, the fixed solvers reuse their paths.
    planner::RunResults r;
    r.path = base.path;
    for (const auto& entry : spec.solvers) {
      if (entry.q0_auto) r.solvers_run.push_back(entry);
    }
    r.q0_searches.resize(r.solvers_run.size());
    r.geometry = std::make_unique<const RobotGeometry>(*base.geometry);
    planner::MakeSceneStep()->Run(scene_spec, &r, {});
    planner::MakeQ0SearchStep()->Run(scene_spec, &r, {});
    planner::MakeSolveStep()->Run(scene_spec, &r, {});
    for (const auto& o : fixed.solvers) r.solvers.push_back(o);
    planner::MakeClearanceStep()->Run(scene_spec, &r, {});
    if (planner::CancelRequested(spec.cancel)) {  // the steps stopped early: their results are partial
      out.cancelled = true;
      return out;
    }
    for (auto& t : out.solvers) {
      for (const auto& o : r.solvers) {
        if (o.label != t.label) continue;
        const bool start_free = !o.start_motion || o.start_motion->status == MotionStatus::kFree;
        const bool free = o.clearance->collision_points == 0 && start_free && o.metrics.failures == 0;
        t.free += free ? 1 : 0;
        t.sum_min_clearance_m += o.clearance->min_clearance_m;
        t.sum_min_elbow_clearance_m += o.clearance->min_elbow_clearance_m;
        t.free_per_scene.push_back(free);
        t.min_clearance_m.push_back(o.clearance->min_clearance_m);
        t.min_elbow_clearance_m.push_back(o.clearance->min_elbow_clearance_m);
      }
    }
  }
  out.path = base.path;
  out.geometry = std::move(base.geometry);
  for (const auto& o : fixed.solvers) {
    for (const auto& p : o.solution.points) out.configurations.push_back(p.q);
  }
  return out;
}

}  // namespace srsplan::bench
