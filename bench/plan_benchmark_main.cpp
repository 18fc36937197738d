// srsplan_plan_benchmark: every planner x projection on a plan scenario (default: scenarios/plan_wall.yaml,
// the tool held pointing down, a wall between start and goal), N seeded runs each, one planner's table
// printed as soon as it is done. The scenario's validated spec is planned (every task key: its margin,
// budgets, region, simplification); the cells vary the planner, the projection, the seed and, with
// --time-limit, the time limit. With --chart-ik N: the cost of the srs_chart space's IK over N chart
// samples of the scenario's constraint on its start's branch. Usage:
//   srsplan_plan_benchmark [SCENARIO] [--runs N] [--rrtconnect-runs N] [--other-runs N] [--time-limit S]
//                          [--projections a,b|all] [--planners A,B|all] [--chart-ik N]
#include <cstdio>
#include <exception>
#include <iostream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "bench/chart_ik_benchmark.h"
#include "bench/plan_benchmark.h"
#include "bench/plan_benchmark_report.h"
#include "planner/scenario/scenario_loader.h"

namespace {

constexpr const char* kUsage =
    "usage: srsplan_plan_benchmark [SCENARIO] [--runs N] [--rrtconnect-runs N] [--other-runs N] [--time-limit S]\n"
    "                              [--projections a,b|all] [--planners A,B|all] [--chart-ik N]\n"
    "  plans the plan scenario (default: scenarios/plan_wall.yaml) N seeded times per planner x projection\n"
    "  (default: every feasibility planner and every projection; runs 10, the scenario's time limit);\n"
    "  --chart-ik N times the srs_chart IK over N chart samples of the scenario instead\n";

std::vector<std::string> Split(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) {
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

// A flag's value in `range`, with the message its scenario key would give.
double Flag(const std::string& flag, const std::string& text, const srsplan::planner::ValueRange& range) {
  const auto parsed = range.Parse(text);
  if (!parsed.value) throw std::invalid_argument(flag + ": " + parsed.error);
  return *parsed.value;
}

int Benchmark(int argc, char** argv) {
  using namespace srsplan;
  bench::PlanBenchmarkOptions options;
  options.projections = planner::AllProjections();
  options.planners = planner::FeasibilityPlannerNames();
  int chart_ik = 0;
  std::string scenario_file = SRSPLAN_SOURCE_DIR "/scenarios/plan_wall.yaml";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + ": needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      return 0;
    } else if (a == "--runs") {
      options.runs = static_cast<int>(Flag(a, next(), bench::kPlanRunsRange));
    } else if (a == "--rrtconnect-runs") {
      options.rrtconnect_runs = static_cast<int>(Flag(a, next(), bench::kPlanRunsRange));
    } else if (a == "--other-runs") {
      options.other_runs = static_cast<int>(Flag(a, next(), bench::kPlanRunsRange));
    } else if (a == "--time-limit") {
      options.time_limit_s = Flag(a, next(), planner::kPlanTimeLimitRange);
    } else if (a == "--chart-ik") {
      chart_ik = static_cast<int>(Flag(a, next(), bench::kChartIkSamplesRange));
    } else if (a == "--planners") {
      const std::string list = next();
      options.planners = list == "all" ? planner::ConstrainedPlannerNames() : Split(list);
    } else if (a == "--projections") {
      const std::string list = next();
      if (list != "all") {
        options.projections.clear();
        for (const auto& name : Split(list)) {
          auto p = planner::ParseProjection(name);
          if (!p) throw std::invalid_argument("--projections: unknown projection '" + name + "'");
          options.projections.push_back(*p);
        }
      }
    } else if (!a.empty() && a[0] != '-') {
      scenario_file = a;
    } else {
      throw std::invalid_argument("unknown option " + a);
    }
  }
  const scenario::ScenarioPlan plan = scenario::LoadScenarioPlan(scenario_file);
  if (plan.sweep || !plan.runs.front().spec.plan) {
    throw scenario::ScenarioError(scenario_file + ": task.kind: expected a scenario with task kind plan");
  }
  const scenario::Scenario& s = plan.runs.front();
  if (chart_ik > 0) {
    const planner::PlanRequest& request = s.spec.plan->request;
    const bench::ChartIkTiming t =
        bench::MeasureChartIk(*s.spec.model, request.constraint, request.start, request.sample_region, chart_ik, 1);
    std::printf("chart IK (%s, srs_chart on the start's branch): %d samples, %d solved, median %.2f us, p99 %.2f us, "
                "p99.9 %.2f us, max %.2f us; slowest 1000 re-timed (best of 3): max %.2f us\n",
                s.name.c_str(), t.samples, t.solved, t.median_us, t.p99_us, t.p999_us, t.max_us, t.retimed_max_us);
    return 0;
  }
  std::cout << "case " << s.name << ", runs " << options.runs;
  if (options.rrtconnect_runs) std::cout << " (RRTConnect " << *options.rrtconnect_runs << ")";
  std::cout << ", time limit " << bench::BenchTimeLimit(s.spec, options) << " s, tolerance "
            << s.spec.plan->request.constraint.tolerance << " (newton at OMPL's "
            << planner::OmplDefaultProjectionTolerance() << ")\n";
  // One planner at a time, its table printed as soon as it is done (a long run shows what it has).
  for (const std::string& name : options.planners) {
    bench::PlanBenchmarkOptions one = options;
    one.planners = {name};
    std::vector<bench::PlanCell> cells;
    try {
      cells = bench::RunPlanBenchmark(s.spec, one, isatty(2) ? &std::cerr : nullptr);
    } catch (const planner::RunSpecError& e) {
      throw scenario::ScenarioError(s.file + ": " + e.field() + ": " + e.what());
    }
    bench::PrintPlanTable(cells, std::cout);
    std::cout << std::flush;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return Benchmark(argc, argv);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "srsplan_plan_benchmark: %s\n%s", e.what(), kUsage);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "srsplan_plan_benchmark: error: %s\n", e.what());
    return 1;
  }
}
