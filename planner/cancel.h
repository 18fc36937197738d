#pragma once

#include <atomic>

namespace srsplan::planner {

/**
 * A caller's cancellation flag, as the long-running calls of the planner and the benchmarks take it
 * (`const std::atomic<bool>* cancel` in their options; null = never cancelled). They only read it, at
 * safe points (between steps, solvers, path points, planner iterations), and return early with what
 * they have marked as cancelled. Who sets it (a signal handler, a GUI's stop button) is the caller's
 * business: the libraries install no handlers.
 */
inline bool CancelRequested(const std::atomic<bool>* cancel) {
  return cancel != nullptr && cancel->load(std::memory_order_relaxed);
}

}  // namespace srsplan::planner
