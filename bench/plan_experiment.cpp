#include "bench/plan_experiment.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "planner/constrained/constrained_planner.h"

namespace srsplan::bench {

namespace {

std::vector<std::string> Split(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream ss(list);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// A flag's value checked against `range`: the message is the scenario key's, after the flag's name.
double Flag(const char* flag, const std::string& text, const planner::ValueRange& range) {
  const planner::ValueRange::Parsed p = range.Parse(text);
  if (!p.value) throw std::invalid_argument(std::string(flag) + ": " + p.error);
  return *p.value;
}

// nlohmann writes a NaN as null; it reads back as NaN.
double Number(const nlohmann::json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}

}  // namespace

PlanBenchmarkOptions ParsePlanBenchmarkFlags(const PlanBenchmarkFlags& flags) {
  PlanBenchmarkOptions o;
  o.runs = static_cast<int>(Flag("--runs", flags.runs, kPlanRunsRange));
  if (!flags.rrtconnect_runs.empty()) {
    o.rrtconnect_runs = static_cast<int>(Flag("--rrtconnect-runs", flags.rrtconnect_runs, kPlanRunsRange));
  }
  if (!flags.time_limit_s.empty()) o.time_limit_s = Flag("--time-limit", flags.time_limit_s, planner::kPlanTimeLimitRange);
  for (const auto& item : Split(flags.optimal_times)) {
    o.optimal_time_limits_s.push_back(Flag("--optimal-times", item, planner::kPlanTimeLimitRange));
  }
  if (flags.projections == "all") {
    o.projections = planner::AllProjections();
  } else {
    for (const auto& name : Split(flags.projections)) {
      const auto p = planner::ParseProjection(name);
      if (!p) throw std::invalid_argument("--projections: unknown projection '" + name + "'");
      o.projections.push_back(*p);
    }
  }
  if (flags.planners == "all") {
    o.planners = planner::ConstrainedPlannerNames();
  } else {
    for (const auto& name : Split(flags.planners)) {
      const auto& names = planner::ConstrainedPlannerNames();
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        throw std::invalid_argument("--planners: unknown planner '" + name + "'");
      }
      o.planners.push_back(name);
    }
  }
  return o;
}

scenario::ScenarioPlan LoadPlanBenchmarkScenario(const std::string& path, const std::vector<std::string>& set) {
  scenario::LoadOptions load;
  load.set = set;
  scenario::ScenarioPlan plan = scenario::LoadScenarioPlan(path, load);
  if (plan.sweep || !plan.runs.front().spec.plan) {
    throw scenario::ScenarioError(path + ": task.kind: bench plan needs a scenario with task kind plan");
  }
  return plan;
}

std::string PlanBenchmarkHeader(const scenario::Scenario& s, const PlanBenchmarkOptions& o) {
  const planner::PlanRequest& request = s.spec.plan->request;
  char buf[512];
  std::string text = "bench plan " + s.name + ": runs " + std::to_string(o.runs);
  if (o.rrtconnect_runs) text += " (RRTConnect " + std::to_string(*o.rrtconnect_runs) + ")";
  std::snprintf(buf, sizeof buf,
                ", time limit %g s, tolerance %g (newton at OMPL's %g), motion step %g rad, seeds from %u, "
                "clearance margin %g m, %s\n",
                BenchTimeLimit(s.spec, o), request.constraint.tolerance, planner::OmplDefaultProjectionTolerance(),
                request.motion_step_rad, BenchFirstSeed(s.spec, o), request.clearance_margin_m,
                request.simplify ? "simplified" : "not simplified");
  return text + buf;
}

int PlanBenchmarkMaxRuns(const PlanBenchmarkOptions& o) {
  return std::max({o.runs, o.rrtconnect_runs.value_or(0), o.other_runs.value_or(0)});
}

std::string PlanCellsToText(const std::vector<PlanCell>& cells) {
  nlohmann::json arr = nlohmann::json::array();
  for (const PlanCell& c : cells) {
    nlohmann::json runs = nlohmann::json::array();
    for (const PlanRun& r : c.run_records) {
      runs.push_back({r.seed, static_cast<int>(r.status), r.ompl_status, r.planning_s, r.simplify_s, r.total_s,
                      r.joint_length_rad, r.max_violation, r.max_segment_violation, r.raw_states, r.simplified_states,
                      r.path_states, r.checked_states, r.collision_queries, r.projection_calls});
    }
    arr.push_back({{"projection", planner::to_string(c.projection)},
                   {"planner", c.planner},
                   {"time_limit_s", c.time_limit_s},
                   {"runs", c.runs},
                   {"solved", c.solved},
                   {"invalid_paths", c.invalid_paths},
                   {"times_s", c.times_s},
                   {"solved_times_s", c.solved_times_s},
                   {"path_lengths_rad", c.path_lengths_rad},
                   {"max_violation", c.max_violation},
                   {"projection_calls", c.projection_calls},
                   {"projection_successes", c.projection_successes},
                   {"on_held_branch", c.on_held_branch},
                   {"call_us", c.call_us},
                   {"run_records", runs}});
  }
  return arr.dump();
}

std::vector<PlanCell> PlanCellsFromText(const std::string& text) {
  const nlohmann::json arr = nlohmann::json::parse(text);
  std::vector<PlanCell> cells;
  for (const auto& j : arr) {
    PlanCell c;
    const auto projection = planner::ParseProjection(j.at("projection").get<std::string>());
    if (!projection) throw std::invalid_argument("plan benchmark part: unknown projection " + j.at("projection").dump());
    c.projection = *projection;
    c.planner = j.at("planner").get<std::string>();
    c.time_limit_s = j.at("time_limit_s").get<double>();
    c.runs = j.at("runs").get<int>();
    c.solved = j.at("solved").get<int>();
    c.invalid_paths = j.at("invalid_paths").get<int>();
    c.times_s = j.at("times_s").get<std::vector<double>>();
    c.solved_times_s = j.at("solved_times_s").get<std::vector<double>>();
    c.path_lengths_rad = j.at("path_lengths_rad").get<std::vector<double>>();
    c.max_violation = j.at("max_violation").get<double>();
    c.projection_calls = j.at("projection_calls").get<long>();
    c.projection_successes = j.at("projection_successes").get<long>();
    c.on_held_branch = j.at("on_held_branch").get<long>();
    c.call_us = j.at("call_us").get<std::vector<double>>();
    for (const auto& r : j.at("run_records")) {
      PlanRun run;
      run.seed = r.at(0).get<std::uint32_t>();
      run.status = static_cast<planner::PlanStatus>(r.at(1).get<int>());
      run.ompl_status = r.at(2).get<int>();
      run.planning_s = Number(r.at(3));
      run.simplify_s = Number(r.at(4));
      run.total_s = Number(r.at(5));
      run.joint_length_rad = Number(r.at(6));
      run.max_violation = Number(r.at(7));
      run.max_segment_violation = Number(r.at(8));
      run.raw_states = r.at(9).get<int>();
      run.simplified_states = r.at(10).get<int>();
      run.path_states = r.at(11).get<int>();
      run.checked_states = r.at(12).get<long>();
      run.collision_queries = r.at(13).get<long>();
      run.projection_calls = r.at(14).get<long>();
      c.run_records.push_back(run);
    }
    cells.push_back(std::move(c));
  }
  return cells;
}

std::vector<PlanCell> MergePlanParts(const std::vector<std::vector<PlanCell>>& parts) {
  if (parts.empty()) return {};
  std::vector<PlanCell> cells = parts.front();
  for (std::size_t p = 1; p < parts.size(); ++p) {
    if (parts[p].size() != cells.size()) {
      throw std::invalid_argument("plan benchmark parts: part " + std::to_string(p + 1) + " has " +
                                  std::to_string(parts[p].size()) + " cells, the first " + std::to_string(cells.size()));
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
      PlanCell& c = cells[i];
      const PlanCell& add = parts[p][i];
      if (add.planner != c.planner || add.projection != c.projection || add.time_limit_s != c.time_limit_s) {
        throw std::invalid_argument("plan benchmark parts: cell " + std::to_string(i + 1) + " of part " +
                                    std::to_string(p + 1) + " is " + CellPlannerLabel(add) + "/" +
                                    planner::to_string(add.projection) + ", expected " + CellPlannerLabel(c) + "/" +
                                    planner::to_string(c.projection));
      }
      if (!add.run_records.empty() && !c.run_records.empty() &&
          add.run_records.front().seed != c.run_records.back().seed + 1) {
        throw std::invalid_argument("plan benchmark parts: part " + std::to_string(p + 1) + " starts at seed " +
                                    std::to_string(add.run_records.front().seed) + ", expected " +
                                    std::to_string(c.run_records.back().seed + 1));
      }
      c.run_records.insert(c.run_records.end(), add.run_records.begin(), add.run_records.end());
      c.runs += add.runs;
      c.solved += add.solved;
      c.invalid_paths += add.invalid_paths;
      c.times_s.insert(c.times_s.end(), add.times_s.begin(), add.times_s.end());
      c.solved_times_s.insert(c.solved_times_s.end(), add.solved_times_s.begin(), add.solved_times_s.end());
      c.path_lengths_rad.insert(c.path_lengths_rad.end(), add.path_lengths_rad.begin(), add.path_lengths_rad.end());
      c.max_violation = std::max(c.max_violation, add.max_violation);
      c.projection_calls += add.projection_calls;
      c.projection_successes += add.projection_successes;
      c.on_held_branch += add.on_held_branch;
      c.call_us.insert(c.call_us.end(), add.call_us.begin(), add.call_us.end());
    }
  }
  return cells;
}

}  // namespace srsplan::bench
