#include "app/bench_clearance_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "app/atomic_file.h"
#include "app/machine_info.h"
#include "app/scenario_loader.h"
#include "planner/random_scene.h"
#include "planner/run_pipeline.h"
#include "scene/query_timing.h"

namespace srsplan::app {

namespace {

// One solver's figures of every scene, in scene order.
struct Tally {
  std::string label;
  std::vector<bool> free;
  std::vector<double> min, elbow;
};

// The serial figures of per-scene values: sums in scene order.
nlohmann::json SolverFigures(const std::string& label, const std::vector<bool>& free, const std::vector<double>& min,
                             const std::vector<double>& elbow) {
  int free_count = 0;
  double sum_min = 0, sum_elbow = 0;
  for (std::size_t k = 0; k < free.size(); ++k) {
    free_count += free[k] ? 1 : 0;
    sum_min += min[k];
    sum_elbow += elbow[k];
  }
  const double n = static_cast<double>(free.size());
  return {{"name", label},
          {"collision_free_share", free_count / n},
          {"mean_min_clearance_m", sum_min / n},
          {"mean_min_elbow_clearance_m", sum_elbow / n}};
}

// A solver's per-scene figures of a part (tolerates the nulls JSON writes for infinities).
std::vector<double> Numbers(const nlohmann::json& j) {
  std::vector<double> out;
  for (const auto& v : j) out.push_back(v.is_null() ? std::numeric_limits<double>::infinity() : v.get<double>());
  return out;
}

nlohmann::json InfinityAsNull(const std::vector<double>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (double x : v) out.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr));
  return out;
}

// The scenario's runs for the experiment: its path solved once, the solvers with a fixed q0 solved once.
struct Experiment {
  ScenarioPlan plan;
  planner::RunSpec spec;
  planner::RunResults base, fixed_results;
};

std::unique_ptr<Experiment> Prepare(const BenchClearanceArgs& args) {
  if (args.scenes <= 0) throw std::invalid_argument("--random-obstacles: expected a positive number of scenes");
  if (args.obstacles_per_scene <= 0) throw std::invalid_argument("--obstacles-per-scene: expected a positive number");
  if (args.first_scene < 0) throw std::invalid_argument("--first-scene: expected a scene number >= 0");
  auto e = std::make_unique<Experiment>();
  LoadOptions load;
  load.set = args.set;
  load.solvers = SplitSolverLabels(args.solvers);
  e->plan = LoadScenarioPlan(args.scenario, load);
  if (e->plan.sweep) throw std::invalid_argument(args.scenario + ": bench clearance takes one scenario, not a sweep");
  const Scenario& s = e->plan.runs.front();
  planner::RunSpec& spec = e->spec;
  spec = s.spec;  // the scene's own obstacles stay; random ones are added per scene
  if (!spec.scene) spec.scene = planner::SceneSpec{};
  spec.scene->world.self_collision.enabled = false;  // the statistic is about obstacles, not self-contact
  // The paths that do not depend on the scene are solved once.
  planner::RunResults& base = e->base;
  try {
    base.solvers_run = spec.solvers;
    base.q0_searches.resize(spec.solvers.size());
    planner::MakePathStep()->Run(spec, &base, {});
    planner::MakeSceneStep()->Run(spec, &base, {});
  } catch (const planner::RunSpecError& err) {
    throw ScenarioError(s.file, err.field(), err.what());
  }
  std::vector<planner::SolverRunSpec> fixed;
  for (const auto& entry : spec.solvers) {
    if (!entry.q0_auto) fixed.push_back(entry);
  }
  e->fixed_results.path = base.path;
  e->fixed_results.solvers_run = fixed;
  e->fixed_results.q0_searches.resize(fixed.size());
  planner::MakeSolveStep()->Run(spec, &e->fixed_results, {});
  return e;
}

