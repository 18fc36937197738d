#include "app/bench_clearance_command.h"

#include <cstdio>
#include <random>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "planner/scenario/atomic_file.h"
#include "planner/scenario/machine_info.h"
#include "planner/scenario/scenario_loader.h"
#include "planner/random_scene.h"
#include "planner/run_pipeline.h"
#include "scene/query_timing.h"

namespace srsplan::app {

using namespace srsplan::scenario;  // the scenario library: loading, results files

namespace {

struct Tally {
  std::string label;
  int free{0};
  double sum_min{0}, sum_elbow{0};
};


}  // namespace

int RunBenchClearance(const BenchClearanceArgs& args) {
  if (args.scenes <= 0) throw std::invalid_argument("--random-obstacles: expected a positive number of scenes");
  if (args.obstacles_per_scene <= 0) throw std::invalid_argument("--obstacles-per-scene: expected a positive number");
  LoadOptions load;
  load.set = args.set;
  load.solvers = SplitSolverLabels(args.solvers);
  ScenarioPlan plan = LoadScenarioPlan(args.scenario, load);
  if (plan.sweep) throw std::invalid_argument(args.scenario + ": bench clearance takes one scenario, not a sweep");
  Scenario& s = plan.runs.front();
  planner::RunSpec spec = s.spec;  // the scene's own obstacles stay; random ones are added per scene
  if (!spec.scene) spec.scene = planner::SceneSpec{};
  spec.scene->world.self_collision.enabled = false;  // the statistic is about obstacles, not self-contact
  const bool progress = !args.quiet && ::isatty(STDERR_FILENO);

  // The paths that do not depend on the scene are solved once.
  planner::RunResults base;
  try {
    base.solvers_run = spec.solvers;
    base.q0_searches.resize(spec.solvers.size());
    planner::MakePathStep()->Run(spec, &base, {});
    planner::MakeSceneStep()->Run(spec, &base, {});
  } catch (const planner::RunSpecError& e) {
    throw ScenarioError(s.file + ": " + e.field() + ": " + e.what());
  }
  std::vector<planner::SolverRunSpec> fixed;
  for (const auto& entry : spec.solvers) {
    if (!entry.q0_auto) fixed.push_back(entry);
  }
  planner::RunResults fixed_results;
  fixed_results.path = base.path;
  fixed_results.solvers_run = fixed;
  fixed_results.q0_searches.resize(fixed.size());
  planner::MakeSolveStep()->Run(spec, &fixed_results, {});

  std::vector<Tally> tallies;
  int short_placements = 0;  // obstacles that found no free place (RandomSceneOptions::max_draws)
  for (const auto& entry : spec.solvers) tallies.push_back({entry.label});
  std::mt19937_64 rng(args.seed);
  const std::vector<Obstacle> own = spec.scene->obstacles;
  for (int k = 0; k < args.scenes; ++k) {
    if (progress) std::fprintf(stderr, "\r  scene %d / %d", k + 1, args.scenes);
    planner::RunSpec scene_spec = spec;
    std::vector<Obstacle> random = planner::DrawRandomObstacles(*spec.model, *base.geometry, base.path, spec.initial_joints,
                                                                args.obstacles_per_scene, rng);
    scene_spec.scene->obstacles = own;
    short_placements += args.obstacles_per_scene - static_cast<int>(random.size());
    scene_spec.scene->obstacles.insert(scene_spec.scene->obstacles.end(), random.begin(), random.end());
    // This scene's world; `q0: auto` searches in it, the solvers with a fixed q0 reuse their paths.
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
    for (const auto& o : fixed_results.solvers) r.solvers.push_back(o);
    planner::MakeClearanceStep()->Run(scene_spec, &r, {});
    for (auto& t : tallies) {
      for (const auto& o : r.solvers) {
        if (o.label != t.label) continue;
        // Free: every point solved, none colliding, and the move from the start free too.
        const bool start_free = !o.start_motion || o.start_motion->status == MotionStatus::kFree;
        t.free += o.clearance->collision_points == 0 && start_free && o.metrics.failures == 0 ? 1 : 0;
        t.sum_min += o.clearance->min_clearance_m;
        t.sum_elbow += o.clearance->min_elbow_clearance_m;
      }
    }
  }
  if (progress) std::fprintf(stderr, "\r\033[K");

  std::printf("scenario %s (%s): %d random scenes of %d obstacle(s) around the task, seed %llu\n", s.name.c_str(),
              s.file.c_str(), args.scenes, args.obstacles_per_scene, args.seed);
  if (short_placements > 0) {
    std::printf("  (%d of %d random obstacles found no place clear of the task and were left out)\n", short_placements,
                args.scenes * args.obstacles_per_scene);
  }
  std::printf("  %-16s %20s %20s %26s\n", "solver", "collision_free_share", "mean_min_clear_mm", "mean_min_elbow_clear_mm");
  nlohmann::json solvers = nlohmann::json::array();
  for (const auto& t : tallies) {
    const double share = static_cast<double>(t.free) / args.scenes;
    const double mean_min = t.sum_min / args.scenes, mean_elbow = t.sum_elbow / args.scenes;
    std::printf("  %-16s %19.1f%% %20.1f %26.1f\n", t.label.c_str(), 100 * share, 1e3 * mean_min, 1e3 * mean_elbow);
    solvers.push_back({{"name", t.label},
                       {"collision_free_share", share},
                       {"mean_min_clearance_m", mean_min},
                       {"mean_min_elbow_clearance_m", mean_elbow}});
  }

  nlohmann::json speed;
  if (args.query_speed) {
    // The queries of one configuration against a 10-obstacle random scene, over every path's configurations.
    std::mt19937_64 speed_rng(args.seed ^ 0x5EEDULL);
    const std::vector<Obstacle> ten =
        planner::DrawRandomObstacles(*spec.model, *base.geometry, base.path, spec.initial_joints, 10, speed_rng);
    std::vector<Eigen::VectorXd> configurations;
    for (const auto& o : fixed_results.solvers) {
      for (const auto& p : o.solution.points) configurations.push_back(p.q);
    }
    if (configurations.empty()) {
      throw std::invalid_argument("--query-speed: no solver with a fixed q0 gives configurations to time");
    }
    const std::string load_average = LoadAverage();
    const QueryTimings t = TimeQueries(*spec.model, *base.geometry, ten, configurations);
    std::printf("query speed, %zu configurations against %zu obstacles (%s):\n", configurations.size(), ten.size(),
                load_average.c_str());
    for (const auto& row : t.rows) {
      std::printf("  %-44s median %9.2f us   p99 %9.2f us\n", row.name.c_str(), row.median_us, row.p99_us);
      speed[row.name] = {{"median_us", row.median_us}, {"p99_us", row.p99_us}};
    }
  }

  if (!args.json_path.empty()) {
    nlohmann::json j;
    j["scenario"] = s.name;
    j["file"] = s.file;
    j["scenes"] = args.scenes;
    j["obstacles_per_scene"] = args.obstacles_per_scene;
    j["seed"] = args.seed;
    j["machine"] = MachineDescription();
    j["solvers"] = solvers;
    if (args.query_speed) j["query_speed"] = speed;
    WriteFileAtomically(args.json_path, j.dump(2) + "\n");
  }
  return 0;
}

}  // namespace srsplan::app
