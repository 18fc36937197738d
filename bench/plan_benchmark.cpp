#include "bench/plan_benchmark.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <stdexcept>

#include "planner/cancel.h"
#include "planner/constrained/srs_projection.h"
#include "ik/statistics.h"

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

std::vector<PlanCell> RunPlanBenchmark(const RobotModel& model, const CollisionWorld* world, const PlanCase& plan_case,
                                       const PlanBenchmarkOptions& options, std::ostream* progress) {
  const std::vector<planner::Projection> projections =
      options.projections.empty() ? planner::AllProjections() : options.projections;
  const std::vector<std::string> planners =
      options.planners.empty() ? planner::ConstrainedPlannerNames() : options.planners;
  const planner::ConstrainedPlanner cp(model, world);
  std::vector<PlanCell> cells;
  for (const std::string& name : planners) {
    for (planner::Projection projection : projections) {
      PlanCell cell;
      cell.projection = projection;
      cell.planner = name;
      cell.runs = name == "RRTConnect" && options.rrtconnect_runs ? *options.rrtconnect_runs : options.runs;
      for (int r = 0; r < cell.runs; ++r) {
        planner::PlanRequest request;
        request.constraint = plan_case.constraint;
        request.start = plan_case.start;
        request.goal = plan_case.goal;
        request.projection = projection;
        request.planner = name;
        request.time_limit_s = options.time_limit_s;
        request.seed = options.first_seed + static_cast<std::uint32_t>(r);
        request.sample_region = plan_case.region;
        request.cancel = options.cancel;
        const planner::PlanResult result = cp.Plan(request);
        if (planner::CancelRequested(options.cancel)) return cells;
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
