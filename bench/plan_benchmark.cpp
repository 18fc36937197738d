#include "bench/plan_benchmark.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>

#include "ik/statistics.h"
#include "planner/plan_step.h"
#include "planner/run_steps.h"

namespace srsplan::bench {
namespace {

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return Percentile(v, 0.5);
}
double Quantile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return Percentile(v, p);
}
double Mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

}  // namespace

double BenchTimeLimit(const planner::RunSpec& spec, const PlanBenchmarkOptions& options) {
  return options.time_limit_s.value_or(spec.plan->request.time_limit_s);
}

std::uint32_t BenchFirstSeed(const planner::RunSpec& spec, const PlanBenchmarkOptions& options) {
  return options.first_seed.value_or(spec.plan->request.seed);
}

std::vector<PlanCell> RunPlanBenchmark(const planner::RunSpec& spec, const PlanBenchmarkOptions& options,
                                       std::ostream* progress) {
  if (auto problem = planner::Validate(spec)) throw planner::RunSpecError(problem->field, problem->message);
  if (!spec.plan) throw planner::RunSpecError("task.kind", "expected a plan (the benchmark plans a task of kind plan)");
  const std::vector<planner::Projection> projections =
      options.projections.empty() ? spec.plan->projections : options.projections;
  const std::vector<std::string> planners =
      options.planners.empty() ? std::vector<std::string>{spec.plan->request.planner} : options.planners;
  // The run's world, built by the run's own scene step.
  planner::RunResults scene;
  planner::MakeSceneStep()->Run(spec, &scene, {});
  const planner::ConstrainedPlanner cp(*spec.model, scene.world.get());
  {
    // Refuse what `srsplan run` refuses (a start or goal off the constraint, outside the limits or in
    // collision) before the first cell.
    planner::PlanRequest probe = planner::PlanRequestFor(spec, projections.front());
    probe.max_iterations = 1;
    planner::ThrowIfRefused(spec, cp.Plan(probe));
  }
  const double time_limit_s = BenchTimeLimit(spec, options);
  const std::uint32_t first_seed = BenchFirstSeed(spec, options);
  std::vector<PlanCell> cells;
  for (const std::string& name : planners) {
    for (planner::Projection projection : projections) {
      PlanCell cell;
      cell.projection = projection;
      cell.planner = name;
      cell.runs = name == "RRTConnect" && options.rrtconnect_runs ? *options.rrtconnect_runs
                  : name != "RRTConnect" && options.other_runs  ? *options.other_runs
                                                                : options.runs;
      // The request `srsplan run` plans; the cell varies the planner, the seed and the time limit.
      planner::PlanRequest request = planner::PlanRequestFor(spec, projection);
      request.planner = name;
      request.time_limit_s = time_limit_s;
      for (int r = 0; r < cell.runs; ++r) {
        request.seed = first_seed + static_cast<std::uint32_t>(r);
        const planner::PlanResult result = cp.Plan(request);
        cell.times_s.push_back(result.timings.planning_s);
        if (result.solved()) {
          ++cell.solved;
          cell.solved_times_s.push_back(result.timings.planning_s);
          cell.path_lengths_rad.push_back(result.joint_length_rad);
          cell.max_violation = std::max(cell.max_violation, result.max_violation);
        } else if (result.status == planner::PlanStatus::kInvalidPath) {
          ++cell.invalid_paths;
        }
        cell.projection_calls += result.projection.calls;
        cell.projection_successes += result.projection.successes;
        cell.on_held_branch += result.projection.on_held_branch;
        cell.call_us.insert(cell.call_us.end(), result.projection.call_us.begin(), result.projection.call_us.end());
        if (std::getenv("SRSPLAN_PLAN_DEBUG")) {
          std::fprintf(stderr, "%s %s seed %u: %s %s (plan %.3f s, simplify %.3f s, %d raw, %d states, |F| %.2e, %ld proj, %ld samples, %ld draws)\n",
                       name.c_str(), planner::to_string(projection), request.seed, planner::to_string(result.status),
                       result.message.c_str(), result.timings.planning_s, result.timings.simplify_s,
                       result.raw_states, static_cast<int>(result.path.size()), result.max_violation,
                       result.projection.calls, result.projection.samples, result.projection.sample_attempts);
        }
        if (progress) {
          *progress << "\r" << name << " / " << planner::to_string(projection) << ": run " << (r + 1) << "/"
                    << cell.runs << ", solved " << cell.solved << "   " << std::flush;
        }
      }
      if (progress) *progress << "\n";
      cells.push_back(std::move(cell));
    }
  }
  return cells;
}

void PrintPlanTable(const std::vector<PlanCell>& cells, std::ostream& out) {
  char line[512];
  std::snprintf(line, sizeof line, "%-11s %-15s %7s %10s %10s %10s %10s %12s %10s %10s %9s %9s\n", "planner",
                "projection", "solved", "median_s", "p90_s", "mean_s", "length", "max_|F|", "proj_med_us",
                "proj_p99_us", "proj_ok", "on_branch");
  out << line;
  for (const PlanCell& c : cells) {
    const double ok = c.projection_calls ? static_cast<double>(c.projection_successes) / c.projection_calls : 0.0;
    const double branch = c.projection_successes ? static_cast<double>(c.on_held_branch) / c.projection_successes : 0.0;
    std::snprintf(line, sizeof line, "%-11s %-15s %3d/%-3d %10.4f %10.4f %10.4f %10.3f %12.2e %10.2f %10.2f %8.1f%% %8.1f%%\n",
                  c.planner.c_str(), planner::to_string(c.projection), c.solved, c.runs, Median(c.times_s),
                  Quantile(c.times_s, 0.9), Mean(c.times_s), c.path_lengths_rad.empty() ? 0.0 : Median(c.path_lengths_rad),
                  c.max_violation, c.call_us.empty() ? 0.0 : Median(c.call_us),
                  c.call_us.empty() ? 0.0 : Quantile(c.call_us, 0.99), 100.0 * ok, 100.0 * branch);
    out << line;
  }
  // The speed-up of srs over each other projection, per planner (medians of all runs' planning times).
  std::map<std::string, double> srs_median;
  for (const PlanCell& c : cells) {
    if (c.projection == planner::Projection::kSrs) srs_median[c.planner] = Median(c.times_s);
  }
  for (const PlanCell& c : cells) {
    if (c.projection == planner::Projection::kSrs || !srs_median.count(c.planner)) continue;
    if (c.solved == 0) {  // a median of failures is no time to compare with
      std::snprintf(line, sizeof line, "speed-up %-11s srs vs %-15s      n/a (solved 0/%d)\n", c.planner.c_str(),
                    planner::to_string(c.projection), c.runs);
      out << line;
      continue;
    }
    std::snprintf(line, sizeof line, "speed-up %-11s srs vs %-15s %8.1fx (median %.4f s vs %.4f s; solved %d/%d)\n",
                  c.planner.c_str(), planner::to_string(c.projection), Median(c.times_s) / srs_median[c.planner],
                  srs_median[c.planner], Median(c.times_s), c.solved, c.runs);
    out << line;
  }
}

}  // namespace srsplan::bench
