#pragma once

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "ik/robot_model.h"
#include "planner/cartesian_task.h"
#include "planner/path_runner.h"

namespace srsplan::planner {

/** Solve-time statistics over every point of a path, failures included (µs). Percentiles interpolate
 *  linearly between the two nearest ranks. */
struct SolveTimeStats {
  double mean_us{0.0};
  double median_us{0.0};
  double p99_us{0.0};
};

/**
 * Figures of one solver on one path (paper Section 3, Tables III and IV).
 *
 * Drift is measured at the same path point, the start of a cycle: Θ(k) is the solution at point
 * CycleStart(k) (k = 0..cycles; Θ(cycles) at the closing point), and drift_per_cycle_rad[k - 1] =
 * ||Θ(k) - Θ(0)||_2 for k = 1..cycles (NaN, and final/joint drift unset, when that cycle's start or
 * the first point failed). For open paths (screw, joint_line) drift is not defined: the
 * vector is empty and the optionals unset.
 */
struct PathMetrics {
  std::vector<double> drift_per_cycle_rad;
  /** ||Θ(cycles) - Θ(0)||_2 (rad), the paper's ||Θ(20) - Θ(0)||_2. */
  std::optional<double> final_drift_rad;
  /** |θ_i(cycles) - θ_i(0)| per joint (rad), Table III's rows. */
  std::optional<Eigen::VectorXd> joint_drift_rad;
  SolveTimeStats solve_time;
  double max_position_error_m{0.0};
  double max_rotation_error_rad{0.0};
  /** Points whose status is not kSolved or whose joints leave the limits (by more than 1e-9 rad): the
   *  solver's own verdict. */
  int failures{0};
  /** Points that fail srsplan's strict check: FK-checked position error above the position tolerance,
   *  rotation angle above the rotation tolerance, or joints outside the limits (by more than 1e-9 rad),
   *  whatever the solver said (a TRAC-IK answer inside its per-axis box can fail it). */
  int strict_failures{0};
  /** The elbow point (origin of joint 4's frame): largest distance from where it is at point 0, and the
   *  length of the polyline through all its positions (mm). */
  double elbow_max_displacement_mm{0.0};
  double elbow_path_length_mm{0.0};
  /** Mean manipulability w = sqrt(det(J J^T)) over all points (paper Eq. 4). */
  double w_avg{0.0};
  /** Per point, in path order: the elbow point (m, base frame) and w. */
  std::vector<Eigen::Vector3d> elbow_m;
  std::vector<double> manipulability;
};

/** The elbow point of an SRS arm at q, in the base frame: the origin of joint 4's frame (index 3). */
Eigen::Vector3d ElbowPoint(const RobotModel& model, const Eigen::Ref<const Eigen::VectorXd>& q);

/** Computes the figures of `solution` on `path`, the strict check at `tolerances`. Precondition: one
 *  result per path point and at least 4 joints. */
PathMetrics ComputePathMetrics(const RobotModel& model, const CartesianPath& path, const PathSolution& solution,
                               const IkOptions& tolerances = {});

}  // namespace srsplan::planner
