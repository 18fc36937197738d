#pragma once

#include <cstdint>
#include <optional>

#include <Eigen/Geometry>

#include "ik/robot_model.h"
#include "planner/constrained/tool_constraint.h"
#include "planner/value_range.h"

namespace srsplan::bench {

/** Chart samples of one measurement (--chart-ik). */
inline constexpr planner::ValueRange kChartIkSamplesRange{1.0, 1e7, false, true, ""};

/** The cost of one chart state: SrsChart::Solve (SrsSolver::SolveOnBranch) per sample. */
struct ChartIkTiming {
  int samples{0};
  int solved{0};  ///< chart states the IK answered inside the limits
  /** Wall time per call (us) over every sample: a call the scheduler preempted counts in full. */
  double median_us{0.0};
  double p99_us{0.0};
  double p999_us{0.0};
  double max_us{0.0};
  /** The slowest 1000 samples timed again, three times each, keeping each one's fastest time: the cost
   *  of the slowest inputs without the machine's interruptions (us). */
  double retimed_max_us{0.0};
};

/**
 * Times the chart's IK on `samples` chart states drawn uniformly inside the chart's bounds (the
 * constraint's chart on the branch of `start`, bounds from `region` or the arm's reach, the swivel over
 * the whole turn, the radius uniform over the area), seeded with `seed`. Throws std::invalid_argument
 * when the constraint is invalid or `start` is on a branch boundary.
 */
ChartIkTiming MeasureChartIk(const RobotModel& model, const planner::ToolConstraintSpec& constraint,
                             const Eigen::VectorXd& start, const std::optional<planner::ToolRegion>& region,
                             int samples, std::uint64_t seed);

}  // namespace srsplan::bench
