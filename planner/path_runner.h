#pragma once

#include <atomic>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ik/ik_solver.h"
#include "planner/cartesian_task.h"

namespace srsplan::planner {

/** What one solver returned for one path point: its IkResult, with q replaced by the seed when the
 *  solver returned no full, finite joint vector, and the errors of Eq. (40) re-computed by the model's FK
 *  at q, independently of what the solver reported. */
using PathPointResult = IkResult;

/** A solver's answers for every point of a path, in path order. */
struct PathSolution {
  std::string solver;
  std::vector<PathPointResult> points;
};

/** Options of SolvePath. */
struct PathRunOptions {
  /** Tolerances and budgets passed to every Solve. */
  IkOptions ik;
  /** Called after each point with (points done, total); may be empty. */
  std::function<void(int, int)> progress;
  /** Cancellation (planner/cancel.h): checked before each point; once set, SolvePath returns the points
   *  solved so far (fewer than the path's). */
  const std::atomic<bool>* cancel{nullptr};
};

/**
 * Solves every point of `path` in order with `solver`, as the paper's Section 3 does: the first point
 * from theta_init, every later point with the previous point's solution as Θ_init (KDL and TRAC-IK are
 * seeded with it; SRS keeps its fixed q0 inside the solver and uses it only to choose among its
 * candidates, Eq. 41). After a failed point the last solved joints (theta_init if none yet) are passed
 * on, so one failure does not seed the rest of the path with a non-solution. One workspace is made for
 * the whole path. Cancelled (options.cancel), it returns fewer points than the path has.
 */
PathSolution SolvePath(const IkSolver& solver, const CartesianPath& path,
                       const Eigen::Ref<const Eigen::VectorXd>& theta_init, const PathRunOptions& options = {});

}  // namespace srsplan::planner
