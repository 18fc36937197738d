#include "app/bench_plan_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

#include <nlohmann/json.hpp>

#include "app/interrupt.h"
#include "bench/plan_benchmark.h"
#include "bench/plan_benchmark_report.h"
#include "planner/constrained/constrained_planner.h"
#include "planner/scenario/atomic_file.h"
#include "planner/scenario/gnuplot_plots.h"
#include "planner/scenario/machine_info.h"
#include "planner/scenario/scenario_loader.h"
#include "planner/scenario/run_inputs.h"
#include "planner/scenario/staged_directory.h"

namespace srsplan::app {

using namespace srsplan::scenario;  // the scenario library: loading, results files

namespace {

namespace fs = std::filesystem;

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

std::string LocalTime(std::chrono::system_clock::time_point when) {
  const std::time_t t = std::chrono::system_clock::to_time_t(when);
  std::tm tm{};
  localtime_r(&t, &tm);
  char buf[64];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", &tm);
  return buf;
}

}  // namespace

int RunBenchPlan(const BenchPlanArgs& args) {
  bench::PlanBenchmarkOptions o;
  o.runs = static_cast<int>(Flag("--runs", args.runs, bench::kPlanRunsRange));
  if (!args.rrtconnect_runs.empty()) {
    o.rrtconnect_runs = static_cast<int>(Flag("--rrtconnect-runs", args.rrtconnect_runs, bench::kPlanRunsRange));
  }
  if (!args.time_limit_s.empty()) o.time_limit_s = Flag("--time-limit", args.time_limit_s, planner::kPlanTimeLimitRange);
  for (const auto& item : Split(args.optimal_times)) {
    o.optimal_time_limits_s.push_back(Flag("--optimal-times", item, planner::kPlanTimeLimitRange));
  }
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
  ScenarioPlan plan = LoadScenarioPlan(args.scenario, load);
  if (plan.sweep || !plan.runs.front().spec.plan) {
    throw ScenarioError(args.scenario + ": task.kind: bench plan needs a scenario with task kind plan");
  }
  plan.runs.front().spec.cancel = InterruptFlag();
  const Scenario& s = plan.runs.front();
  const planner::PlanRequest& request = s.spec.plan->request;
  // The outputs are checked before the runs: a folder that exists needs --force, and is replaced only when
  // it is a srsplan results folder holding none of the run's inputs.
  std::unique_ptr<StagedDirectory> staged;
  if (!args.out.empty()) staged = std::make_unique<StagedDirectory>(args.out, args.force, RunInputs(plan));

  const bool progress = !args.quiet && ::isatty(STDERR_FILENO);
  std::printf("bench plan %s: runs %d", s.name.c_str(), o.runs);
  if (o.rrtconnect_runs) std::printf(" (RRTConnect %d)", *o.rrtconnect_runs);
  std::printf(", time limit %g s, tolerance %g (newton at OMPL's %g), motion step %g rad, seeds from %u, "
              "clearance margin %g m, %s\n",
              bench::BenchTimeLimit(s.spec, o), request.constraint.tolerance, planner::OmplDefaultProjectionTolerance(),
              request.motion_step_rad, bench::BenchFirstSeed(s.spec, o), request.clearance_margin_m,
              request.simplify ? "simplified" : "not simplified");
  std::fflush(stdout);
  const auto wall_start = std::chrono::system_clock::now();
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<bench::PlanCell> cells;
  try {
    cells = bench::RunPlanBenchmark(s.spec, o, progress ? &std::cerr : nullptr);
  } catch (const planner::RunSpecError& e) {
    throw ScenarioError(s.file + ": " + e.field() + ": " + e.what());
  }
  ThrowIfInterrupted();  // the cells are partial
  const double total_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::ostringstream table;
  bench::PrintPlanTable(cells, table);
  std::fputs(table.str().c_str(), stdout);

  bench::PlanBenchmarkInfo info;
  info.experiment = s.name;
  char host[256] = {0};
  if (::gethostname(host, sizeof host - 1) == 0) info.host = host;
  info.cpu = MachineDescription() + ", " + LoadAverage();
  info.date = LocalTime(wall_start);
  info.first_seed = bench::BenchFirstSeed(s.spec, o);
  info.time_limit_s = bench::BenchTimeLimit(s.spec, o);
  info.runs = o.runs;
  info.total_s = total_s;
  std::ostringstream setup;
  setup << "srsplan bench plan " << s.file << " (" << s.name << "): tolerance " << request.constraint.tolerance
        << ", motion step " << request.motion_step_rad << " rad, clearance margin " << request.clearance_margin_m
        << " m, simplify " << (request.simplify ? "yes" : "no");
  info.setup = setup.str();
  info.ompl_version = planner::OmplVersion();

  if (!args.ompl_log.empty()) WriteFileAtomically(args.ompl_log, bench::OmplBenchmarkLog(cells, info));
  if (!args.json_path.empty()) WriteFileAtomically(args.json_path, bench::PlanBenchmarkJson(cells, info));
  if (staged) {
    const fs::path dir = staged->path();
    WriteFileAtomically((dir / "table.txt").string(), table.str());
    WriteFileAtomically((dir / "table.csv").string(), bench::PlanTableCsv(cells));
    WriteFileAtomically((dir / "plan_runs.csv").string(), bench::PlanRunsCsv(cells));
    WriteFileAtomically((dir / "bench_plan.json").string(), bench::PlanBenchmarkJson(cells, info));
    WriteFileAtomically((dir / "ompl_benchmark.log").string(), bench::OmplBenchmarkLog(cells, info));
    WriteFileAtomically((dir / "plots.gp").string(), bench::PlanBoxPlotScript(s.name, cells));
    const PlotRun p = RunGnuplot(dir);
    const HeldInterrupts held;  // no second signal between the commit's renames
    staged->Commit();
    std::printf("results: %s\n", staged->target().string().c_str());
    if (!p.ok) std::fprintf(stderr, "srsplan: warning: %s\n", p.message.c_str());
  }
  return 0;
}

}  // namespace srsplan::app