nlohmann::json Measure(const Experiment& e, const BenchClearanceArgs& args, bool progress) {
  const Scenario& s = e.plan.runs.front();
  const planner::RunSpec& spec = e.spec;
  const planner::RunResults& base = e.base;
  std::vector<Tally> tallies;
  int short_placements = 0;  // obstacles that found no free place (RandomSceneOptions::max_draws)
  for (const auto& entry : spec.solvers) tallies.push_back({entry.label, {}, {}, {}});
  std::mt19937_64 rng(args.seed);
  const std::vector<Obstacle> own = spec.scene->obstacles;
  for (int k = 0; k < args.first_scene; ++k) {  // the scenes of the parts before this one
    planner::DrawRandomObstacles(*spec.model, *base.geometry, base.path, spec.initial_joints, args.obstacles_per_scene, rng);
  }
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
    for (const auto& o : e.fixed_results.solvers) r.solvers.push_back(o);
    planner::MakeClearanceStep()->Run(scene_spec, &r, {});
    for (auto& t : tallies) {
      for (const auto& o : r.solvers) {
        if (o.label != t.label) continue;
        // Free: every point solved, none colliding, and the move from the start free too.
        const bool start_free = !o.start_motion || o.start_motion->status == MotionStatus::kFree;
        t.free.push_back(o.clearance->collision_points == 0 && start_free && o.metrics.failures == 0);
        t.min.push_back(o.clearance->min_clearance_m);
        t.elbow.push_back(o.clearance->min_elbow_clearance_m);
      }
    }
  }
  if (progress) std::fprintf(stderr, "\r\033[K");

  nlohmann::json j;
  j["scenario"] = s.name;
  j["file"] = s.file;
  j["scenes"] = args.scenes;
  j["first_scene"] = args.first_scene;
  j["obstacles_per_scene"] = args.obstacles_per_scene;
  j["seed"] = args.seed;
  j["machine"] = MachineDescription();
  j["short_placements"] = short_placements;
  j["solvers"] = nlohmann::json::array();
  j["per_scene"] = nlohmann::json::object();
  for (const auto& t : tallies) {
    j["solvers"].push_back(SolverFigures(t.label, t.free, t.min, t.elbow));
    j["per_scene"][t.label] = {{"collision_free", t.free},
                               {"min_clearance_m", InfinityAsNull(t.min)},
                               {"min_elbow_clearance_m", InfinityAsNull(t.elbow)}};
  }
  return j;
}

}  // namespace

nlohmann::json BenchClearancePart(const BenchClearanceArgs& args) { return Measure(*Prepare(args), args, false); }

nlohmann::json MergeBenchClearance(const std::vector<nlohmann::json>& parts_in) {
  if (parts_in.empty()) throw std::invalid_argument("--merge: no part to merge");
  std::vector<const nlohmann::json*> parts;
  for (const auto& p : parts_in) {
    if (!p.contains("first_scene") || !p.contains("per_scene")) {
      throw std::invalid_argument("--merge: a part without first_scene and per_scene (not written by --first-scene's run)");
    }
    parts.push_back(&p);
  }
  std::sort(parts.begin(), parts.end(), [](const nlohmann::json* a, const nlohmann::json* b) {
    return a->at("first_scene").get<int>() < b->at("first_scene").get<int>();
  });
  const nlohmann::json& first = *parts.front();
  int next = 0;
  std::vector<std::string> labels;
  for (const auto& s : first.at("solvers")) labels.push_back(s.at("name").get<std::string>());
  std::vector<Tally> tallies;
  for (const auto& l : labels) tallies.push_back({l, {}, {}, {}});
  int short_placements = 0;
  for (const nlohmann::json* p : parts) {
    for (const char* key : {"scenario", "seed", "obstacles_per_scene"}) {
      if (p->at(key) != first.at(key)) {
        throw std::invalid_argument(std::string("--merge: parts of different experiments (") + key + " " + p->at(key).dump() +
                                    " and " + first.at(key).dump() + ")");
      }
    }
    const int from = p->at("first_scene").get<int>();
    if (from != next) {
      throw std::invalid_argument("--merge: the parts do not cover the scenes without gap or overlap (a part starts at scene " +
                                  std::to_string(from) + ", expected " + std::to_string(next) + ")");
    }
    next = from + p->at("scenes").get<int>();
    short_placements += p->at("short_placements").get<int>();
    for (auto& t : tallies) {
      if (!p->at("per_scene").contains(t.label)) throw std::invalid_argument("--merge: a part without solver '" + t.label + "'");
      const auto& ps = p->at("per_scene").at(t.label);
      for (const auto& f : ps.at("collision_free")) t.free.push_back(f.get<bool>());
      for (double v : Numbers(ps.at("min_clearance_m"))) t.min.push_back(v);
      for (double v : Numbers(ps.at("min_elbow_clearance_m"))) t.elbow.push_back(v);
    }
  }
  nlohmann::json j = first;
  j["scenes"] = next;
  j["first_scene"] = 0;
  j["short_placements"] = short_placements;
  j["solvers"] = nlohmann::json::array();
  j["per_scene"] = nlohmann::json::object();
  for (const auto& t : tallies) {
    j["solvers"].push_back(SolverFigures(t.label, t.free, t.min, t.elbow));
    j["per_scene"][t.label] = {{"collision_free", t.free},
                               {"min_clearance_m", InfinityAsNull(t.min)},
                               {"min_elbow_clearance_m", InfinityAsNull(t.elbow)}};
  }
  return j;
}

