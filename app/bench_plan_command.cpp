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
#include "bench/plan_experiment.h"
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
  bench::PlanBenchmarkFlags flags;
  flags.runs = args.runs;
  flags.rrtconnect_runs = args.rrtconnect_runs;
  flags.projections = args.projections;
  flags.planners = args.planners;
  flags.time_limit_s = args.time_limit_s;
  flags.optimal_times = args.optimal_times;
  const bench::PlanBenchmarkOptions o = bench::ParsePlanBenchmarkFlags(flags);
  ScenarioPlan plan = bench::LoadPlanBenchmarkScenario(args.scenario, args.set);
  plan.runs.front().spec.cancel = InterruptFlag();
  const Scenario& s = plan.runs.front();
  const planner::PlanRequest& request = s.spec.plan->request;
  // The outputs are checked before the runs: a folder that exists needs --force, and is replaced only when
  // it is a srsplan results folder holding none of the run's inputs.
  std::unique_ptr<StagedDirectory> staged;
  if (!args.out.empty()) staged = std::make_unique<StagedDirectory>(args.out, args.force, RunInputs(plan));

  const bool progress = !args.quiet && ::isatty(STDERR_FILENO);
  std::fputs(bench::PlanBenchmarkHeader(s, o).c_str(), stdout);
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
