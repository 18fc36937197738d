#include "bench/clearance_experiment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

#include "planner/scenario/machine_info.h"
#include "planner/scenario/scenario_error.h"

namespace srsplan::bench {

namespace {

// One solver's per-scene figures, in scene order.
struct PerScene {
  std::string label;
  std::vector<bool> free;
  std::vector<double> min, elbow;
};

// The serial figures of per-scene values: sums in scene order.
nlohmann::json SolverFigures(const PerScene& t) {
  int free_count = 0;
  double sum_min = 0, sum_elbow = 0;
  for (std::size_t k = 0; k < t.free.size(); ++k) {
    free_count += t.free[k] ? 1 : 0;
    sum_min += t.min[k];
    sum_elbow += t.elbow[k];
  }
  const double n = static_cast<double>(t.free.size());
  return {{"name", t.label},
          {"collision_free_share", free_count / n},
          {"mean_min_clearance_m", sum_min / n},
          {"mean_min_elbow_clearance_m", sum_elbow / n}};
}

nlohmann::json InfinityAsNull(const std::vector<double>& v) {
  nlohmann::json out = nlohmann::json::array();
  for (double x : v) out.push_back(std::isfinite(x) ? nlohmann::json(x) : nlohmann::json(nullptr));
  return out;
}

std::vector<double> NullAsInfinity(const nlohmann::json& j) {
  std::vector<double> out;
  for (const auto& v : j) out.push_back(v.is_null() ? std::numeric_limits<double>::infinity() : v.get<double>());
  return out;
}

void PutFigures(const std::vector<PerScene>& tallies, nlohmann::json* j) {
  (*j)["solvers"] = nlohmann::json::array();
  (*j)["per_scene"] = nlohmann::json::object();
  for (const auto& t : tallies) {
    (*j)["solvers"].push_back(SolverFigures(t));
    (*j)["per_scene"][t.label] = {{"collision_free", t.free},
                                  {"min_clearance_m", InfinityAsNull(t.min)},
                                  {"min_elbow_clearance_m", InfinityAsNull(t.elbow)}};
  }
}

void CheckCount(const planner::ValueRange& range, int value, const char* option) {
  if (auto bad = range.Check(value, std::to_string(value))) throw std::invalid_argument(std::string(option) + ": " + *bad);
}

}  // namespace

ClearanceExperiment RunClearanceExperiment(const ClearanceExperimentRequest& request,
                                           const std::function<void(int, int)>& progress) {
  const ClearanceBenchmarkOptions& options = request.options;
  CheckCount(kRandomScenesRange, options.scenes, "--random-obstacles");
  CheckCount(kObstaclesPerSceneRange, options.obstacles_per_scene, "--obstacles-per-scene");
  CheckCount(kFirstSceneRange, options.first_scene, "--first-scene");
  ClearanceExperiment e;
  scenario::LoadOptions load;
  load.set = request.set;
  load.solvers = request.solvers;
  e.plan = scenario::LoadScenarioPlan(request.scenario, load);
  if (e.plan.sweep) throw std::invalid_argument(request.scenario + ": bench clearance takes one scenario, not a sweep");
  const scenario::Scenario& s = e.plan.runs.front();
  if (s.spec.plan) throw scenario::ScenarioError(s.file, "task.kind", "bench clearance runs path tasks, not a plan");
  try {
    planner::RunSpec cancellable = s.spec;
    cancellable.cancel = request.cancel;
    e.result = RunClearanceBenchmark(cancellable, options, progress);
  } catch (const planner::RunSpecError& err) {
    throw scenario::ScenarioError(s.file, err.field(), err.what());
  }
  if (e.result.cancelled) return e;  // partial figures are not reported
  nlohmann::json& j = e.json;
  j["scenario"] = s.name;
  j["file"] = s.file;
  j["scenes"] = options.scenes;
  j["first_scene"] = options.first_scene;
  j["obstacles_per_scene"] = options.obstacles_per_scene;
  j["seed"] = options.seed;
  j["machine"] = scenario::MachineDescription();
  j["short_placements"] = e.result.short_placements;
  std::vector<PerScene> tallies;
  for (const auto& t : e.result.solvers) tallies.push_back({t.label, t.free_per_scene, t.min_clearance_m, t.min_elbow_clearance_m});
  PutFigures(tallies, &j);
  return e;
}

nlohmann::json MergeClearanceParts(const std::vector<nlohmann::json>& parts_in) {
  if (parts_in.empty()) throw std::invalid_argument("--merge: no part to merge");
  std::vector<const nlohmann::json*> parts;
  for (const auto& p : parts_in) {
    if (!p.is_object() || !p.contains("first_scene") || !p.contains("per_scene")) {
      throw std::invalid_argument("--merge: a part without first_scene and per_scene (not written by bench clearance --json)");
    }
    parts.push_back(&p);
  }
  std::sort(parts.begin(), parts.end(), [](const nlohmann::json* a, const nlohmann::json* b) {
    return a->at("first_scene").get<int>() < b->at("first_scene").get<int>();
  });
  const nlohmann::json& first = *parts.front();
  std::vector<PerScene> tallies;
  for (const auto& s : first.at("solvers")) tallies.push_back({s.at("name").get<std::string>(), {}, {}, {}});
  int next = 0, short_placements = 0;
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
      for (double v : NullAsInfinity(ps.at("min_clearance_m"))) t.min.push_back(v);
      for (double v : NullAsInfinity(ps.at("min_elbow_clearance_m"))) t.elbow.push_back(v);
    }
  }
  nlohmann::json j = first;
  j["scenes"] = next;
  j["first_scene"] = 0;
  j["short_placements"] = short_placements;
  PutFigures(tallies, &j);
  return j;
}

std::string ClearanceTable(const nlohmann::json& j) {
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

}  // namespace srsplan::bench