std::string BenchClearanceTable(const nlohmann::json& j) {
  std::string out;
  char buf[512];
  const int scenes = j.at("scenes").get<int>(), per = j.at("obstacles_per_scene").get<int>();
  const int first = j.value("first_scene", 0);
  std::snprintf(buf, sizeof buf, "scenario %s (%s): %d random scenes of %d obstacle(s) around the task, seed %llu",
                j.at("scenario").get<std::string>().c_str(), j.at("file").get<std::string>().c_str(), scenes, per,
                j.at("seed").get<unsigned long long>());
  out += buf;
  if (first > 0) {
    std::snprintf(buf, sizeof buf, " (scenes %d to %d of the seed's sequence)", first, first + scenes - 1);
    out += buf;
  }
  out += "\n";
  const int short_placements = j.at("short_placements").get<int>();
  if (short_placements > 0) {
    std::snprintf(buf, sizeof buf, "  (%d of %d random obstacles found no place clear of the task and were left out)\n",
                  short_placements, scenes * per);
    out += buf;
  }
  std::snprintf(buf, sizeof buf, "  %-16s %20s %20s %26s\n", "solver", "collision_free_share", "mean_min_clear_mm",
                "mean_min_elbow_clear_mm");
  out += buf;
  for (const auto& s : j.at("solvers")) {
    auto number = [&](const char* key) {
      return s.at(key).is_null() ? std::numeric_limits<double>::infinity() : s.at(key).get<double>();
    };
    std::snprintf(buf, sizeof buf, "  %-16s %19.1f%% %20.1f %26.1f\n", s.at("name").get<std::string>().c_str(),
                  100 * number("collision_free_share"), 1e3 * number("mean_min_clearance_m"),
                  1e3 * number("mean_min_elbow_clearance_m"));
    out += buf;
  }
  return out;
}

int RunBenchClearance(const BenchClearanceArgs& args) {
  if (!args.merge.empty()) {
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
    const nlohmann::json j = MergeBenchClearance(parts);
    std::fputs(BenchClearanceTable(j).c_str(), stdout);
    if (!args.json_path.empty()) WriteFileAtomically(args.json_path, j.dump(2) + "\n");
    return 0;
  }
  if (args.scenario.empty()) throw std::invalid_argument("bench clearance: expected a scenario file (or --merge PART.json ...)");
  const std::unique_ptr<Experiment> e = Prepare(args);
  const bool progress = !args.quiet && ::isatty(STDERR_FILENO);
  nlohmann::json j = Measure(*e, args, progress);
  std::fputs(BenchClearanceTable(j).c_str(), stdout);

  if (args.query_speed) {
    const planner::RunSpec& spec = e->spec;
    // The queries of one configuration against a 10-obstacle random scene, over every path's configurations.
    std::mt19937_64 speed_rng(args.seed ^ 0x5EEDULL);
    const std::vector<Obstacle> ten =
        planner::DrawRandomObstacles(*spec.model, *e->base.geometry, e->base.path, spec.initial_joints, 10, speed_rng);
    std::vector<Eigen::VectorXd> configurations;
    for (const auto& o : e->fixed_results.solvers) {
      for (const auto& p : o.solution.points) configurations.push_back(p.q);
    }
    if (configurations.empty()) {
      throw std::invalid_argument("--query-speed: no solver with a fixed q0 gives configurations to time");
    }
    const std::string load_average = LoadAverage();
    const QueryTimings t = TimeQueries(*spec.model, *e->base.geometry, ten, configurations);
    std::printf("query speed, %zu configurations against %zu obstacles (%s):\n", configurations.size(), ten.size(),
                load_average.c_str());
    nlohmann::json speed;
    for (const auto& row : t.rows) {
      std::printf("  %-44s median %9.2f us   p99 %9.2f us\n", row.name.c_str(), row.median_us, row.p99_us);
      speed[row.name] = {{"median_us", row.median_us}, {"p99_us", row.p99_us}};
    }
    j["query_speed"] = speed;
  }
  if (!args.json_path.empty()) WriteFileAtomically(args.json_path, j.dump(2) + "\n");
  return 0;
}

}  // namespace srsplan::app
