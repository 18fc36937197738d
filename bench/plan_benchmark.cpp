#include "bench/plan_benchmark.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "planner/cancel.h"
#include "planner/plan_step.h"
#include "planner/run_steps.h"

namespace srsplan::bench {

double BenchTimeLimit(const planner::RunSpec& spec, const PlanBenchmarkOptions& options) {
  return options.time_limit_s.value_or(spec.plan->request.time_limit_s);
}

std::uint32_t BenchFirstSeed(const planner::RunSpec& spec, const PlanBenchmarkOptions& options) {
  return options.first_seed.value_or(spec.plan->request.seed);
}

std::string CellPlannerLabel(const PlanCell& cell) {
  if (!planner::IsOptimalPlanner(cell.planner)) return cell.planner;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s@%gs", cell.planner.c_str(), cell.time_limit_s);
  return buf;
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
  // The cells in order: planner, then budget (optimal planners), then projection.
  struct CellSpec {
    std::string planner;
    double time_limit_s;
    planner::Projection projection;
  };
  std::vector<CellSpec> specs;
  for (const std::string& name : planners) {
    std::vector<double> budgets{time_limit_s};
    if (planner::IsOptimalPlanner(name) && !options.optimal_time_limits_s.empty()) budgets = options.optimal_time_limits_s;
    for (double budget : budgets) {
      for (planner::Projection projection : projections) specs.push_back({name, budget, projection});
    }
  }
  std::vector<PlanCell> cells;
  for (std::size_t c = 0; c < specs.size(); ++c) {
    const CellSpec& cs = specs[c];
    PlanCell cell;
    cell.projection = cs.projection;
    cell.planner = cs.planner;
    cell.time_limit_s = cs.time_limit_s;
    const int cell_runs = cs.planner == "RRTConnect" && options.rrtconnect_runs ? *options.rrtconnect_runs
                          : cs.planner != "RRTConnect" && options.other_runs  ? *options.other_runs
                                                                              : options.runs;
    // This part's runs: [first, end) of the cell's.
    const int first = std::clamp(options.first_run, 0, cell_runs);
    const int end = options.run_count ? std::clamp(first + *options.run_count, first, cell_runs) : cell_runs;
    cell.runs = end - first;
    // The request `srsplan run` plans; the cell varies the planner, the seed and the time limit.
    planner::PlanRequest request = planner::PlanRequestFor(spec, cs.projection);
    request.planner = cs.planner;
    request.time_limit_s = cs.time_limit_s;
    for (int r = first; r < end; ++r) {
      if (progress) {
        *progress << "\rcell " << (c + 1) << "/" << specs.size() << " " << CellPlannerLabel(cell) << " / "
                  << planner::to_string(cs.projection) << ": run " << (r + 1) << "/" << end << ", solved "
                  << cell.solved << "          " << std::flush;
      }
      request.seed = first_seed + static_cast<std::uint32_t>(r);
      const planner::PlanResult result = cp.Plan(request);
      if (planner::CancelRequested(spec.cancel)) return cells;  // partial: the caller reports nothing
      PlanRun run;
      run.seed = request.seed;
      run.status = result.status;
      run.ompl_status = result.ompl_status;
      run.planning_s = result.timings.planning_s;
      run.simplify_s = result.timings.simplify_s;
      run.total_s = result.timings.total_s;
      run.joint_length_rad = result.joint_length_rad;
      run.max_violation = result.max_violation;
      run.max_segment_violation = result.max_segment_violation;
      run.raw_states = result.raw_states;
      run.simplified_states = result.simplified_states;
      run.path_states = static_cast<int>(result.path.size());
      run.checked_states = result.projection.checked_states;
      run.collision_queries = result.projection.collision_queries;
      run.projection_calls = result.projection.calls;
      cell.run_records.push_back(run);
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
        std::fprintf(stderr,
                     "%s %s seed %u: %s %s (plan %.4f s, simplify %.4f s, len %.3f, %d raw, %d states, |F| %.2e, %ld ik, "
                     "%ld checked, %ld queries)\n",
                     CellPlannerLabel(cell).c_str(), planner::to_string(cs.projection), request.seed,
                     planner::to_string(result.status), result.message.c_str(), result.timings.planning_s,
                     result.timings.simplify_s, result.joint_length_rad, result.raw_states,
                     static_cast<int>(result.path.size()), result.max_violation, result.projection.calls,
                     result.projection.checked_states, result.projection.collision_queries);
      }
    }
    cells.push_back(std::move(cell));
  }
  if (progress) *progress << "\r" << std::string(72, ' ') << "\r" << std::flush;
  return cells;
}

}  // namespace srsplan::bench
