#include "app/bench_plan_command.h"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "bench/plan_benchmark.h"
#include "ik/statistics.h"
#include "planner/constrained/constrained_planner.h"
#include "planner/scenario/atomic_file.h"
#include "planner/scenario/scenario_loader.h"

namespace srsplan::app {

using namespace srsplan::scenario;  // the scenario library: loading, results files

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

double Quantile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return Percentile(v, p);
}

// A flag's value checked against `range`: the message is the scenario key's, after the flag's name.
double Flag(const char* flag, const std::string& text, const planner::ValueRange& range) {
  const planner::ValueRange::Parsed p = range.Parse(text);
  if (!p.value) throw std::invalid_argument(std::string(flag) + ": " + p.error);
  return *p.value;
}

}  // namespace

int RunBenchPlan(const BenchPlanArgs& args) {
  bench::PlanBenchmarkOptions o;
  o.runs = static_cast<int>(Flag("--runs", args.runs, bench::kPlanRunsRange));
  if (!args.rrtconnect_runs.empty()) {
    o.rrtconnect_runs = static_cast<int>(Flag("--rrtconnect-runs", args.rrtconnect_runs, bench::kPlanRunsRange));
  }
  if (!args.time_limit_s.empty()) o.time_limit_s = Flag("--time-limit", args.time_limit_s, planner::kPlanTimeLimitRange);
  if (args.projections == "all") {
    o.projections = planner::AllProjections();
  } else {
    for (const auto& name : Split(args.projections)) {
      const auto p = planner::ParseProjection(name);
      if (!p) throw std::invalid_argument("--projections: unknown projection '" + name + "'");
      o.projections.push_back(*p);
    }
  }
  if (args.planners == "all") {
    o.planners = planner::ConstrainedPlannerNames();
  } else {
    for (const auto& name : Split(args.planners)) {
      const auto& names = planner::ConstrainedPlannerNames();
      if (std::find(names.begin(), names.end(), name) == names.end()) {
        throw std::invalid_argument("--planners: unknown planner '" + name + "'");
      }
      o.planners.push_back(name);
    }
  }
  LoadOptions load;
  load.set = args.set;
  const ScenarioPlan plan = LoadScenarioPlan(args.scenario, load);
  if (plan.sweep || !plan.runs.front().spec.plan) {
    throw ScenarioError(args.scenario + ": task.kind: bench plan needs a scenario with task kind plan");
  }
  const Scenario& s = plan.runs.front();
  const planner::PlanRequest& request = s.spec.plan->request;
  const bool progress = !args.quiet && ::isatty(STDERR_FILENO);
  std::printf("bench plan %s: runs %d", s.name.c_str(), o.runs);
  if (o.rrtconnect_runs) std::printf(" (RRTConnect %d)", *o.rrtconnect_runs);
  std::printf(", time limit %g s, tolerance %g (newton at OMPL's %g), seeds from %u, clearance margin %g m, %s\n",
              bench::BenchTimeLimit(s.spec, o), request.constraint.tolerance, planner::OmplDefaultProjectionTolerance(),
              bench::BenchFirstSeed(s.spec, o), request.clearance_margin_m, request.simplify ? "simplified" : "not simplified");
  std::vector<bench::PlanCell> cells;
  try {
    cells = bench::RunPlanBenchmark(s.spec, o, progress ? &std::cerr : nullptr);
  } catch (const planner::RunSpecError& e) {
    throw ScenarioError(s.file + ": " + e.field() + ": " + e.what());
  }
  std::ostringstream table;
  bench::PrintPlanTable(cells, table);
  std::fputs(table.str().c_str(), stdout);
  if (!args.json_path.empty()) {
    nlohmann::json j;
    j["scenario"] = s.name;
    j["runs"] = o.runs;
    j["time_limit_s"] = bench::BenchTimeLimit(s.spec, o);
    nlohmann::json arr = nlohmann::json::array();
    std::map<std::string, std::vector<double>> calls;
    for (const auto& cell : cells) {
      std::vector<double> lengths = cell.path_lengths_rad;
      double mean = 0;
      for (double t : cell.times_s) mean += t;
      mean /= std::max<std::size_t>(1, cell.times_s.size());
      arr.push_back({{"projection", planner::to_string(cell.projection)},
                     {"planner", cell.planner},
                     {"runs", cell.runs},
                     {"success_rate", cell.runs ? static_cast<double>(cell.solved) / cell.runs : 0.0},
                     {"median_time_s", Quantile(cell.times_s, 0.5)},
                     {"mean_time_s", mean},
                     {"median_path_length_rad", lengths.empty() ? nlohmann::json(nullptr) : nlohmann::json(Quantile(lengths, 0.5))},
                     {"max_violation", cell.max_violation}});
      auto& v = calls[planner::to_string(cell.projection)];
      v.insert(v.end(), cell.call_us.begin(), cell.call_us.end());
    }
    j["cells"] = arr;
    nlohmann::json pc = nlohmann::json::object();
    for (const auto& [name, v] : calls) {
      if (!v.empty()) pc[name] = {{"median", Quantile(v, 0.5)}, {"p99", Quantile(v, 0.99)}};
    }
    j["projection_call_us"] = pc;
    WriteFileAtomically(args.json_path, j.dump(2) + "\n");
  }
  return 0;
}

}  // namespace srsplan::app
