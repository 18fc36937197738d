#include "app/bench_clearance_command.h"

#include <cstdio>
#include <random>
#include <stdexcept>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "bench/clearance_benchmark.h"
#include "planner/random_scene.h"
#include "planner/scenario/atomic_file.h"
#include "planner/scenario/machine_info.h"
#include "planner/scenario/scenario_loader.h"
#include "scene/query_timing.h"

namespace srsplan::app {

using namespace srsplan::scenario;  // the scenario library: loading, results files

int RunBenchClearance(const BenchClearanceArgs& args) {
  if (auto bad = bench::kRandomScenesRange.Check(args.scenes, std::to_string(args.scenes))) {
    throw std::invalid_argument("--random-obstacles: " + *bad);
  }
  if (auto bad = bench::kObstaclesPerSceneRange.Check(args.obstacles_per_scene, std::to_string(args.obstacles_per_scene))) {
    throw std::invalid_argument("--obstacles-per-scene: " + *bad);
  }
  LoadOptions load;
  load.set = args.set;
  load.solvers = SplitSolverLabels(args.solvers);
  ScenarioPlan plan = LoadScenarioPlan(args.scenario, load);
  if (plan.sweep) throw std::invalid_argument(args.scenario + ": bench clearance takes one scenario, not a sweep");
  const Scenario& s = plan.runs.front();
  if (s.spec.plan) throw ScenarioError(s.file + ": task.kind: bench clearance runs path tasks, not a plan");
  const bool progress = !args.quiet && ::isatty(STDERR_FILENO);
  bench::ClearanceBenchmarkOptions options;
  options.scenes = args.scenes;
  options.obstacles_per_scene = args.obstacles_per_scene;
  options.seed = args.seed;
  bench::ClearanceBenchmarkResult result;
  try {
    result = bench::RunClearanceBenchmark(s.spec, options, [progress](int k, int n) {
      if (progress) std::fprintf(stderr, "\r  scene %d / %d", k, n);
    });
  } catch (const planner::RunSpecError& e) {
    throw ScenarioError(s.file + ": " + e.field() + ": " + e.what());
  }
  if (progress) std::fprintf(stderr, "\r\033[K");
  const int short_placements = result.short_placements;
  const planner::RunSpec& spec = s.spec;

  std::printf("scenario %s (%s): %d random scenes of %d obstacle(s) around the task, seed %llu\n", s.name.c_str(),
              s.file.c_str(), args.scenes, args.obstacles_per_scene, args.seed);
  if (short_placements > 0) {
    std::printf("  (%d of %d random obstacles found no place clear of the task and were left out)\n", short_placements,
                args.scenes * args.obstacles_per_scene);
  }
  std::printf("  %-16s %20s %20s %26s\n", "solver", "collision_free_share", "mean_min_clear_mm", "mean_min_elbow_clear_mm");
  nlohmann::json solvers = nlohmann::json::array();
  for (const auto& t : result.solvers) {
    const double share = static_cast<double>(t.free) / args.scenes;
    const double mean_min = t.sum_min_clearance_m / args.scenes, mean_elbow = t.sum_min_elbow_clearance_m / args.scenes;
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
        planner::DrawRandomObstacles(*spec.model, *result.geometry, result.path, spec.initial_joints, 10, speed_rng);
    const std::vector<Eigen::VectorXd>& configurations = result.configurations;
    if (configurations.empty()) {
      throw std::invalid_argument("--query-speed: no solver with a fixed q0 gives configurations to time");
    }
    const std::string load_average = LoadAverage();
    const QueryTimings t = TimeQueries(*spec.model, *result.geometry, ten, configurations);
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
