#include "bench/plan_benchmark.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>

#include "planner/constrained/srs_projection.h"

namespace srsplan::bench {

PlanCase WallCase(const RobotModel& model, bool with_wall) {
  PlanCase c;
  c.name = with_wall ? "wall_pointing_down" : "free_pointing_down";
  c.constraint.axis_B = Eigen::Vector3d(0, 0, -1);
  c.constraint.tolerance = 1e-6;
  if (with_wall) {
    Obstacle wall;
    wall.name = "wall";
    wall.shape = ObstacleShape::kBox;
    wall.X_BO.translation() = Eigen::Vector3d(0.60, 0.0, 0.30);
    wall.size_m = Eigen::Vector3d(0.40, 0.04, 0.60);
    c.obstacles.push_back(wall);
  }
  const planner::ToolConstraintFunction f(model, c.constraint);
  const planner::SrsProjection srs(model, f);
  auto ws = srs.MakeWorkspace();
  Eigen::Matrix3d R_down;  // tool z along -z of the base, x along +x
  R_down << 1, 0, 0, 0, -1, 0, 0, 0, -1;
  auto solve = [&](double y) {
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = R_down;
    X.translation() = Eigen::Vector3d(0.55, y, 0.30);
    Eigen::VectorXd theta_init = Eigen::VectorXd::Zero(model.num_joints());
    theta_init << 0, 0.6, 0, -1.4, 0, 1.1, 0;
    Eigen::VectorXd q(model.num_joints());
    if (!srs.SolveToolPose(X, 0.0, theta_init, q, ws)) {
      throw std::runtime_error("WallCase: the SRS IK cannot reach the tool pose at y = " + std::to_string(y));
    }
    return q;
  };
  c.start = solve(-0.45);
  c.goal = solve(0.45);
  return c;
}

std::string CellPlannerLabel(const PlanCell& cell) {
  if (!planner::IsOptimalPlanner(cell.planner)) return cell.planner;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%s@%gs", cell.planner.c_str(), cell.time_limit_s);
  return buf;
}

std::vector<PlanCell> RunPlanBenchmark(const RobotModel& model, const CollisionWorld* world, const PlanCase& plan_case,
                                       const PlanBenchmarkOptions& options, std::ostream* progress) {
  const std::vector<planner::Projection> projections =
      options.projections.empty() ? planner::AllProjections() : options.projections;
  const std::vector<std::string> planners =
      options.planners.empty() ? planner::FeasibilityPlannerNames() : options.planners;
  const planner::ConstrainedPlanner cp(model, world);
  planner::PlanRequest base;
  if (options.request) {
    base = *options.request;
  } else {
    base.constraint = plan_case.constraint;
    base.start = plan_case.start;
    base.goal = plan_case.goal;
    base.sample_region = plan_case.region;
  }
  // The cells in order: planner, then budget (optimal planners), then projection.
  struct Spec {
    std::string planner;
    double time_limit_s;
    planner::Projection projection;
  };
  std::vector<Spec> specs;
  for (const std::string& name : planners) {
    std::vector<double> budgets{options.time_limit_s};
    if (planner::IsOptimalPlanner(name) && !options.optimal_time_limits_s.empty()) budgets = options.optimal_time_limits_s;
    for (double budget : budgets) {
      for (planner::Projection projection : projections) specs.push_back({name, budget, projection});
    }
  }
  std::vector<PlanCell> cells;
  for (std::size_t c = 0; c < specs.size(); ++c) {
    const Spec& spec = specs[c];
    PlanCell cell;
    cell.projection = spec.projection;
    cell.planner = spec.planner;
    cell.time_limit_s = spec.time_limit_s;
    cell.runs = spec.planner == "RRTConnect" && options.rrtconnect_runs ? *options.rrtconnect_runs : options.runs;
    for (int r = 0; r < cell.runs; ++r) {
      if (progress) {
        *progress << "\rcell " << (c + 1) << "/" << specs.size() << " " << CellPlannerLabel(cell) << " / "
                  << planner::to_string(spec.projection) << ": run " << (r + 1) << "/" << cell.runs << ", solved "
                  << cell.solved << "          " << std::flush;
      }
      planner::PlanRequest request = base;
      request.projection = spec.projection;
      request.planner = spec.planner;
      request.time_limit_s = spec.time_limit_s;
      request.seed = options.first_seed + static_cast<std::uint32_t>(r);
      const planner::PlanResult result = cp.Plan(request);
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
        std::fprintf(stderr, "%s %s seed %u: %s %s (plan %.4f s, simplify %.4f s, len %.3f, %d raw, %d states, |F| %.2e, %ld ik, %ld checked, %ld queries)\n",
                     CellPlannerLabel(cell).c_str(), planner::to_string(spec.projection), request.seed,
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
