#pragma once
// A batch of IK solves split over threads: the loop behind Solver.solve_batch, free of Python so that it
// runs with the GIL released.

#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Geometry>

#include "ik/ik_solver.h"

namespace srsplan::python {

/** The inputs of a batch: n poses, and n initial joint vectors (or one shared by all). */
struct BatchInput {
  const std::vector<Eigen::Isometry3d>* poses{nullptr};
  /** Row-major n x num_joints, or one row when `seed_rows` is 1. */
  const double* seeds{nullptr};
  std::int64_t seed_rows{1};
  /** Asked by the calling thread between its blocks of poses, at most every kCheckInterval; false stops
   *  the batch (every thread at its next block): how Ctrl-C reaches a batch. Empty = never asked. */
  std::function<bool()> keep_going;
};

/** How often the calling thread asks BatchInput::keep_going (a check takes the GIL). */
inline constexpr double kCheckIntervalS = 0.02;

/** Where a batch's answers go: arrays of n (q: n x num_joints, row-major). */
struct BatchOutput {
  double* q{nullptr};
  std::int8_t* status{nullptr};
  double* position_error_m{nullptr};
  double* rotation_error_rad{nullptr};
  std::int32_t* iterations{nullptr};
  double* solve_time_s{nullptr};
};

/**
 * Solves every pose of `input` with `solver`. `threads` threads (0 = one per core, at most one per 64
 * poses), created for this call and joined before it returns, each with its own workspace from
 * solver.MakeWorkspace(), take blocks of poses from a shared counter; every answer lands at its pose's
 * index, so the result does not depend on the number of threads (for solvers whose answer depends on
 * their input alone). An exception in a thread is rethrown here after all threads have stopped.
 * Returns the number of threads used, or 0 when keep_going stopped the batch (the answers are then
 * incomplete).
 */
int SolveBatch(const IkSolver& solver, const IkOptions& options, const BatchInput& input, const BatchOutput& output,
               int threads);

}  // namespace srsplan::python
