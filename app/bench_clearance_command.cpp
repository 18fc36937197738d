#include "app/bench_clearance_command.h"

#include <cstdio>
#include <fstream>
#include <random>
#include <stdexcept>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "app/interrupt.h"
#include "bench/clearance_experiment.h"
#include "planner/random_scene.h"
#include "planner/scenario/atomic_file.h"
#include "planner/scenario/machine_info.h"
#include "planner/scenario/scenario_loader.h"
#include "scene/query_timing.h"

namespace srsplan::app {

using namespace srsplan::scenario;  // the scenario library: loading, results files

namespace {

int MergeParts(const BenchClearanceArgs& args) {
  std::vector<nlohmann::json> parts;
  for (const auto& file : args.merge) {
    std::ifstream in(file);
    if (!in) throw std::invalid_argument("--merge: cannot read '" + file + "'");
    try {
      parts.push_back(nlohmann::json::parse(in));
    } catch (const nlohmann::json::exception& e) {
      throw std::invalid_argument("--merge: " + file + ": not JSON (" + e.what() + ")");
    }
  }
  const nlohmann::json j = bench::MergeClearanceParts(parts);
  std::fputs(bench::ClearanceTable(j).c_str(), stdout);
  if (!args.json_path.empty()) WriteFileAtomically(args.json_path, j.dump(2) + "\n");
  return 0;
}

}  // namespace

int RunBenchClearance(const BenchClearanceArgs& args) {
  if (!args.merge.empty()) return MergeParts(args);
  if (args.scenario.empty()) throw std::invalid_argument("bench clearance: expected a scenario file (or --merge PART.json ...)");
  bench::ClearanceExperimentRequest request;
  request.scenario = args.scenario;
  request.set = args.set;
  request.solvers = SplitSolverLabels(args.solvers);
  request.options.scenes = args.scenes;
  request.options.obstacles_per_scene = args.obstacles_per_scene;
  request.options.seed = args.seed;
  request.options.first_scene = args.first_scene;
  request.cancel = InterruptFlag();
  const bool progress = !args.quiet && ::isatty(STDERR_FILENO);
  bench::ClearanceExperiment e = bench::RunClearanceExperiment(request, [progress](int k, int n) {
    if (progress) std::fprintf(stderr, "\r  scene %d / %d", k, n);
  });
  if (progress) std::fprintf(stderr, "\r\033[K");
  if (e.result.cancelled) throw Interrupted{};  // partial figures are not reported
  std::fputs(bench::ClearanceTable(e.json).c_str(), stdout);

  if (args.query_speed) {
    const planner::RunSpec& spec = e.plan.runs.front().spec;
    const bench::ClearanceBenchmarkResult& result = e.result;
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
    nlohmann::json speed;
    for (const auto& row : t.rows) {
      std::printf("  %-44s median %9.2f us   p99 %9.2f us\n", row.name.c_str(), row.median_us, row.p99_us);
      speed[row.name] = {{"median_us", row.median_us}, {"p99_us", row.p99_us}};
    }
    e.json["query_speed"] = speed;
  }
  if (!args.json_path.empty()) WriteFileAtomically(args.json_path, e.json.dump(2) + "\n");
  return 0;
}

}  // namespace srsplan::app
